# report/: what a run leaves behind: the Table-1 reports, stats.json, images, Figure 1, the
# coverage file and the run's status; and the golden and TLM sessions that produce them, from
# the inputs to the output directory.
# CSV tables by column name (report.csv, results.csv), without SystemC.
add_library(hsvsim_csv_table csv_table.cpp)
target_link_libraries(hsvsim_csv_table PUBLIC hsvsim_options)

add_library(hsvsim_report
  bottleneck.cpp
  coverage_report.cpp
  coverage_waivers.cpp
  figure1.cpp
  frame_images.cpp
  golden_session.cpp
  image_writer.cpp
  output_directory.cpp
  rtl_code_coverage.cpp
  run_status.cpp
  stats_writer.cpp
  table_report.cpp
  timing_accuracy.cpp
  tlm_report.cpp
  tlm_session.cpp)
target_link_libraries(hsvsim_report PUBLIC hsvsim_testbench hsvsim_csv_table PkgConfig::STB)

add_library(hsvsim_report
  figure1.cpp
  frame_images.cpp
  frame_source.cpp
  golden_command.cpp
  golden_run.cpp
  image_writer.cpp
  output_file.cpp
  run_status.cpp
  stats_writer.cpp
  table_report.cpp)
target_link_libraries(hsvsim_report PUBLIC hsvsim_stimuli nlohmann_json::nlohmann_json PkgConfig::STB)


# The TLM model's run, stimulus driver and scoreboard.
add_library(hsvsim_tlm_run
  config_command.cpp
  run_command.cpp
  scoreboard.cpp
  stimulus_driver.cpp
  tlm_report.cpp
  tlm_run.cpp
  wave_trace.cpp)
target_link_libraries(hsvsim_tlm_run PUBLIC hsvsim_modules hsvsim_report)

# main() comes from SystemC's library and calls sc_main in main.cpp.
add_executable(hsvsim main.cpp)
target_link_libraries(hsvsim PRIVATE hsvsim_tlm_run CLI11::CLI11)

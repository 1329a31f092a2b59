add_library(hsvsim_report
  figure1.cpp
  golden_command.cpp
  golden_run.cpp
  image_writer.cpp
  output_file.cpp
  stats_writer.cpp
  table_report.cpp)
target_link_libraries(hsvsim_report PUBLIC hsvsim_stimuli nlohmann_json::nlohmann_json PkgConfig::STB)

add_executable(hsvsim main.cpp)
target_link_libraries(hsvsim PRIVATE hsvsim_report CLI11::CLI11)

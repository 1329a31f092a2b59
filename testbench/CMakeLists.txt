# The testbench without SystemC: frame sources, output files, images, reports, the golden
# command, sweep specifications, state files, results and content hashes.
add_library(hsvsim_testbench_core
  content_hash.cpp
  coverage_report.cpp
  figure1.cpp
  frame_images.cpp
  frame_shrinker.cpp
  frame_source.cpp
  golden_command.cpp
  golden_run.cpp
  image_writer.cpp
  output_file.cpp
  run_status.cpp
  stats_writer.cpp
  sweep_spec.cpp
  sweep_results.cpp
  sweep_state.cpp
  table_report.cpp
  verify_case.cpp
  verify_weights.cpp)
target_link_libraries(hsvsim_testbench_core PUBLIC hsvsim_config hsvsim_stimuli nlohmann_json::nlohmann_json PkgConfig::STB)

# The testbench of the TLM model: the run, check, config and sweep commands, stimulus
# driver, scoreboard, waves and its report.
add_library(hsvsim_testbench_tlm
  child_process.cpp
  config_command.cpp
  named_configuration.cpp
  run_command.cpp
  scoreboard.cpp
  slurm_launcher.cpp
  stimulus_driver.cpp
  sweep_command.cpp
  sweep_identity.cpp
  tlm_report.cpp
  tlm_run.cpp
  verify_command.cpp
  wave_trace.cpp)
target_link_libraries(hsvsim_testbench_tlm PUBLIC hsvsim_modules hsvsim_testbench_core)
target_compile_definitions(hsvsim_testbench_tlm PRIVATE
  HSVSIM_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")

# main() comes from SystemC's library and calls sc_main in main.cpp.
add_executable(hsvsim main.cpp)
target_link_libraries(hsvsim PRIVATE hsvsim_testbench_tlm CLI11::CLI11)

# app/: the hsvsim executable: main and one thin class per subcommand, each parsing its
# options, calling a library and mapping errors to exit codes.
add_executable(hsvsim
  check_subcommand.cpp
  common_options.cpp
  config_subcommand.cpp
  diff_subcommand.cpp
  golden_subcommand.cpp
  main.cpp
  run_subcommand.cpp
  stimuli_subcommand.cpp
  sweep_subcommand.cpp
  verify_subcommand.cpp)
target_link_libraries(hsvsim PRIVATE hsvsim_verify CLI11::CLI11)
# build/hsvsim, where the docs and scripts call it.
set_target_properties(hsvsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

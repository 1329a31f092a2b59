# testbench/: what drives the TLM model and checks it: the frame sources, the stimulus driver,
# the scoreboards, the TLM and golden runs, wave tracing and the progress line.
# The frame sources (scene, stream or random frames, and the options that choose them), without
# SystemC: the sweep's documents name them too.
add_library(hsvsim_frame_source frame_source.cpp)
target_link_libraries(hsvsim_frame_source PUBLIC hsvsim_stimuli)

add_library(hsvsim_testbench
  golden_run.cpp
  progress_line.cpp
  run_scoreboard.cpp
  scoreboard.cpp
  stimulus_driver.cpp
  tlm_run.cpp
  wave_trace.cpp)
target_link_libraries(hsvsim_testbench PUBLIC hsvsim_pipeline hsvsim_frame_source)

# Mesa's OpenGL as an external reference for the golden model (the conformance test, and the
# speed reference of golden_bench); not part of hsvsim itself.
if(HSVSIM_BUILD_TESTS OR HSVSIM_BUILD_BENCH)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  add_library(hsvsim_opengl_reference osmesa_stencil_renderer.cpp)
  target_link_libraries(hsvsim_opengl_reference PUBLIC hsvsim_golden PkgConfig::OSMESA)
endif()

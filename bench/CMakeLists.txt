# bench/: benchmarks: Google Benchmark programs and whole-run scripts, whose figures are
# ratios on one machine in one run, recorded in docs/performance.md.
find_package(benchmark REQUIRED)

# The OpenGL reference renderer of the conformance test doubles as the speed reference.
add_executable(golden_bench golden_bench.cpp)
target_link_libraries(golden_bench PRIVATE hsvsim_stimuli hsvsim_opengl_reference benchmark::benchmark)

add_executable(tlm_bench tlm_bench.cpp)
target_link_libraries(tlm_bench PRIVATE hsvsim_tlm benchmark::benchmark)

add_executable(stimuli_bench stimuli_bench.cpp)
target_link_libraries(stimuli_bench PRIVATE hsvsim_stimuli benchmark::benchmark)

# main() comes from SystemC's library and calls sc_main.
add_executable(pipeline_bench pipeline_bench.cpp)
target_link_libraries(pipeline_bench PRIVATE hsvsim_testbench)

add_executable(bound_frame_bench bound_frame_bench.cpp)
target_link_libraries(bound_frame_bench PRIVATE hsvsim_report)

add_executable(kernel_cost_bench kernel_cost_bench.cpp)
target_link_libraries(kernel_cost_bench PRIVATE hsvsim_options PkgConfig::SYSTEMC)

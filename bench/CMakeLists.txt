find_package(benchmark REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# The OpenGL reference renderer of the conformance test doubles as the speed reference.
add_executable(golden_bench golden_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/osmesa_stencil_renderer.cpp)
target_include_directories(golden_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(golden_bench PRIVATE hsvsim_stimuli benchmark::benchmark PkgConfig::OSMESA)

add_executable(tlm_bench tlm_bench.cpp)
target_link_libraries(tlm_bench PRIVATE hsvsim_tlm benchmark::benchmark)

add_executable(stimuli_bench stimuli_bench.cpp)
target_link_libraries(stimuli_bench PRIVATE hsvsim_stimuli benchmark::benchmark)

# main() comes from SystemC's library and calls sc_main.
add_executable(pipeline_bench pipeline_bench.cpp)
target_link_libraries(pipeline_bench PRIVATE hsvsim_testbench_tlm)

add_executable(bound_frame_bench bound_frame_bench.cpp)
target_link_libraries(bound_frame_bench PRIVATE hsvsim_testbench_tlm)

add_executable(kernel_cost_bench kernel_cost_bench.cpp)
target_link_libraries(kernel_cost_bench PRIVATE hsvsim_options PkgConfig::SYSTEMC)

find_package(benchmark REQUIRED)
add_executable(golden_bench golden_bench.cpp)
target_link_libraries(golden_bench PRIVATE hsvsim_stimuli benchmark::benchmark)

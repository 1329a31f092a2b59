# tests/: GoogleTest unit and integration tests by room (tests/<room>/), registered with
# CTest with a timeout each; one SystemC elaboration per test process (docs/contributing.md).
find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file, each test with a timeout. CTest runs every test in a
# process of its own, which also keeps to SystemC's one elaboration per process.
# The sanitizer build runs about five times slower: its timeouts are five times as long.
function(hsvsim_test_timeout out given)
  if(NOT given)
    set(given 120)
  endif()
  if(HSVSIM_SANITIZE)
    math(EXPR given "${given} * 5")
  endif()
  set(${out} ${given} PARENT_SCOPE)
endfunction()

function(hsvsim_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  hsvsim_test_timeout(ARG_TIMEOUT "${ARG_TIMEOUT}")
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} hsvsim_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} DISCOVERY_TIMEOUT 60)
endfunction()

# Tests that link SystemC: sc_main from the harness runs GoogleTest and turns SystemC
# warnings and errors into failures.
function(hsvsim_add_systemc_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;TEST_PREFIX" "SOURCES;LIBS" ${ARGN})
  hsvsim_test_timeout(ARG_TIMEOUT "${ARG_TIMEOUT}")
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:hsvsim_systemc_test_main>)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} hsvsim_test_support GTest::gtest)
  # LeakSanitizer crashes scanning SystemC's coroutine stacks at exit; AddressSanitizer
  # and UBSan still check these tests in the sanitizer build.
  gtest_discover_tests(${name} TEST_PREFIX "${ARG_TEST_PREFIX}" PROPERTIES TIMEOUT ${ARG_TIMEOUT}
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" DISCOVERY_TIMEOUT 60)
endfunction()

# A whole-pipeline test, built twice: loosely timed (its name) and approximately timed
# (name_at, tests prefixed "at."), each with the protocol checker on every binding.
function(hsvsim_add_pipeline_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES" ${ARGN})
  hsvsim_add_systemc_test(${name} SOURCES ${ARG_SOURCES} $<TARGET_OBJECTS:hsvsim_timing_lt>
    LIBS hsvsim_pipeline_test_support TIMEOUT ${ARG_TIMEOUT})
  hsvsim_add_systemc_test(${name}_at SOURCES ${ARG_SOURCES} $<TARGET_OBJECTS:hsvsim_timing_at>
    LIBS hsvsim_pipeline_test_support TIMEOUT ${ARG_TIMEOUT} TEST_PREFIX "at.")
endfunction()

add_library(hsvsim_test_support STATIC support/test_frames.cpp)
target_link_libraries(hsvsim_test_support PUBLIC hsvsim_stimuli GTest::gtest)
target_include_directories(hsvsim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The SystemC tests' sc_main, compiled once. An object library, not an archive: only
# libsystemc's main asks for sc_main, too late in the link line to pull it from an archive.
add_library(hsvsim_systemc_test_main OBJECT support/systemc_test_main.cpp)
target_link_libraries(hsvsim_systemc_test_main PRIVATE hsvsim_test_support PkgConfig::SYSTEMC)

# Golden model and stimuli
hsvsim_add_test(rasterization_test SOURCES golden/rasterization_test.cpp LIBS hsvsim_golden)
hsvsim_add_test(clipping_test SOURCES golden/clipping_test.cpp LIBS hsvsim_golden)
hsvsim_add_test(tile_tests_test SOURCES golden/tile_tests_test.cpp LIBS hsvsim_golden)
hsvsim_add_test(shared_sample_test SOURCES golden/shared_sample_test.cpp LIBS hsvsim_golden)
hsvsim_add_test(mask_comparison_test SOURCES golden/mask_comparison_test.cpp LIBS hsvsim_golden)
hsvsim_add_test(depth_bounds_precondition_test SOURCES golden/depth_bounds_precondition_test.cpp
  LIBS hsvsim_golden)
hsvsim_add_test(depth_bounds_test_test SOURCES golden/depth_bounds_test_test.cpp
  LIBS hsvsim_golden hsvsim_test_support)
hsvsim_add_test(shade_span_test SOURCES golden/shade_span_test.cpp LIBS hsvsim_golden)
hsvsim_add_test(delay_stream_history_test SOURCES golden/delay_stream_history_test.cpp
  LIBS hsvsim_golden)
hsvsim_add_test(lighting_pass_test SOURCES golden/lighting_pass_test.cpp
  LIBS hsvsim_golden hsvsim_test_support)
hsvsim_add_test(stencil_rasterizer_test SOURCES golden/stencil_rasterizer_test.cpp LIBS hsvsim_golden)
hsvsim_add_test(exactness_test SOURCES golden/exactness_test.cpp LIBS hsvsim_golden TIMEOUT 600)
hsvsim_add_test(stream_reader_test SOURCES stimuli/stream_reader_test.cpp LIBS hsvsim_stimuli)
hsvsim_add_test(random_frame_test SOURCES stimuli/random_frame_test.cpp LIBS hsvsim_stimuli)

hsvsim_add_test(opengl_conformance_test SOURCES golden/opengl_conformance_test.cpp
  LIBS hsvsim_opengl_reference TIMEOUT 600)

hsvsim_add_test(cli_test SOURCES app/cli_test.cpp LIBS hsvsim_stimuli)
target_compile_definitions(cli_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test hsvsim)

# TLM memory system
hsvsim_add_systemc_test(dram_timing_model_test SOURCES tlm/dram_timing_model_test.cpp LIBS hsvsim_tlm)
hsvsim_add_systemc_test(dram_write_queue_test SOURCES tlm/dram_write_queue_test.cpp LIBS hsvsim_tlm)
hsvsim_add_systemc_test(dram_test SOURCES tlm/dram_test.cpp LIBS hsvsim_tlm)
hsvsim_add_systemc_test(dram_at_test SOURCES tlm/dram_at_test.cpp LIBS hsvsim_tlm)
hsvsim_add_systemc_test(router_test SOURCES tlm/router_test.cpp LIBS hsvsim_tlm)
hsvsim_add_systemc_test(transaction_trace_test SOURCES tlm/transaction_trace_test.cpp LIBS hsvsim_tlm)
hsvsim_add_systemc_test(cache_test SOURCES tlm/cache_test.cpp LIBS hsvsim_tlm)
hsvsim_add_systemc_test(cache_at_test SOURCES tlm/cache_at_test.cpp LIBS hsvsim_tlm)

hsvsim_add_test(gltf_model_test SOURCES stimuli/gltf_model_test.cpp LIBS hsvsim_stimuli)
hsvsim_add_test(stepped_tiers_test SOURCES stimuli/stepped_tiers_test.cpp LIBS hsvsim_stimuli)
hsvsim_add_test(boxes_object_test SOURCES stimuli/boxes_object_test.cpp LIBS hsvsim_stimuli)
target_compile_definitions(gltf_model_test PRIVATE HSVSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/stimuli/scenes/models")
hsvsim_add_test(bad_input_test SOURCES stimuli/bad_input_test.cpp LIBS hsvsim_stimuli)
target_compile_definitions(bad_input_test PRIVATE
  HSVSIM_BAD_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/bad_input"
  HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hsvsim_add_test(mesh_shadow_volume_test SOURCES stimuli/mesh_shadow_volume_test.cpp LIBS hsvsim_stimuli TIMEOUT 300)
target_compile_definitions(mesh_shadow_volume_test PRIVATE HSVSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/stimuli/scenes/models")
hsvsim_add_test(submission_order_test SOURCES stimuli/submission_order_test.cpp LIBS hsvsim_stimuli
  TIMEOUT 300)
hsvsim_add_test(scene_test SOURCES stimuli/scene_test.cpp support/ray_caster.cpp LIBS hsvsim_stimuli TIMEOUT 900)
hsvsim_add_test(paper_scene_statistics_test SOURCES stimuli/paper_scene_statistics_test.cpp
  LIBS hsvsim_stimuli TIMEOUT 600)

# Hardware units and the whole pipeline
add_library(hsvsim_pipeline_test_support STATIC support/pipeline_check.cpp)
target_link_libraries(hsvsim_pipeline_test_support PUBLIC hsvsim_testbench hsvsim_test_support)
# Each pipeline test's timing mode, compiled once for all of them.
add_library(hsvsim_timing_lt OBJECT support/timing_lt.cpp)
add_library(hsvsim_timing_at OBJECT support/timing_at.cpp)
target_link_libraries(hsvsim_timing_lt PRIVATE hsvsim_pipeline_test_support)
target_link_libraries(hsvsim_timing_at PRIVATE hsvsim_pipeline_test_support)
hsvsim_add_pipeline_test(pipeline_random_test SOURCES modules/pipeline_random_test.cpp TIMEOUT 300)
hsvsim_add_pipeline_test(pipeline_scene_test SOURCES modules/pipeline_scene_test.cpp TIMEOUT 300)
hsvsim_add_pipeline_test(pipeline_degraded_test SOURCES modules/pipeline_degraded_test.cpp TIMEOUT 300)
hsvsim_add_systemc_test(watchdog_test SOURCES modules/watchdog_test.cpp LIBS hsvsim_modules)
hsvsim_add_systemc_test(run_cli_test SOURCES app/run_cli_test.cpp LIBS hsvsim_report TIMEOUT 300)
target_compile_definitions(run_cli_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(run_cli_test hsvsim)
hsvsim_add_test(progress_cli_test SOURCES app/progress_cli_test.cpp TIMEOUT 300)
target_compile_definitions(progress_cli_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>")
target_link_libraries(progress_cli_test PRIVATE util)  # forkpty
add_dependencies(progress_cli_test hsvsim)
hsvsim_add_test(config_cli_test SOURCES app/config_cli_test.cpp TIMEOUT 300)
target_compile_definitions(config_cli_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(config_cli_test hsvsim)
hsvsim_add_test(content_hash_test SOURCES sweep/content_hash_test.cpp LIBS hsvsim_sweep_documents)
hsvsim_add_systemc_test(verify_generator_test SOURCES verify/verify_generator_test.cpp
  LIBS hsvsim_verify)
hsvsim_add_test(sweep_spec_test SOURCES sweep/sweep_spec_test.cpp LIBS hsvsim_sweep_documents)
hsvsim_add_test(sweep_cli_test SOURCES sweep/sweep_cli_test.cpp TIMEOUT 300)
target_compile_definitions(sweep_cli_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(sweep_cli_test PRIVATE util)  # forkpty
add_dependencies(sweep_cli_test hsvsim)
hsvsim_add_systemc_test(perturbations_test SOURCES sweep/perturbations_test.cpp LIBS hsvsim_sweep)
hsvsim_add_test(bottleneck_cli_test SOURCES sweep/bottleneck_cli_test.cpp TIMEOUT 300)
target_compile_definitions(bottleneck_cli_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>")
add_dependencies(bottleneck_cli_test hsvsim)
hsvsim_add_test(sweep_robustness_test SOURCES sweep/sweep_robustness_test.cpp TIMEOUT 300)
hsvsim_add_test(run_diff_test SOURCES sweep/run_diff_test.cpp LIBS hsvsim_sweep_documents
  TIMEOUT 300)
target_compile_definitions(run_diff_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>")
add_dependencies(run_diff_test hsvsim)
target_compile_definitions(sweep_robustness_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sweep_robustness_test hsvsim)
hsvsim_add_test(slurm_sweep_test SOURCES sweep/slurm_sweep_test.cpp TIMEOUT 400)
target_compile_definitions(slurm_sweep_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(slurm_sweep_test hsvsim)
hsvsim_add_test(sweep_plot_test SOURCES sweep/sweep_plot_test.cpp TIMEOUT 120)
target_compile_definitions(sweep_plot_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hsvsim_add_test(validation_markdown_test SOURCES report/validation_markdown_test.cpp
  TIMEOUT 120)
target_compile_definitions(validation_markdown_test PRIVATE
  HSVSIM_BINARY="$<TARGET_FILE:hsvsim>" HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hsvsim_add_test(output_safety_test SOURCES app/output_safety_test.cpp TIMEOUT 300)
target_compile_definitions(output_safety_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(output_safety_test hsvsim)
if(HSVSIM_SANITIZE)
  target_compile_definitions(output_safety_test PRIVATE HSVSIM_SANITIZE)
endif()
hsvsim_add_systemc_test(z_unit_test SOURCES modules/z_unit_test.cpp LIBS hsvsim_modules)
hsvsim_add_systemc_test(delay_stream_test SOURCES modules/delay_stream_test.cpp LIBS hsvsim_modules)
hsvsim_add_systemc_test(psv_pool_test SOURCES modules/psv_pool_test.cpp LIBS hsvsim_modules)
hsvsim_add_systemc_test(control_port_test SOURCES modules/control_port_test.cpp LIBS hsvsim_modules)
hsvsim_add_systemc_test(psv_line_buffer_test SOURCES modules/psv_line_buffer_test.cpp
  LIBS hsvsim_modules)
hsvsim_add_systemc_test(setup_unit_test SOURCES modules/setup_unit_test.cpp LIBS hsvsim_modules)
hsvsim_add_systemc_test(stage1_test SOURCES modules/stage1_test.cpp LIBS hsvsim_modules)
hsvsim_add_systemc_test(stage2_test SOURCES modules/stage2_test.cpp LIBS hsvsim_modules)
hsvsim_add_systemc_test(lighting_unit_test SOURCES modules/lighting_unit_test.cpp LIBS hsvsim_modules)
hsvsim_add_test(pipeline_config_test SOURCES config/pipeline_config_test.cpp LIBS hsvsim_config)
target_compile_definitions(pipeline_config_test PRIVATE HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hsvsim_add_pipeline_test(pipeline_shared_sample_test SOURCES modules/pipeline_shared_sample_test.cpp TIMEOUT 300)
hsvsim_add_systemc_test(wave_trace_test SOURCES testbench/wave_trace_test.cpp LIBS hsvsim_testbench)
hsvsim_add_systemc_test(bound_test SOURCES report/bound_test.cpp LIBS hsvsim_report)
hsvsim_add_systemc_test(bottleneck_test SOURCES report/bottleneck_test.cpp LIBS hsvsim_report)
hsvsim_add_systemc_test(timing_accuracy_test SOURCES report/timing_accuracy_test.cpp LIBS hsvsim_report)
hsvsim_add_systemc_test(rtl_code_coverage_test SOURCES report/rtl_code_coverage_test.cpp LIBS hsvsim_report)
hsvsim_add_test(verify_cli_test SOURCES verify/verify_cli_test.cpp TIMEOUT 300)
target_compile_definitions(verify_cli_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(verify_cli_test hsvsim)
if(HSVSIM_SANITIZE)
  target_compile_definitions(verify_cli_test PRIVATE HSVSIM_SANITIZE)
endif()
hsvsim_add_systemc_test(coverage_report_test SOURCES verify/coverage_report_test.cpp
  LIBS hsvsim_verify)

# RTL blocks behind their transactors (rtl/), and `verilator --lint-only -Wall` on each block,
# as designed and as its mutant schema.
find_program(HSVSIM_VERILATOR_LINT verilator REQUIRED)
foreach(block_source IN LISTS HSVSIM_RTL_SOURCES)
  get_filename_component(block ${block_source} NAME_WE)
  get_filename_component(rtl_dir ${block_source} DIRECTORY)
  add_test(NAME RtlLint.${block}
           COMMAND ${HSVSIM_VERILATOR_LINT} --lint-only -Wall -y ${rtl_dir} ${block_source})
  add_test(NAME RtlLint.${block}__mutants
           COMMAND ${HSVSIM_VERILATOR_LINT} --lint-only -Wall -DHSVSIM_MUTANTS -y ${rtl_dir}
                   ${block_source})
  set_tests_properties(RtlLint.${block} RtlLint.${block}__mutants PROPERTIES TIMEOUT 60)
endforeach()
hsvsim_add_systemc_test(psv_pool_transactor_test SOURCES rtl/psv_pool_transactor_test.cpp
  LIBS hsvsim_rtl hsvsim_rtl_model_headers hsvsim_stimuli)
hsvsim_add_systemc_test(delay_stream_transactor_test SOURCES rtl/delay_stream_transactor_test.cpp
  LIBS hsvsim_rtl hsvsim_rtl_model_headers hsvsim_stimuli)
hsvsim_add_pipeline_test(rtl_pipeline_test SOURCES rtl/rtl_pipeline_test.cpp TIMEOUT 300)
find_program(HSVSIM_VERILATOR_COVERAGE verilator_coverage REQUIRED)
hsvsim_add_systemc_test(rtl_coverage_cli_test SOURCES rtl/rtl_coverage_cli_test.cpp
  LIBS hsvsim_report TIMEOUT 300)
target_compile_definitions(rtl_coverage_cli_test PRIVATE HSVSIM_BINARY="$<TARGET_FILE:hsvsim>"
  HSVSIM_VERILATOR_COVERAGE="${HSVSIM_VERILATOR_COVERAGE}")
add_dependencies(rtl_coverage_cli_test hsvsim)
# The RTL regression: every built-in scene's frame 0 and verify's seeds 1..100, every RTL
# block on (scripts/rtl_regression.sh).
hsvsim_test_timeout(rtl_regression_timeout 600)
add_test(NAME RtlRegression.BuiltInScenesAndSeedsAreExact
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/rtl_regression.sh ${CMAKE_BINARY_DIR})
# COST: CTest starts the longest test first, also in a clean build with no timings of its
# own, so that it does not run alone at the end of `ctest -j`.
set_tests_properties(RtlRegression.BuiltInScenesAndSeedsAreExact PROPERTIES
                     TIMEOUT ${rtl_regression_timeout} ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0"
                     COST 1000)
hsvsim_add_systemc_test(stage2_decide_transactor_test
  SOURCES rtl/stage2_decide_transactor_test.cpp LIBS hsvsim_rtl hsvsim_rtl_model_headers)

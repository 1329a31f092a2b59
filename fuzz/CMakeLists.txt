# libFuzzer targets for every parser (docs/fuzzing.md). Built only with clang and
# HSVSIM_FUZZ=ON; the project's libraries are then instrumented for coverage as well.
function(hsvsim_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

hsvsim_add_fuzzer(stream_reader_fuzz LIBS hsvsim_stimuli)
hsvsim_add_fuzzer(scene_fuzz LIBS hsvsim_stimuli)
hsvsim_add_fuzzer(gltf_fuzz LIBS hsvsim_stimuli)
hsvsim_add_fuzzer(config_fuzz LIBS hsvsim_config)
hsvsim_add_fuzzer(sweep_spec_fuzz LIBS hsvsim_sweep_documents)
hsvsim_add_fuzzer(sweep_state_fuzz LIBS hsvsim_sweep_documents)

# rtl/: synthesizable SystemVerilog of hardware blocks (docs/rtl.md), Verilated into SystemC
# models (hsvsim_rtl_models) and joined to the TLM pipeline by transactors (hsvsim_rtl).
find_package(verilator 5 REQUIRED HINTS /usr/share/verilator)

set(HSVSIM_RTL_BLOCKS psv_pool stage2_decide delay_stream)

# Verilator's SystemC target, on the project's SystemC (found by pkg-config).
if(NOT TARGET Verilator::systemc)
  add_library(Verilator::systemc INTERFACE IMPORTED)
  target_link_libraries(Verilator::systemc INTERFACE PkgConfig::SYSTEMC)
endif()

# The Verilated models and Verilator's runtime, without the project's warnings (generated
# code). Their messages go through rtl/verilator_messages.h, not to stdout.
add_library(hsvsim_rtl_models STATIC code_coverage_data.cpp verilator_messages.cpp)
target_include_directories(hsvsim_rtl_models PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(hsvsim_rtl_models PUBLIC VL_PRINTF=hsvsim_verilator_print)
target_compile_options(hsvsim_rtl_models PUBLIC
  "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/verilator_messages.h")
if(HSVSIM_SANITIZE)
  target_compile_options(hsvsim_rtl_models PRIVATE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
endif()
# Each block three times (docs/rtl.md, "Builds"): V<block> as designed; V<block>__coverage
# with Verilator's line and toggle coverage (--coverage), which --rtl-coverage runs; and
# V<block>__mutants, the mutant schema: every mutation of the block compiled in
# (HSVSIM_MUTANTS), the one its mutation_i pin names acting (modules/rtl_mutations.h).
set(HSVSIM_RTL_MODELS "")
foreach(block IN LISTS HSVSIM_RTL_BLOCKS)
  set(sources SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${block}.sv)
  set(arguments --assert -Wall -y ${CMAKE_CURRENT_SOURCE_DIR})
  verilate(hsvsim_rtl_models SYSTEMC ${sources} PREFIX V${block}
    DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/V${block} VERILATOR_ARGS ${arguments})
  verilate(hsvsim_rtl_models SYSTEMC COVERAGE ${sources} PREFIX V${block}__coverage
    DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/V${block}__coverage VERILATOR_ARGS ${arguments})
  verilate(hsvsim_rtl_models SYSTEMC ${sources} PREFIX V${block}__mutants
    DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/V${block}__mutants
    VERILATOR_ARGS ${arguments} -DHSVSIM_MUTANTS)
  list(APPEND HSVSIM_RTL_MODELS ${block} ${block}__coverage ${block}__mutants)
endforeach()
target_link_libraries(hsvsim_rtl_models PUBLIC PkgConfig::SYSTEMC)

# The transactors: each block behind its TLM twin's interface.
add_library(hsvsim_rtl block_build.cpp delay_stream_transactor.cpp pin_coverage.cpp
  psv_pool_transactor.cpp
  stage2_decide_transactor.cpp)
target_link_libraries(hsvsim_rtl PUBLIC hsvsim_modules hsvsim_rtl_models)
# Verilator's headers and the generated ones as system headers: their warnings are not ours.
# The transactors include them, and so do the tests that drive a block's pins themselves.
add_library(hsvsim_rtl_model_headers INTERFACE)
target_include_directories(hsvsim_rtl_model_headers SYSTEM INTERFACE ${VERILATOR_ROOT}/include)
foreach(model IN LISTS HSVSIM_RTL_MODELS)
  target_include_directories(hsvsim_rtl_model_headers SYSTEM INTERFACE
    ${CMAKE_CURRENT_BINARY_DIR}/V${model})
endforeach()
target_link_libraries(hsvsim_rtl PRIVATE hsvsim_rtl_model_headers)

# `verilator --lint-only -Wall` on every block (its submodules found in rtl/), as a test
# (tests/CMakeLists.txt) and in CI.
set(HSVSIM_RTL_SOURCES "")
foreach(block IN LISTS HSVSIM_RTL_BLOCKS)
  list(APPEND HSVSIM_RTL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${block}.sv)
endforeach()
set(HSVSIM_RTL_SOURCES ${HSVSIM_RTL_SOURCES} PARENT_SCOPE)
set(HSVSIM_VERILATOR ${VERILATOR_BIN} PARENT_SCOPE)

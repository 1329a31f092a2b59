cmake_minimum_required(VERSION 3.25)
project(hsvsim VERSION 0.1.0 LANGUAGES CXX)

# Debian's SystemC 2.3.4 is built for C++17; C++20 fails to link against it.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HSVSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HSVSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HSVSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(HSVSIM_FUZZ "Build the libFuzzer targets under fuzz/ (clang only)" OFF)

# Warnings and floating-point determinism for every project target. FMA contraction
# is off so that depth values do not depend on the compiler or the CPU.
add_library(hsvsim_options INTERFACE)
target_compile_options(hsvsim_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -ffp-contract=off)
if(HSVSIM_SANITIZE)
  target_compile_options(hsvsim_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(hsvsim_options INTERFACE -fsanitize=address,undefined)
endif()
if(HSVSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HSVSIM_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for libFuzzer in every project library. Branch-free code
  # uses & on booleans on purpose, which clang would warn of at every include.
  target_compile_options(hsvsim_options INTERFACE -fsanitize=fuzzer-no-link
                         -Wno-bitwise-instead-of-logical)
endif()
target_include_directories(hsvsim_options INTERFACE ${PROJECT_SOURCE_DIR})

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)

add_subdirectory(golden)
add_subdirectory(config)
add_subdirectory(stimuli)
add_subdirectory(tlm)
add_subdirectory(modules)
add_subdirectory(rtl)
add_subdirectory(testbench)
add_subdirectory(report)
add_subdirectory(sweep)
add_subdirectory(verify)
add_subdirectory(app)

if(HSVSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HSVSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HSVSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

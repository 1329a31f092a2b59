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

# The data hsvsim reads at run time (config/data_directory.h): in the build tree,
# share/hsvsim links to the sources, as an installed prefix holds them in share/hsvsim.
set(HSVSIM_DATA_LINKS configs:configs scenes:stimuli/scenes sweeps:sweeps waves:waves)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/hsvsim)
foreach(link ${HSVSIM_DATA_LINKS})
  string(REPLACE ":" ";" link ${link})
  list(GET link 0 name)
  list(GET link 1 source)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${source} ${CMAKE_BINARY_DIR}/share/hsvsim/${name} SYMBOLIC)
endforeach()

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

# cmake --install and cpack -G DEB (docs/cli.md, "Installing"): the executable in bin/, its
# data in share/hsvsim/ (where the installed binary looks for them), the docs in
# share/doc/hsvsim/.
include(GNUInstallDirs)
set(HSVSIM_INSTALL_DATA ${CMAKE_INSTALL_DATADIR}/hsvsim)
install(TARGETS hsvsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY configs/ DESTINATION ${HSVSIM_INSTALL_DATA}/configs)
install(DIRECTORY stimuli/scenes/ DESTINATION ${HSVSIM_INSTALL_DATA}/scenes)
install(DIRECTORY sweeps/ DESTINATION ${HSVSIM_INSTALL_DATA}/sweeps)
install(FILES waves/hsvsim.gtkw waves/rtl.gtkw DESTINATION ${HSVSIM_INSTALL_DATA}/waves)
install(PROGRAMS scripts/plot_sweep.py DESTINATION ${HSVSIM_INSTALL_DATA}/scripts)
install(FILES README.md LICENSE CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hsvsim)
set(CPACK_PACKAGE_CONTACT "hsvsim developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "SystemC/TLM-2.0 model of hierarchical shadow volume hardware, with a golden model")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib, gtkwave")
include(CPack)

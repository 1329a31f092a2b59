# config/: the configuration, without SystemC: the parameter table (the one declaration of
# every key), PipelineConfig with the memory system's cache and DRAM configurations, the
# reader of configuration documents with --set, named configurations, and the bounded input
# files and JSON reader that scenes share.
add_library(hsvsim_config
  build_info.cpp
  cache_config.cpp
  data_directory.cpp
  dotted_key.cpp
  dram_config.cpp
  input_file.cpp
  json_document.cpp
  named_configuration.cpp
  parameter.cpp
  parameter_table.cpp
  pipeline_config.cpp
  printable_text.cpp
  run_configuration.cpp)
target_link_libraries(hsvsim_config PUBLIC hsvsim_golden nlohmann_json::nlohmann_json)

# The build's identity (config/build_info.h), looked up at every build by config/build_id.cmake
# into a generated header that changes only with the commit.
set(build_id_header ${CMAKE_CURRENT_BINARY_DIR}/generated/config/build_id.h)
add_custom_target(hsvsim_build_id
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_id_header}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_id.cmake
  BYPRODUCTS ${build_id_header}
  VERBATIM)
add_dependencies(hsvsim_config hsvsim_build_id)
target_include_directories(hsvsim_config PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

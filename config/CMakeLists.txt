# config/: the configuration, without SystemC: the parameter table (the one declaration of
# every key), PipelineConfig with the memory system's cache and DRAM configurations, the
# reader of configuration documents with --set, named configurations, and the bounded input
# files and JSON reader that scenes share.
add_library(hsvsim_config
  cache_config.cpp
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
target_compile_definitions(hsvsim_config PRIVATE HSVSIM_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")

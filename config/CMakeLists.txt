# config/: configuration without SystemC: the error every configuration reader throws, the one
# writer of a dotted key into a configuration document (--set and sweep specs), and the
# named configurations of configs/.
add_library(hsvsim_config dotted_key.cpp named_configuration.cpp printable_text.cpp)
target_link_libraries(hsvsim_config PUBLIC hsvsim_options nlohmann_json::nlohmann_json)
target_compile_definitions(hsvsim_config PRIVATE HSVSIM_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")

# Configuration without SystemC: the error every configuration reader throws and the one
# writer of a dotted key into a configuration document (--set and sweep specs).
add_library(hsvsim_config dotted_key.cpp printable_text.cpp)
target_link_libraries(hsvsim_config PUBLIC hsvsim_options nlohmann_json::nlohmann_json)

add_library(hsvsim_tlm
  dram.cpp
  fault.cpp
  dram_config.cpp
  dram_controller.cpp
  cache.cpp
  cache_at.cpp
  dram_timing_model.cpp
  memory_config.cpp
  memory_map.cpp
  router.cpp
  payload_pool.cpp
  queued_target.cpp
  request_sender.cpp
  response_sender.cpp
  sparse_memory.cpp
  statistics.cpp)
target_link_libraries(hsvsim_tlm PUBLIC hsvsim_options PkgConfig::SYSTEMC nlohmann_json::nlohmann_json)

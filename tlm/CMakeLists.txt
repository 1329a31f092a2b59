# tlm/: the TLM-2.0 memory system (namespace mem): DRAM and its controller, caches, router,
# memory map, traffic classes, statistics, coverage, the fault trigger and the memory
# system's faults.
add_library(hsvsim_tlm
  coverage.cpp
  memory_coverage.cpp
  dram.cpp
  dram_controller.cpp
  dram_write_queue.cpp
  cache.cpp
  cache_at.cpp
  dram_timing_model.cpp
  memory_map.cpp
  router.cpp
  payload_pool.cpp
  queued_target.cpp
  request_sender.cpp
  response_sender.cpp
  sparse_memory.cpp
  statistics.cpp
  transaction_trace.cpp)
target_link_libraries(hsvsim_tlm PUBLIC hsvsim_config hsvsim_options PkgConfig::SYSTEMC nlohmann_json::nlohmann_json)

# modules/: the hardware units as SystemC modules and the pipeline that wires
# them over the memory system.
add_library(hsvsim_modules
  control_port.cpp
  delay_stream.cpp
  delay_stream_controller.cpp
  depth_snapshot.cpp
  fault_catalog.cpp
  frame_layout.cpp
  lighting_unit.cpp
  memory_port.cpp
  memory_system.cpp
  pipeline_tokens.cpp
  psv_buffer_pool.cpp
  psv_free_list.cpp
  psv_pool.cpp
  ring_entries.cpp
  rtl_mutations.cpp
  setup_unit.cpp
  socket_binder.cpp
  stage1.cpp
  stage2.cpp
  tile_decision.cpp
  tile_fetch_queue.cpp
  twin_disagreement.cpp
  unit.cpp
  unit_activity.cpp
  unit_coverage.cpp
  watchdog.cpp
  z_unit.cpp)
target_link_libraries(hsvsim_modules PUBLIC hsvsim_golden hsvsim_tlm)
target_include_directories(hsvsim_modules SYSTEM PRIVATE
  ${PROJECT_SOURCE_DIR}/third_party/tlm2_base_protocol_checker)

# The pipeline: the units above, each as its TLM unit or its RTL twin (rtl/, rtl.*).
add_library(hsvsim_pipeline pipeline.cpp)
target_link_libraries(hsvsim_pipeline PUBLIC hsvsim_modules hsvsim_rtl)

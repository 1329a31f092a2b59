# golden/: the reference model, plain C++17 and GLM, no SystemC: clipping, setup,
# rasterization, depth, stencil, the algorithms BF, DB, H and H+DB, and their counters.
add_library(hsvsim_golden
  algorithm.cpp
  brute_force_tiles.cpp
  clipper.cpp
  counters.cpp
  delay_stream_decoder.cpp
  delay_stream_encoder.cpp
  depth_bounds_precondition.cpp
  depth_buffer.cpp
  frame_context.cpp
  hierarchical_pass.cpp
  mask_comparison.cpp
  prepared_volume.cpp
  raster_triangle.cpp
  shadow_renderer.cpp
  stencil_rasterizer.cpp
  tile_tests.cpp
  triangle_setup.cpp)
target_link_libraries(hsvsim_golden PUBLIC hsvsim_options glm::glm)

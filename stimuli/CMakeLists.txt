# stimuli/: the scene front end: glTF loading, procedural scenes, walkthroughs, shadow-volume
# construction, the stream format (reader, writer) and output files.
add_library(hsvsim_stimuli
  frame_assembler.cpp
  gltf_model.cpp
  gltf_source.cpp
  frame_builder.cpp
  mesh_shadow_volume.cpp
  output_file.cpp
  procedural_stream.cpp
  random_frame.cpp
  scene_description.cpp
  shadow_volume_builder.cpp
  stepped_tiers.cpp
  submission_order.cpp
  stream_reader.cpp
  stream_writer.cpp
  walkthrough.cpp
  window_prism.cpp)
target_link_libraries(hsvsim_stimuli PUBLIC hsvsim_config hsvsim_golden PRIVATE TinyGLTF::TinyGLTF)


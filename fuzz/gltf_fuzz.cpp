// Fuzz target: the glTF loading path, .gltf and .glb (an input starting with the GLB magic
// is written as .glb), through tinygltf to posed triangles at two animation times. Every
// input either loads or gives a GltfError naming the file.

#include <cstdint>
#include <cstring>

#include "fuzz/fuzz_input_file.h"
#include "stimuli/gltf_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string path = hsvsim::fuzz::writeFuzzInput(data, size, binary ? ".glb" : ".gltf");
  try {
    const hsvsim::stimuli::GltfModel model = hsvsim::stimuli::GltfModel::load(path);
    for (int a = 0; a < model.animationCount() && a < 2; ++a) model.pose(0.5, a);
  } catch (const hsvsim::stimuli::GltfError&) {
  }
  return 0;
}

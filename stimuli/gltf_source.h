#pragma once
// The bytes of a glTF 2.0 model, checked before tinygltf parses them. tinygltf 2.7.0 trusts
// a GLB's chunk lengths (reading past the end of the file), recurses without bound into
// nested JSON, and silently replaces invalid values (a negative byteOffset) by defaults;
// this layer refuses all of that with a GltfError naming the file and the key.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hsvsim::stimuli {

// A glTF or GLB model and every buffer it names (docs/limits.md).
inline constexpr std::uint64_t kMaxModelFileBytes = 1ull << 30;

struct GltfSource {
  std::string bytes;                      // the whole file
  bool binary = false;                    // a GLB container
  std::string_view json;                  // the JSON document (inside `bytes`)
  std::vector<std::string> buffer_files;  // the external buffers it names, each checked
};

// Reads `path` (a .glb is a GLB container, anything else JSON) within kMaxModelFileBytes and
// checks the container, the JSON's nesting and the numeric fields of accessors, buffer
// views and buffers against the glTF 2.0 specification; every external buffer must be a
// regular file beside the model.
GltfSource readGltfSource(const std::string& path);

}  // namespace hsvsim::stimuli

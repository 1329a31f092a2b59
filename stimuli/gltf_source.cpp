#include "stimuli/gltf_source.h"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "config/input_file.h"
#include "config/json_document.h"
#include "stimuli/gltf_model.h"

namespace hsvsim::stimuli {
namespace {

using Json = nlohmann::json;

constexpr std::uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr std::size_t kGlbHeaderBytes = 12, kChunkHeaderBytes = 8;

std::uint32_t loadU32(const std::string& bytes, std::size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + at;
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

// The JSON chunk of a GLB container, after checking the header and every chunk's extent
// against the file (glTF 2.0 section 4.4).
std::string_view glbJson(const std::string& bytes, const std::string& path) {
  auto fail = [&](const std::string& what) { throw GltfError(path + ": " + what); };
  if (bytes.size() < kGlbHeaderBytes + kChunkHeaderBytes) fail("too short for a GLB container");
  if (loadU32(bytes, 0) != kGlbMagic) fail("not a GLB container (no 'glTF' magic)");
  if (const std::uint32_t version = loadU32(bytes, 4); version != 2) {
    fail("GLB version " + std::to_string(version) + ", only version 2 (glTF 2.0) is supported");
  }
  if (const std::uint32_t length = loadU32(bytes, 8); length != bytes.size()) {
    fail("GLB header gives a length of " + std::to_string(length) + " bytes, the file has " +
         std::to_string(bytes.size()));
  }
  std::string_view json;
  std::size_t at = kGlbHeaderBytes;
  for (int chunk = 0; at < bytes.size(); ++chunk) {
    if (bytes.size() - at < kChunkHeaderBytes) {
      fail("GLB chunk " + std::to_string(chunk) + " at byte " + std::to_string(at) +
           ": header runs past the end of the file");
    }
    const std::uint64_t length = loadU32(bytes, at), type = loadU32(bytes, at + 4);
    const std::size_t data = at + kChunkHeaderBytes;
    if (length > bytes.size() - data) {
      fail("GLB chunk " + std::to_string(chunk) + " at byte " + std::to_string(at) + ": length " +
           std::to_string(length) + " runs " + std::to_string(length - (bytes.size() - data)) +
           " bytes past the end of the file");
    }
    if (length % 4 != 0) {
      fail("GLB chunk " + std::to_string(chunk) + ": length " + std::to_string(length) +
           " is not a multiple of 4");
    }
    if (chunk == 0 && type != kJsonChunk) fail("GLB chunk 0 is not the JSON chunk");
    if (chunk == 1 && type != kBinChunk) fail("GLB chunk 1 is not a BIN chunk");
    if (chunk == 0) json = std::string_view(bytes).substr(data, static_cast<std::size_t>(length));
    at = data + static_cast<std::size_t>(length);
  }
  if (json.empty()) fail("GLB JSON chunk is empty");
  return json;
}

// Fields tinygltf reads as unsigned and, when negative or fractional, silently replaces.
void requireIndex(const Json& object, const char* field, const std::string& where,
                  const std::string& path) {
  const auto it = object.find(field);
  if (it == object.end()) return;
  if (!it->is_number_unsigned()) {
    throw GltfError(path + ": " + where + "." + field + ": must be a non-negative integer, not " +
                    it->dump());
  }
}

// A URI's %XX escapes decoded, as tinygltf decodes a buffer's before opening it.
std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out.push_back(static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

// An external buffer must be a regular file beside the model (tinygltf would otherwise
// report a device or an absolute path as "File not found").
// Returns the file, or empty for a buffer without one (a data URI, or a GLB's own chunk).
std::string checkBufferUri(const Json& buffer, const std::string& where, const std::string& path) {
  const auto it = buffer.find("uri");
  if (it == buffer.end() || !it->is_string()) return {};
  const std::string uri = it->get<std::string>();
  if (uri.rfind("data:", 0) == 0) return {};
  const std::string key = path + ": " + where + ".uri '" + uri + "': ";
  if (!uri.empty() && uri.front() == '/') {
    throw GltfError(key + "an absolute path; glTF names buffers relative to the model");
  }
  std::string file = (std::filesystem::path(path).parent_path() / percentDecoded(uri)).string();
  try {
    config::requireRegularFile(file);
  } catch (const config::InputError& e) {
    throw GltfError(key + e.what());
  }
  return file;
}

// Each element of the top-level array `name` that is an object, with its "name[i]" key.
template <typename Fn>
void forEachElement(const Json& document, const char* name, Fn&& fn) {
  const auto it = document.find(name);
  if (it == document.end() || !it->is_array()) return;
  for (std::size_t i = 0; i < it->size(); ++i) {
    if ((*it)[i].is_object()) fn((*it)[i], std::string(name) + "[" + std::to_string(i) + "]");
  }
}

void checkFields(const Json& document, const std::string& path,
                 std::vector<std::string>& buffer_files) {
  if (!document.is_object()) throw GltfError(path + ": the glTF document is not a JSON object");
  forEachElement(document, "accessors", [&](const Json& a, const std::string& where) {
    for (const char* f : {"bufferView", "byteOffset", "count", "componentType"}) {
      requireIndex(a, f, where, path);
    }
    if (const auto it = a.find("componentType"); it != a.end()) {
      const std::uint64_t t = it->get<std::uint64_t>();
      // BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT, UNSIGNED_INT, FLOAT (glTF 2.0 3.6.2).
      if (t != 5120 && t != 5121 && t != 5122 && t != 5123 && t != 5125 && t != 5126) {
        throw GltfError(path + ": " + where + ".componentType: " + std::to_string(t) +
                        " is not a glTF 2.0 component type (5120, 5121, 5122, 5123, 5125 or "
                        "5126; 5130, DOUBLE, belongs to glTF 1.0)");
      }
    }
  });
  forEachElement(document, "bufferViews", [&](const Json& v, const std::string& where) {
    for (const char* f : {"buffer", "byteOffset", "byteLength", "byteStride"}) {
      requireIndex(v, f, where, path);
    }
    if (const auto it = v.find("byteStride"); it != v.end()) {
      const std::uint64_t stride = it->get<std::uint64_t>();
      if (stride < 4 || stride > 252 || stride % 4 != 0) {
        throw GltfError(path + ": " + where + ".byteStride: " + std::to_string(stride) +
                        " is not a multiple of 4 in 4..252");
      }
    }
  });
  forEachElement(document, "buffers", [&](const Json& b, const std::string& where) {
    requireIndex(b, "byteLength", where, path);
    if (std::string file = checkBufferUri(b, where, path); !file.empty()) {
      buffer_files.push_back(std::move(file));
    }
  });
}

}  // namespace

GltfSource readGltfSource(const std::string& path) {
  GltfSource source;
  try {
    source.bytes = config::readInputFile(path, kMaxModelFileBytes);
  } catch (const config::InputError& e) {
    throw GltfError(e.what());
  }
  source.binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  source.json = source.binary ? glbJson(source.bytes, path) : std::string_view(source.bytes);
  Json document;
  try {
    document =
        config::parseJsonDocument(source.json, source.binary ? path + " (JSON chunk)" : path);
  } catch (const config::InputError& e) {
    throw GltfError(e.what());
  }
  checkFields(document, path, source.buffer_files);
  return source;
}

}  // namespace hsvsim::stimuli

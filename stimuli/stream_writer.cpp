#include "stimuli/stream_writer.h"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "stimuli/stream_error.h"
#include "stimuli/stream_format.h"
#include "stimuli/stream_record.h"

namespace hsvsim::stimuli {
namespace {

void appendFloat(std::string& out, float f) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, f);
  out.push_back(' ');
  out.append(buf, res.ptr);
}

void appendTriangle(std::string& out, const golden::ClipTriangle& t) {
  for (const glm::vec4& v : t.v) {
    for (int i = 0; i < 4; ++i) appendFloat(out, v[i]);
  }
}

void checkValues(const float* values, int count, const std::string& where) {
  for (int i = 0; i < count; ++i) {
    if (!isStorableCoordinate(values[i])) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", static_cast<double>(values[i]));
      throw StreamError(where + ": value " + value +
                        " cannot be stored (NaN, infinite or of magnitude above 1e18)");
    }
  }
}

// Everything the reader checks (frame_assembler.cpp), refused before a byte is written.
void checkStorable(const golden::Frame& frame, const std::string& path) {
  const std::string at = path + ": frame " + std::to_string(frame.index);
  checkValues(&frame.view_projection[0][0], 16, at + " camera");
  checkValues(&frame.light[0], 4, at + " light");
  for (std::size_t i = 0; i < frame.occluders.size(); ++i) {
    checkValues(&frame.occluders[i].v[0][0], 12, at + " occluder " + std::to_string(i));
  }
  for (const auto& v : frame.volumes) {
    const std::string volume = at + " volume " + std::to_string(v.id);
    if (v.bounds) {
      const float bounds[2] = {v.bounds->zmin, v.bounds->zmax};
      checkValues(bounds, 2, volume + " bounds");
    }
    for (std::size_t i = 0; i < v.triangles.size(); ++i) {
      checkValues(&v.triangles[i].v[0][0], 12, volume + " triangle " + std::to_string(i));
    }
  }
}

}  // namespace

StreamEncoding encodingForPath(const std::string& path) {
  const std::string_view p(path);
  return p.size() >= 5 && p.substr(p.size() - 5) == ".hsvb" ? StreamEncoding::Binary
                                                            : StreamEncoding::Text;
}

StreamWriter::StreamWriter(const std::string& path, StreamEncoding encoding)
    : path_(path), encoding_(encoding), out_(path) {
  if (encoding_ == StreamEncoding::Text) {
    put("hsvs 1\n", 7);
  } else {
    unsigned char header[8];
    std::memcpy(header, kBinaryMagic, 4);
    storeU32(header + 4, 1);
    put(header, 8);
  }
}

void StreamWriter::put(const void* data, std::size_t n) {
  out_.write(data, n);
}

void StreamWriter::write(const golden::Frame& frame) {
  checkStorable(frame, path_);
  if (encoding_ == StreamEncoding::Text) {
    writeText(frame);
  } else {
    writeBinary(frame);
  }
}

void StreamWriter::writeText(const golden::Frame& frame) {
  std::string out = "frame " + std::to_string(frame.index) + " " + std::to_string(frame.width) +
                    " " + std::to_string(frame.height) + "\ncamera";
  for (int i = 0; i < 16; ++i) appendFloat(out, frame.view_projection[i / 4][i % 4]);
  out += "\nlight";
  for (int i = 0; i < 4; ++i) appendFloat(out, frame.light[i]);
  out += "\n";
  for (const auto& t : frame.occluders) {
    out += "occluder";
    appendTriangle(out, t);
    out += "\n";
  }
  put(out.data(), out.size());
  for (const auto& v : frame.volumes) {
    out = "bsv " + std::to_string(v.id) +
          (v.method == golden::StencilMethod::ZFail ? " zfail" : " zpass");
    if (v.bounds) {
      out += " bounds";
      appendFloat(out, v.bounds->zmin);
      appendFloat(out, v.bounds->zmax);
    }
    out += "\n";
    for (const auto& t : v.triangles) {
      out += "sv";
      appendTriangle(out, t);
      out += "\n";
    }
    out += "esv\n";
    put(out.data(), out.size());
  }
  put("end_frame\n", 10);
}

void StreamWriter::writeBinary(const golden::Frame& frame) {
  std::vector<unsigned char> out;
  auto tag = [&](RecordKind k) { out.push_back(static_cast<unsigned char>(k)); };
  auto u32 = [&](std::uint32_t v) {
    unsigned char b[4];
    storeU32(b, v);
    out.insert(out.end(), b, b + 4);
  };
  auto f32 = [&](float f) {
    unsigned char b[4];
    storeF32(b, f);
    out.insert(out.end(), b, b + 4);
  };
  auto triangle = [&](const golden::ClipTriangle& t) {
    for (const glm::vec4& v : t.v) {
      for (int i = 0; i < 4; ++i) f32(v[i]);
    }
  };
  tag(RecordKind::Frame);
  u32(frame.index);
  u32(frame.width);
  u32(frame.height);
  tag(RecordKind::Camera);
  for (int i = 0; i < 16; ++i) f32(frame.view_projection[i / 4][i % 4]);
  tag(RecordKind::Light);
  for (int i = 0; i < 4; ++i) f32(frame.light[i]);
  for (const auto& t : frame.occluders) {
    tag(RecordKind::Occluder);
    triangle(t);
  }
  for (const auto& v : frame.volumes) {
    tag(RecordKind::BeginVolume);
    u32(v.id);
    out.push_back(v.method == golden::StencilMethod::ZFail ? 0 : 1);
    out.push_back(v.bounds ? 1 : 0);
    if (v.bounds) {
      f32(v.bounds->zmin);
      f32(v.bounds->zmax);
    }
    for (const auto& t : v.triangles) {
      tag(RecordKind::VolumeTriangle);
      triangle(t);
    }
    tag(RecordKind::EndVolume);
  }
  tag(RecordKind::EndFrame);
  put(out.data(), out.size());
}

void writeStream(const std::string& path, const std::vector<golden::Frame>& frames) {
  StreamWriter w(path, encodingForPath(path));
  for (const auto& f : frames) w.write(f);
  w.commit();
}

std::string describeFrame(const golden::Frame& frame) {
  std::size_t triangles = 0, zfail = 0;
  for (const auto& v : frame.volumes) {
    triangles += v.triangles.size();
    zfail += v.method == golden::StencilMethod::ZFail ? 1 : 0;
  }
  return std::to_string(frame.occluders.size()) + " occluder triangles, " +
         std::to_string(triangles) + " shadow-volume triangles in " +
         std::to_string(frame.volumes.size()) + " volumes (" + std::to_string(zfail) + " Z-fail, " +
         std::to_string(frame.volumes.size() - zfail) + " Z-pass)";
}

}  // namespace hsvsim::stimuli

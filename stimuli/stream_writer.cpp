#include "stimuli/stream_writer.h"

#include <charconv>
#include <stdexcept>
#include <string_view>
#include <vector>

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

}  // namespace

StreamEncoding encodingForPath(const std::string& path) {
  const std::string_view p(path);
  return p.size() >= 5 && p.substr(p.size() - 5) == ".hsvb" ? StreamEncoding::Binary
                                                            : StreamEncoding::Text;
}

StreamWriter::StreamWriter(const std::string& path, StreamEncoding encoding)
    : path_(path), temp_path_(path + ".partial"), encoding_(encoding) {
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (!file_) throw std::runtime_error(path + ": cannot open for writing");
  if (encoding_ == StreamEncoding::Text) {
    put("hsvs 1\n", 7);
  } else {
    unsigned char header[8];
    std::memcpy(header, kBinaryMagic, 4);
    storeU32(header + 4, 1);
    put(header, 8);
  }
}

StreamWriter::~StreamWriter() {
  if (file_) std::fclose(file_);
  if (!committed_) std::remove(temp_path_.c_str());
}

void StreamWriter::put(const void* data, std::size_t n) {
  if (std::fwrite(data, 1, n, file_) != n) throw std::runtime_error(path_ + ": write failed");
}

void StreamWriter::write(const golden::Frame& frame) {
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

void StreamWriter::commit() {
  if (std::fflush(file_) != 0 || std::ferror(file_)) {
    throw std::runtime_error(path_ + ": write failed");
  }
  std::fclose(file_);
  file_ = nullptr;
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error(path_ + ": cannot move output into place");
  }
  committed_ = true;
}

void writeStream(const std::string& path, const std::vector<golden::Frame>& frames) {
  StreamWriter w(path, encodingForPath(path));
  for (const auto& f : frames) w.write(f);
  w.commit();
}

}  // namespace hsvsim::stimuli

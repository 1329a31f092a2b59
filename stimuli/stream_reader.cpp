#include "stimuli/stream_reader.h"

#include <charconv>
#include <cstring>
#include <filesystem>
#include <string_view>

#include "stimuli/frame_assembler.h"
#include "stimuli/stream_error.h"
#include "stimuli/stream_format.h"

namespace hsvsim::stimuli {
namespace {

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  const std::size_t hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

// A stream is read as it goes, in bounded lines and records, so a pipe serves as well as a
// file (`--stream <(hsvsim stimuli ...)`); a directory is refused by name.
std::ifstream openStream(const std::string& path) {
  std::error_code error;  // a name too long for a path is no directory: the open says why
  if (std::filesystem::is_directory(path, error)) throw StreamError(path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StreamError(path + ": cannot open for reading");
  return in;
}

}  // namespace

class StreamReader::Impl {
 public:
  explicit Impl(const std::string& path) : path_(path), in_(openStream(path)) {
    char magic[4] = {};
    in_.read(magic, 4);
    const std::streamsize got = in_.gcount();
    binary_ = got == 4 && std::memcmp(magic, kBinaryMagic, 4) == 0;
    in_.clear();
    in_.seekg(0);
    offset_ = 0;
    if (binary_) readBinaryHeader();
  }

  bool next(golden::Frame& frame) { return binary_ ? nextBinary(frame) : nextText(frame); }

  bool binary_ = false;

 private:
  // ---- text ----
  // Reads one line into line_; false at end of file. Throws on an over-long line.
  bool readLine() {
    line_.clear();
    bool any = false;
    for (;;) {
      if (pos_ == len_) {
        in_.read(buf_, sizeof buf_);
        len_ = static_cast<std::size_t>(in_.gcount());
        pos_ = 0;
        if (len_ == 0) return any;
      }
      any = true;
      const char* start = buf_ + pos_;
      const void* nl = std::memchr(start, '\n', len_ - pos_);
      const std::size_t take = nl ? static_cast<const char*>(nl) - start : len_ - pos_;
      if (line_.size() + take > kMaxLineBytes) {
        throw StreamError(where(line_no_ + 1) + ": line longer than " +
                          std::to_string(kMaxLineBytes) + " bytes");
      }
      line_.append(start, take);
      pos_ += take;
      if (nl) {
        ++pos_;
        return true;
      }
    }
  }

  std::string where(std::uint64_t line) const { return path_ + ":" + std::to_string(line); }

  template <typename T>
  T parseNumber(std::string_view s, const std::string& w, const char* what) {
    T value{};
    const char* first = s.data();
    if constexpr (std::is_floating_point_v<T>) {
      if (!s.empty() && s[0] == '+') ++first;
    }
    const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range) {
      throw StreamError(w + ": " + what + " '" + std::string(s) + "' out of range");
    }
    if (ec != std::errc() || ptr != s.data() + s.size()) {
      throw StreamError(w + ": " + what + " '" + std::string(s) + "' is not a number");
    }
    return value;
  }

  void expectFields(const std::vector<std::string_view>& f, std::size_t n, const std::string& w) {
    if (f.size() != n) {
      throw StreamError(w + ": '" + std::string(f[0]) + "' takes " + std::to_string(n - 1) +
                        " fields, found " + std::to_string(f.size() - 1));
    }
  }

  void parseFloats(const std::vector<std::string_view>& f, std::size_t from, int count,
                   StreamRecord& r, const std::string& w) {
    for (int i = 0; i < count; ++i) r.floats[i] = parseNumber<float>(f[from + i], w, "value");
  }

  bool nextText(golden::Frame& frame) {
    while (readLine()) {
      ++line_no_;
      const auto f = splitFields(line_);
      if (f.empty()) continue;
      const std::string w = where(line_no_);
      if (!seen_header_) {
        if (f[0] != "hsvs") throw StreamError(w + ": expected header 'hsvs 1'");
        expectFields(f, 2, w);
        if (f[1] != "1") {
          throw StreamError(w + ": unsupported stream version '" + std::string(f[1]) + "'");
        }
        seen_header_ = true;
        continue;
      }
      StreamRecord r;
      const std::string_view key = f[0];
      if (key == "frame") {
        expectFields(f, 4, w);
        r.kind = RecordKind::Frame;
        for (int i = 0; i < 3; ++i) r.ints[i] = parseNumber<std::uint64_t>(f[1 + i], w, "integer");
      } else if (key == "camera") {
        expectFields(f, 17, w);
        r.kind = RecordKind::Camera;
        parseFloats(f, 1, 16, r, w);
      } else if (key == "light") {
        expectFields(f, 5, w);
        r.kind = RecordKind::Light;
        parseFloats(f, 1, 4, r, w);
      } else if (key == "occluder" || key == "sv") {
        expectFields(f, 13, w);
        r.kind = key == "sv" ? RecordKind::VolumeTriangle : RecordKind::Occluder;
        parseFloats(f, 1, 12, r, w);
      } else if (key == "bsv") {
        if (f.size() != 3 && f.size() != 6) {
          throw StreamError(w + ": 'bsv' takes 2 fields or 5 with bounds, found " +
                            std::to_string(f.size() - 1));
        }
        r.kind = RecordKind::BeginVolume;
        r.ints[0] = parseNumber<std::uint64_t>(f[1], w, "volume id");
        if (f[2] == "zfail") {
          r.method = golden::StencilMethod::ZFail;
        } else if (f[2] == "zpass") {
          r.method = golden::StencilMethod::ZPass;
        } else {
          throw StreamError(w + ": stencil method '" + std::string(f[2]) +
                            "' is neither 'zfail' nor 'zpass'");
        }
        if (f.size() == 6) {
          if (f[3] != "bounds") {
            throw StreamError(w + ": expected 'bounds', found '" + std::string(f[3]) + "'");
          }
          r.has_bounds = true;
          parseFloats(f, 4, 2, r, w);
        }
      } else if (key == "esv" || key == "end_frame") {
        expectFields(f, 1, w);
        r.kind = key == "esv" ? RecordKind::EndVolume : RecordKind::EndFrame;
      } else {
        throw StreamError(w + ": unknown record '" + std::string(key) + "'");
      }
      if (auto done = assembler_.add(r, w)) {
        frame = std::move(*done);
        return true;
      }
    }
    if (!seen_header_) throw StreamError(where(line_no_) + ": empty stream (no 'hsvs 1' header)");
    assembler_.finish(where(line_no_));
    return false;
  }

  // ---- binary ----
  bool readBytes(void* out, std::size_t n) {
    in_.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
    const auto got = static_cast<std::size_t>(in_.gcount());
    offset_ += got;
    return got == n;
  }

  std::string recordWhere() const {
    return path_ + ": record " + std::to_string(record_no_) + " at byte " +
           std::to_string(record_offset_);
  }

  void readBinaryHeader() {
    unsigned char header[8];
    if (!readBytes(header, 8)) throw StreamError(path_ + ": truncated binary header");
    const std::uint32_t version = loadU32(header + 4);
    if (version != 1) {
      throw StreamError(path_ + ": unsupported binary stream version " + std::to_string(version));
    }
  }

  void readPayload(unsigned char* p, std::size_t n) {
    if (!readBytes(p, n)) throw StreamError(recordWhere() + ": truncated record");
  }

  void loadFloats(const unsigned char* p, int count, StreamRecord& r) {
    for (int i = 0; i < count; ++i) r.floats[i] = loadF32(p + 4 * i);
  }

  bool nextBinary(golden::Frame& frame) {
    for (;;) {
      record_offset_ = offset_;
      ++record_no_;
      unsigned char tag = 0;
      if (!readBytes(&tag, 1)) {
        assembler_.finish(path_ + ": end of input");
        return false;
      }
      StreamRecord r;
      unsigned char p[64];
      switch (static_cast<RecordKind>(tag)) {
        case RecordKind::Frame:
          readPayload(p, 12);
          r.kind = RecordKind::Frame;
          for (int i = 0; i < 3; ++i) r.ints[i] = loadU32(p + 4 * i);
          break;
        case RecordKind::Camera:
          readPayload(p, 64);
          r.kind = RecordKind::Camera;
          loadFloats(p, 16, r);
          break;
        case RecordKind::Light:
          readPayload(p, 16);
          r.kind = RecordKind::Light;
          loadFloats(p, 4, r);
          break;
        case RecordKind::Occluder:
        case RecordKind::VolumeTriangle:
          readPayload(p, 48);
          r.kind = static_cast<RecordKind>(tag);
          loadFloats(p, 12, r);
          break;
        case RecordKind::BeginVolume:
          readPayload(p, 6);
          r.kind = RecordKind::BeginVolume;
          r.ints[0] = loadU32(p);
          if (p[4] > 1)
            throw StreamError(recordWhere() + ": stencil method " + std::to_string(p[4]) +
                              " unknown");
          r.method = p[4] == 0 ? golden::StencilMethod::ZFail : golden::StencilMethod::ZPass;
          if (p[5] > 1)
            throw StreamError(recordWhere() + ": bounds flag " + std::to_string(p[5]) +
                              " is not 0 or 1");
          r.has_bounds = p[5] == 1;
          if (r.has_bounds) {
            readPayload(p, 8);
            loadFloats(p, 2, r);
          }
          break;
        case RecordKind::EndVolume:
        case RecordKind::EndFrame:
          r.kind = static_cast<RecordKind>(tag);
          break;
        default:
          throw StreamError(recordWhere() + ": unknown record tag " + std::to_string(tag));
      }
      if (auto done = assembler_.add(r, recordWhere())) {
        frame = std::move(*done);
        return true;
      }
    }
  }

  std::string path_;
  std::ifstream in_;
  FrameAssembler assembler_;
  // text
  char buf_[1 << 16];
  std::size_t pos_ = 0, len_ = 0;
  std::string line_;
  std::uint64_t line_no_ = 0;
  bool seen_header_ = false;
  // binary
  std::uint64_t offset_ = 0, record_offset_ = 0, record_no_ = 0;
};

StreamReader::StreamReader(const std::string& path) : impl_(std::make_unique<Impl>(path)) {}
StreamReader::~StreamReader() = default;
bool StreamReader::next(golden::Frame& frame) {
  return impl_->next(frame);
}
bool StreamReader::isBinary() const {
  return impl_->binary_;
}

std::vector<golden::Frame> readStream(const std::string& path) {
  StreamReader reader(path);
  std::vector<golden::Frame> frames;
  golden::Frame f;
  while (reader.next(f)) frames.push_back(std::move(f));
  return frames;
}

}  // namespace hsvsim::stimuli

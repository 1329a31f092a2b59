// The stream format: text and binary round trips, and one test per malformed-input class,
// each asserting that the error names the file and line (or record).

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "stimuli/stream_error.h"
#include "stimuli/stream_reader.h"
#include "stimuli/stream_writer.h"
#include "support/test_frames.h"

namespace hsvsim::stimuli {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("hsvsim_stream_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string writeText(const std::string& name, const std::string& content) {
  std::string path = tempPath(name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// Reads the stream and returns the error message, or "" when it reads cleanly.
std::string readError(const std::string& path) {
  try {
    readStream(path);
  } catch (const StreamError& e) {
    return e.what();
  }
  return "";
}

const char* kTriangle = " 0 0 0 1  1 0 0 1  0 1 0 1\n";

std::string frameWith(const std::string& body) {
  return "hsvs 1\nframe 0 64 48\n" + body + "end_frame\n";
}

void expectRejected(const std::string& name, const std::string& content, int line,
                    const std::string& fragment) {
  const std::string path = writeText(name, content);
  const std::string err = readError(path);
  EXPECT_NE(err.find(path + ":" + std::to_string(line) + ":"), std::string::npos)
      << name << ": error does not name line " << line << ": " << err;
  EXPECT_NE(err.find(fragment), std::string::npos) << name << ": " << err;
  std::remove(path.c_str());
}

bool sameFrames(const std::vector<golden::Frame>& a, const std::vector<golden::Frame>& b) {
  if (a.size() != b.size()) return false;
  auto bits = [](float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
  };
  auto sameTri = [&](const golden::ClipTriangle& x, const golden::ClipTriangle& y) {
    for (int v = 0; v < 3; ++v) {
      for (int i = 0; i < 4; ++i) {
        if (bits(x.v[v][i]) != bits(y.v[v][i])) return false;
      }
    }
    return true;
  };
  for (std::size_t f = 0; f < a.size(); ++f) {
    const auto &x = a[f], &y = b[f];
    if (x.index != y.index || x.width != y.width || x.height != y.height) return false;
    if (x.occluders.size() != y.occluders.size() || x.volumes.size() != y.volumes.size())
      return false;
    for (std::size_t i = 0; i < x.occluders.size(); ++i) {
      if (!sameTri(x.occluders[i], y.occluders[i])) return false;
    }
    for (std::size_t v = 0; v < x.volumes.size(); ++v) {
      const auto &p = x.volumes[v], &q = y.volumes[v];
      if (p.id != q.id || p.method != q.method || p.bounds.has_value() != q.bounds.has_value())
        return false;
      if (p.bounds && (bits(p.bounds->zmin) != bits(q.bounds->zmin) ||
                       bits(p.bounds->zmax) != bits(q.bounds->zmax)))
        return false;
      if (p.triangles.size() != q.triangles.size()) return false;
      for (std::size_t i = 0; i < p.triangles.size(); ++i) {
        if (!sameTri(p.triangles[i], q.triangles[i])) return false;
      }
    }
    for (int i = 0; i < 16; ++i) {
      if (bits(x.view_projection[i / 4][i % 4]) != bits(y.view_projection[i / 4][i % 4]))
        return false;
    }
  }
  return true;
}

TEST(StreamFormat, TextAndBinaryRoundTripsAreBitExact) {
  std::vector<golden::Frame> frames;
  for (std::uint64_t s = 1; s <= 5; ++s) frames.push_back(test::randomFrame(s, 96, 64));
  frames[1].volumes[0].bounds.reset();
  for (const char* ext : {".hsvs", ".hsvb"}) {
    const std::string path = tempPath(std::string("roundtrip") + ext);
    writeStream(path, frames);
    StreamReader reader(path);
    EXPECT_EQ(reader.isBinary(), std::string(ext) == ".hsvb");
    EXPECT_TRUE(sameFrames(readStream(path), frames)) << ext;
    std::remove(path.c_str());
  }
}

TEST(StreamFormat, CommentsAndBlankLinesAreIgnored) {
  const std::string path =
      writeText("comments",
                "# a stream\nhsvs 1 # header\n\nframe 3 64 48\n"
                "occluder" +
                    std::string(kTriangle) + "bsv 7 zpass bounds 0.25 0.5\nsv" + kTriangle +
                    "esv\nend_frame\n");
  const auto frames = readStream(path);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].index, 3u);
  ASSERT_EQ(frames[0].volumes.size(), 1u);
  EXPECT_EQ(frames[0].volumes[0].id, 7u);
  EXPECT_EQ(frames[0].volumes[0].method, golden::StencilMethod::ZPass);
  EXPECT_EQ(frames[0].volumes[0].bounds->zmin, 0.25f);
  std::remove(path.c_str());
}

TEST(StreamFormat, RejectsMissingOrWrongHeader) {
  expectRejected("no_header", "frame 0 64 48\nend_frame\n", 1, "expected header");
  expectRejected("bad_version", "hsvs 2\n", 1, "unsupported stream version");
  expectRejected("empty", "# nothing\n", 1, "empty stream");
}

TEST(StreamFormat, RejectsUnknownRecords) {
  expectRejected("unknown", frameWith("triangle 1 2 3\n"), 3, "unknown record 'triangle'");
}

TEST(StreamFormat, RejectsWrongFieldCounts) {
  expectRejected("short_occluder", frameWith("occluder 1 2 3\n"), 3, "takes 12 fields, found 3");
  expectRejected("long_frame", "hsvs 1\nframe 0 64 48 9\n", 2, "takes 3 fields");
  expectRejected("short_light", frameWith("light 1 2 3\n"), 3, "takes 4 fields");
  expectRejected("short_camera", frameWith("camera 1 2 3\n"), 3, "takes 16 fields");
  expectRejected("bsv_fields", frameWith("bsv 1 zfail bounds 0\n"), 3, "'bsv' takes 2 fields");
  expectRejected("esv_fields", frameWith("bsv 1 zfail\nesv now\n"), 4, "takes 0 fields");
}

TEST(StreamFormat, RejectsNonNumbers) {
  expectRejected("word", frameWith("occluder 0 0 0 1 1 0 0 1 0 one 0 1\n"), 3,
                 "'one' is not a number");
  expectRejected("width_word", "hsvs 1\nframe 0 wide 48\n", 2, "is not a number");
  expectRejected("method", frameWith("bsv 1 zmaybe\n"), 3, "neither 'zfail' nor 'zpass'");
}

TEST(StreamFormat, RejectsNanAndInfinity) {
  expectRejected("nan", frameWith("occluder 0 0 0 1 nan 0 0 1 0 1 0 1\n"), 3, "NaN or infinite");
  expectRejected("inf", frameWith("bsv 1 zfail\nsv 0 0 0 1 1 0 0 1 0 1 0 -inf\nesv\n"), 4,
                 "NaN or infinite");
  expectRejected("overflow", frameWith("occluder 0 0 0 1 1e39 0 0 1 0 1 0 1\n"), 3, "out of range");
  expectRejected("huge", frameWith("occluder 0 0 0 1 1e30 0 0 1 0 1 0 1\n"), 3, "above 1e18");
}

TEST(StreamFormat, RejectsVolumeTrianglesOutsideVolumes) {
  expectRejected("sv_outside", frameWith(std::string("sv") + kTriangle), 3, "'sv' outside");
  expectRejected("esv_alone", frameWith("esv\n"), 3, "'esv' without 'bsv'");
}

TEST(StreamFormat, RejectsNestedAndUnclosedVolumes) {
  expectRejected("nested", frameWith("bsv 1 zfail\nbsv 2 zfail\n"), 4, "volumes do not nest");
  expectRejected("unclosed", frameWith("bsv 1 zfail\n"), 4, "missing 'esv'");
  expectRejected("unclosed_eof", "hsvs 1\nframe 0 64 48\nbsv 1 zfail\n", 3, "missing 'esv'");
  expectRejected("occluder_in_volume", frameWith(std::string("bsv 1 zfail\noccluder") + kTriangle),
                 4, "missing 'esv'");
}

TEST(StreamFormat, RejectsFramesWithoutEndFrame) {
  expectRejected("no_end", "hsvs 1\nframe 0 64 48\n", 2, "missing 'end_frame'");
  expectRejected("two_frames", "hsvs 1\nframe 0 64 48\nframe 1 64 48\n", 3, "missing 'end_frame'");
  expectRejected("outside_frame", std::string("hsvs 1\noccluder") + kTriangle, 2,
                 "outside a frame");
}

TEST(StreamFormat, RejectsBadSizes) {
  expectRejected("zero", "hsvs 1\nframe 0 0 48\n", 2, "outside 1..16384");
  expectRejected("too_big", "hsvs 1\nframe 0 16385 48\n", 2, "outside 1..16384");
  expectRejected("billion", "hsvs 1\nframe 0 1000000000 1000000000\n", 2, "outside 1..16384");
  expectRejected("negative", "hsvs 1\nframe 0 -5 48\n", 2, "is not a number");
}

TEST(StreamFormat, RejectsOrderViolations) {
  expectRejected("late_occluder", frameWith(std::string("bsv 1 zfail\nesv\noccluder") + kTriangle),
                 5, "after the first 'bsv'");
  expectRejected("two_lights", frameWith("light 0 1 0 0\nlight 0 1 0 0\n"), 4, "second 'light'");
  expectRejected("bounds_order", frameWith("bsv 1 zfail bounds 0.7 0.2\n"), 3, "zmin > zmax");
  expectRejected("bounds_word", frameWith("bsv 1 zfail range 0.1 0.2\n"), 3, "expected 'bounds'");
}

TEST(StreamFormat, RejectsHugeLineWithoutReadingItAll) {
  const std::string path = tempPath("huge_line");
  {
    std::ofstream out(path, std::ios::binary);
    out << "hsvs 1\nframe 0 64 48\n# ";
    const std::string chunk(1 << 20, 'x');
    for (int i = 0; i < 100; ++i) out << chunk;  // a 100 MB comment line
    out << "\nend_frame\n";
  }
  const std::string err = readError(path);
  EXPECT_NE(err.find(path + ":3: line longer than 65536 bytes"), std::string::npos) << err;
  std::remove(path.c_str());
}

TEST(StreamFormat, RejectsTruncatedAndCorruptBinary) {
  const std::vector<golden::Frame> frames = {test::randomFrame(3, 64, 48)};
  const std::string path = tempPath("truncate.hsvb");
  writeStream(path, frames);
  const auto size = std::filesystem::file_size(path);
  std::string bytes(size, '\0');
  std::ifstream(path, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
  // Every truncation point is an error naming a record, never a crash or a clean read.
  // Cutting right after the header leaves a valid stream of no frames.
  for (std::size_t cut = 0; cut < size; cut += 1 + cut / 64) {
    if (cut == 8) continue;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(cut));
    const std::string err = readError(path);
    EXPECT_FALSE(err.empty()) << "truncated at " << cut;
    EXPECT_NE(err.find(path + ":"), std::string::npos) << err;
  }
  std::string corrupt = bytes;
  corrupt[8] = 42;  // the first record's tag
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(corrupt.data(), static_cast<std::streamsize>(size));
  EXPECT_NE(readError(path).find("record 1 at byte 8: unknown record tag 42"), std::string::npos)
      << readError(path);
  std::string big = bytes;
  big[9 + 4] = '\xff', big[9 + 5] = '\xff', big[9 + 6] = '\xff', big[9 + 7] = '\x7f';  // width
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(big.data(), static_cast<std::streamsize>(size));
  EXPECT_NE(readError(path).find("outside 1..16384"), std::string::npos) << readError(path);
  std::remove(path.c_str());
}

TEST(StreamFormat, WriterLeavesNoPartialFileOnFailure) {
  const std::string path = tempPath("never") + "/missing_dir/out.hsvs";
  EXPECT_THROW(StreamWriter(path, StreamEncoding::Text), std::runtime_error);
  const std::string discarded = tempPath("discarded.hsvs");
  {
    StreamWriter w(discarded, StreamEncoding::Text);
    w.write(test::randomFrame(1, 32, 32));
  }  // destroyed without commit
  EXPECT_FALSE(std::filesystem::exists(discarded));
  EXPECT_FALSE(std::filesystem::exists(discarded + ".partial"));
}

}  // namespace
}  // namespace hsvsim::stimuli

// The delay stream's vertex history at every size the encoding allows: what the encoder
// writes, the decoder gives back bit for bit; a vertex still in the history costs only its
// index; the header grows with the index.

#include <cstdint>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "golden/delay_stream_decoder.h"
#include "golden/delay_stream_encoder.h"

namespace hsvsim::golden {
namespace {

// Vertex i of a 7-wide grid, each with its own z and w.
glm::vec4 vertex(int i) {
  const int column = i % 7, row = i / 7;
  return {static_cast<float>(column), static_cast<float>(row), 0.25f * static_cast<float>(i),
          1.0f + static_cast<float>(i)};
}

// A strip over `vertices` vertices that comes back to its start: triangle i is vertices
// (i, i + 1, i + 2) modulo `vertices`, so reuse reaches back as far as the strip is long.
std::vector<ClipTriangle> loop(int vertices, int triangles) {
  std::vector<ClipTriangle> out;
  for (int i = 0; i < triangles; ++i) {
    ClipTriangle t;
    for (int k = 0; k < 3; ++k) t.v[k] = vertex((i + k) % vertices);
    out.push_back(t);
  }
  return out;
}

TEST(DelayStreamHistory, EverySizeRoundTripsBitForBit) {
  const std::vector<ClipTriangle> tris = loop(40, 200);
  for (std::uint32_t entries = 2; entries <= VertexHistory::kMaxEntries; entries *= 2) {
    DelayStreamEncoder encoder(entries);
    std::vector<std::uint8_t> bytes;
    std::size_t counted = 0;
    for (const ClipTriangle& t : tris) counted += encoder.encodeTriangle(t, &bytes);
    ASSERT_EQ(bytes.size(), counted) << entries;
    DelayStreamDecoder decoder(entries);
    std::size_t at = 0;
    for (const ClipTriangle& t : tris) {
      std::size_t consumed = 0;
      const auto got = decoder.decodeTriangle(bytes.data() + at, bytes.size() - at, consumed);
      ASSERT_TRUE(got) << entries;
      EXPECT_EQ(got->v, t.v) << entries;
      at += consumed;
    }
    EXPECT_EQ(at, bytes.size()) << entries;
  }
}

TEST(DelayStreamHistory, AHistoryThatHoldsTheLoopSendsEachVertexOnce) {
  // 40 vertices, 200 triangles: after the first pass every vertex is 40 misses back.
  const std::vector<ClipTriangle> tris = loop(40, 200);
  auto bytesWith = [&](std::uint32_t entries) {
    DelayStreamEncoder encoder(entries);
    std::size_t n = 0;
    for (const ClipTriangle& t : tris) n += encoder.encodeTriangle(t);
    return n;
  };
  // 16 entries forget a vertex before the strip comes back to it: one new vertex per triangle
  // after the first.
  EXPECT_EQ(bytesWith(16), 200 * 2 + (3 + 199) * 16);
  // 64 entries remember all 40: each is sent once, the header takes 3 bytes.
  EXPECT_EQ(bytesWith(64), 200 * 3 + 40 * 16);
  EXPECT_EQ(bytesWith(256), 200 * 4 + 40 * 16);
}

TEST(DelayStreamHistory, HeaderBytesFollowTheIndexWidth) {
  EXPECT_EQ(VertexHistory(2).headerBytes(), 1u);    // 3 x 2 bits
  EXPECT_EQ(VertexHistory(16).headerBytes(), 2u);   // 3 x 5 bits, the default
  EXPECT_EQ(VertexHistory(32).headerBytes(), 3u);   // 3 x 6 bits
  EXPECT_EQ(VertexHistory(256).headerBytes(), 4u);  // 3 x 9 bits
  EXPECT_TRUE(validHistoryEntries(16));
  EXPECT_FALSE(validHistoryEntries(24));
  EXPECT_FALSE(validHistoryEntries(512));
  EXPECT_FALSE(validHistoryEntries(1));
  EXPECT_THROW(VertexHistory(24), std::invalid_argument);
}

TEST(DelayStreamHistory, ASlotNotYetFilledIsRejected) {
  DelayStreamDecoder decoder(64);
  // Header of 3 bytes: vertex 0 a hit on slot 5, which nothing has filled.
  const std::uint8_t bytes[3] = {0x40 | 5, 0, 0};
  std::size_t consumed = 0;
  EXPECT_FALSE(decoder.decodeTriangle(bytes, sizeof bytes, consumed));
}

}  // namespace
}  // namespace hsvsim::golden

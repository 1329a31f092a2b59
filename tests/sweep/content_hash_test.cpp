// SHA-256 against the FIPS 180-4 examples, whatever the pieces the input comes in.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sweep/content_hash.h"

namespace hsvsim::sweep {
namespace {

TEST(ContentHash, MatchesTheStandardsExamples) {
  EXPECT_EQ(contentHash(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(contentHash("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(contentHash("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(contentHash(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(ContentHash, PiecesGiveTheDigestOfTheWhole) {
  const std::string text(1000, 'x');
  for (std::size_t piece : {1u, 55u, 56u, 63u, 64u, 65u, 999u}) {
    ContentHash h;
    for (std::size_t at = 0; at < text.size(); at += piece) h.add(text.substr(at, piece));
    EXPECT_EQ(h.hex(), contentHash(text)) << "pieces of " << piece;
  }
}

TEST(ContentHash, FileHashIsTheHashOfItsBytesAndNamesAnUnreadableFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("hsvsim_hash_" + std::to_string(::getpid()) + ".bin");
  std::ofstream(path, std::ios::binary) << "abc";
  EXPECT_EQ(fileHash(path.string()), contentHash("abc"));
  try {
    fileHash(path.string() + ".missing");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(".missing: cannot be read"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hsvsim::sweep

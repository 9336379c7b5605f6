#include "common/core/sha256.hpp"

#include <gtest/gtest.h>

namespace lamas {
namespace {

TEST(Sha256, MatchesFipsVectors) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, IncrementalUpdatesEqualOneShot) {
  std::string text(1000, 'x');
  Sha256 sha;
  for (char c : text) sha.update(std::string(1, c));
  EXPECT_EQ(sha.hex_digest(), Sha256Hex(text));
}

TEST(Sha256, DoublesAreHashedAsLittleEndianBytes) {
  const double one = 1.0;  // 0x3ff0000000000000
  Sha256 sha;
  sha.update_doubles(std::span<const double>(&one, 1));
  const std::string bytes("\x00\x00\x00\x00\x00\x00\xf0\x3f", 8);
  EXPECT_EQ(sha.hex_digest(), Sha256Hex(bytes));
}

}  // namespace
}  // namespace lamas

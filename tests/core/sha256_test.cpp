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

// Long inputs go through the block loop in one call (FIPS 180-2's third
// example, 15,625 blocks, and its two-block message).
TEST(Sha256, MatchesTheFipsVectorsOfManyBlocks) {
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_EQ(Sha256Hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklm"
                      "nopqklmnopqrlmnopqrsm"
                      "nopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

// A message cut into three pieces at every pair of places (blocks completed
// from the buffer, whole blocks from the input, tails) hashes as in one piece.
TEST(Sha256, EveryCutIntoThreePiecesEqualsOneShot) {
  std::string text(200, '\0');
  std::uint32_t x = 12345;
  for (char& c : text) {
    x = x * 1664525u + 1013904223u;
    c = static_cast<char>(x >> 24);
  }
  const std::string whole = Sha256Hex(text);
  int checked = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    for (std::size_t j = i; j <= text.size(); ++j) {
      Sha256 sha;
      sha.update(text.substr(0, i));
      sha.update(text.substr(i, j - i));
      sha.update(text.substr(j));
      ASSERT_EQ(sha.hex_digest(), whole) << "cut at " << i << " and " << j;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 201 * 202 / 2);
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

// SHA-256 against the FIPS 180-2 appendix B test vectors (independent published values).

#include <gtest/gtest.h>

#include <string>

#include "pipeline/hash/sha256.hpp"

namespace gs::pipeline {
namespace {

TEST(Sha256, FipsVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, MillionA) {
  Sha256 h;
  const std::string block(1000, 'a');
  for (int k = 0; k < 1000; ++k) h.update(block);
  EXPECT_EQ(to_hex(h.digest()), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalEqualsOneShotAtEverySplit) {
  // Lengths around the 55/56/64-byte padding boundaries exercise every padding branch.
  for (std::size_t length : {0u, 1u, 55u, 56u, 57u, 63u, 64u, 65u, 119u, 120u, 200u}) {
    std::string text;
    for (std::size_t k = 0; k < length; ++k) text += char('a' + k % 26);
    const std::string whole = sha256_hex(text);
    for (std::size_t split = 0; split <= length; split += 7) {
      Sha256 h;
      h.update(std::string_view(text).substr(0, split));
      h.update(std::string_view(text).substr(split));
      EXPECT_EQ(to_hex(h.digest()), whole) << "length " << length << " split " << split;
    }
  }
}

}  // namespace
}  // namespace gs::pipeline

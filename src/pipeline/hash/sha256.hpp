#pragma once
// SHA-256 (FIPS 180-4), implemented here so that cache keys and file checksums are the same on
// every machine and compiler: the digest is defined on bytes, independent of endianness.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace gs::pipeline {

using Sha256Digest = std::array<std::uint8_t, 32>;

/// Incremental hasher: update() any number of times, then digest() once.
class Sha256 {
 public:
  Sha256();
  void update(std::span<const std::uint8_t> bytes);
  void update(std::string_view text);
  /// Finishes the hash (pads with the message length, FIPS 180-4 sec. 5.1.1); the hasher must
  /// not be updated afterwards.
  Sha256Digest digest();

 private:
  void compress(const std::uint8_t* block);
  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_bytes_ = 0;
  bool finished_ = false;
};

/// Lower-case hexadecimal of a digest (64 characters).
std::string to_hex(const Sha256Digest& digest);

/// Hex SHA-256 of a byte string.
std::string sha256_hex(std::string_view text);

/// Hex SHA-256 of a file's contents; throws gs::InputError naming the file when it cannot be read.
std::string sha256_file_hex(const std::string& path);

}  // namespace gs::pipeline

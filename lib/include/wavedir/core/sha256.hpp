#pragma once
// SHA-256 (FIPS 180-4), used for the provenance hashes in every report (docs/design.md §4):
// the config's canonical dump and each input file.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace wavedir {

class Sha256 {
 public:
  using Digest = std::array<std::uint8_t, 32>;

  Sha256();
  // Feeds bytes; may be called any number of times before finish().
  void update(const void* data, std::size_t bytes);
  void update(std::string_view bytes) { update(bytes.data(), bytes.size()); }
  // Pads, returns the digest and resets the object for a new message.
  Digest finish();
  // finish() as 64 lowercase hex characters.
  std::string finish_hex();

 private:
  void compress(const std::uint8_t* block);
  void reset();

  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_;
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

// 64 lowercase hex characters.
std::string to_hex(const Sha256::Digest& digest);
// Hash of a byte string.
std::string sha256_hex(std::string_view bytes);
// Hash of a file's bytes, read in fixed-size chunks (memory independent of its size).
// Throws DataError naming the path when it cannot be opened or read.
std::string sha256_file_hex(const std::string& path);
// Hash of a folder as its files: every regular file below it (recursively), sorted by relative
// name, hashed as the lines "<name>\0<sha256_file_hex>\n". Throws DataError naming the path.
std::string sha256_folder_hex(const std::string& path);

}  // namespace wavedir

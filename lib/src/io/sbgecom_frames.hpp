#pragma once
// sbgECom frames read from a binary log in bounded memory (a buffer of 1 MiB plus one frame,
// however long the file): 0xFF 0x5A | message u8 | class u8 | length u16 LE | payload |
// CRC-16 LE | 0x33. The CRC (polynomial 0x8408 reflected, initial value 0, no final XOR)
// covers message .. payload. A damaged frame (CRC error, wrong end byte, impossible length)
// is counted and skipped, and the reader resynchronises on the next 0xFF 0x5A.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace wavedir::io::detail {

struct SbgFrame {
  std::uint8_t message = 0, message_class = 0;
  const std::uint8_t* payload = nullptr;  // valid until the next call to next()
  std::size_t size = 0;
};

struct SbgFrameCounts {
  std::int64_t frames = 0;       // frames with a good CRC
  std::int64_t crc_errors = 0;   // a frame whose CRC does not match
  std::int64_t bad_frames = 0;   // a wrong end byte or a length beyond the protocol's 4086 bytes
  std::int64_t resyncs = 0;      // runs of bytes skipped to find the next frame
  std::int64_t bytes_skipped = 0;
  bool truncated = false;        // the file ends inside a frame (a length beyond the file)
};

class SbgFrameReader {
 public:
  explicit SbgFrameReader(const std::string& path);  // DataError when it cannot be opened
  ~SbgFrameReader();
  SbgFrameReader(const SbgFrameReader&) = delete;
  SbgFrameReader& operator=(const SbgFrameReader&) = delete;

  bool next(SbgFrame& frame);  // the next good frame; false at the end of the file
  const SbgFrameCounts& counts() const { return counts_; }
  const std::string& path() const { return path_; }

 private:
  bool fill(std::size_t bytes);  // at least `bytes` unread bytes; false when the file ends first
  void skip(std::size_t bytes);  // bytes that are not a good frame

  std::string path_;
  int fd_ = -1;
  std::vector<std::uint8_t> buffer_;
  std::size_t begin_ = 0, end_ = 0;
  bool at_eof_ = false, skipping_ = false;
  SbgFrameCounts counts_;
};

}  // namespace wavedir::io::detail

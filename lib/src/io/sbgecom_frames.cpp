#include "sbgecom_frames.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/io/sbgecom.hpp"

namespace wavedir::io::detail {
namespace {

constexpr std::uint8_t kSync1 = 0xFF, kSync2 = 0x5A, kEnd = 0x33;
constexpr std::size_t kHeaderBytes = 6;      // sync x2, message, class, length u16
constexpr std::size_t kTrailerBytes = 3;     // CRC u16, end byte
constexpr std::size_t kMaxPayload = 4086;    // the protocol's largest payload
constexpr std::size_t kChunkBytes = 1 << 20;

}  // namespace

SbgFrameReader::SbgFrameReader(const std::string& path) : path_(path), buffer_(kChunkBytes + kHeaderBytes + kMaxPayload + kTrailerBytes) {
  fd_ = open_interruptible(path.c_str(), O_RDONLY);
  if (fd_ < 0) throw DataError(located(path, 0, 0, std::string("cannot open: ") + std::strerror(errno)));
}

SbgFrameReader::~SbgFrameReader() {
  if (fd_ >= 0) ::close(fd_);
}

bool SbgFrameReader::fill(std::size_t bytes) {
  while (end_ - begin_ < bytes) {
    if (at_eof_) return false;
    if (begin_ > 0) {
      std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
      end_ -= begin_;
      begin_ = 0;
    }
    const ssize_t got = read_interruptible(fd_, buffer_.data() + end_, buffer_.size() - end_);
    if (got < 0) throw DataError(located(path_, 0, 0, std::string("read error: ") + std::strerror(errno)));
    if (got == 0) at_eof_ = true;
    end_ += static_cast<std::size_t>(got);
  }
  return true;
}

void SbgFrameReader::skip(std::size_t bytes) {
  if (!skipping_) ++counts_.resyncs;
  skipping_ = true;
  counts_.bytes_skipped += static_cast<std::int64_t>(bytes);
  begin_ += bytes;
}

bool SbgFrameReader::next(SbgFrame& frame) {
  for (;;) {
    if (!fill(kHeaderBytes)) {
      if (end_ > begin_) skip(end_ - begin_);  // trailing bytes too short for a frame header
      return false;
    }
    const std::uint8_t* at = buffer_.data() + begin_;
    if (at[0] != kSync1 || at[1] != kSync2) {
      // Jump to the next candidate sync byte in what is buffered.
      const void* sync = std::memchr(at + 1, kSync1, end_ - begin_ - 1);
      skip(sync == nullptr ? end_ - begin_ : static_cast<std::size_t>(static_cast<const std::uint8_t*>(sync) - at));
      continue;
    }
    const std::size_t length = static_cast<std::size_t>(at[4]) | (static_cast<std::size_t>(at[5]) << 8);
    if (length > kMaxPayload) {
      ++counts_.bad_frames;
      skip(1);
      continue;
    }
    const std::size_t total = kHeaderBytes + length + kTrailerBytes;
    if (!fill(total)) {
      counts_.truncated = true;  // the frame's length runs past the end of the file
      skip(end_ - begin_);
      return false;
    }
    at = buffer_.data() + begin_;  // fill() may have moved the bytes
    const std::uint16_t stored = static_cast<std::uint16_t>(at[kHeaderBytes + length] | (at[kHeaderBytes + length + 1] << 8));
    if (sbgecom_crc(at + 2, kHeaderBytes - 2 + length) != stored) {
      ++counts_.crc_errors;
      skip(1);
      continue;
    }
    if (at[total - 1] != kEnd) {
      ++counts_.bad_frames;
      skip(1);
      continue;
    }
    ++counts_.frames;
    skipping_ = false;
    frame.message = at[2];
    frame.message_class = at[3];
    frame.payload = at + kHeaderBytes;
    frame.size = length;
    begin_ += total;
    return true;
  }
}

}  // namespace wavedir::io::detail

#include "sbgecom_stream.hpp"

#include <cmath>
#include <cstring>

#include <spdlog/spdlog.h>

#include "wavedir/core/error.hpp"

namespace wavedir::io::detail {
namespace {

constexpr double kTimestampWrap = 4294967296.0;  // the u32 microsecond clock wraps every 71.6 min

// Little-endian reads (the protocol's byte order), independent of the host's.
std::uint32_t u32_at(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) | (static_cast<std::uint32_t>(p[2]) << 16) |
         (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint64_t u64_at(const std::uint8_t* p) { return static_cast<std::uint64_t>(u32_at(p)) | (static_cast<std::uint64_t>(u32_at(p + 4)) << 32); }

double value_at(const std::uint8_t* payload, const SbgField& field) {
  const std::uint8_t* p = payload + field.offset;
  switch (field.type) {
    case SbgType::F32: {
      const std::uint32_t bits = u32_at(p);
      float value;
      std::memcpy(&value, &bits, sizeof value);
      return static_cast<double>(value) * field.scale;
    }
    case SbgType::F64: {
      const std::uint64_t bits = u64_at(p);
      double value;
      std::memcpy(&value, &bits, sizeof value);
      return value * field.scale;
    }
    case SbgType::I32:
      return static_cast<double>(static_cast<std::int32_t>(u32_at(p))) * field.scale;
  }
  return std::nan("");
}

}  // namespace

SbgMessageStream::SbgMessageStream(const std::string& path, const std::string& message, bool strictly_increasing,
                                   std::shared_ptr<bool> reported)
    : frames_(path), message_(*find_sbgecom_message(message)), strictly_increasing_(strictly_increasing), reported_(std::move(reported)) {
  for (const auto& field : message_.fields) outputs_.emplace_back(field.canonical);
}

bool SbgMessageStream::read(Sample& sample) {
  SbgFrame frame;
  while (frames_.next(frame)) {
    ++frame_number_;
    if (frame.message_class != 0 || frame.message != message_.id) continue;
    if (frame.size < static_cast<std::size_t>(message_.payload_bytes)) {
      // A good CRC but not this message's layout: skipped, said once per message.
      if (short_payloads_++ == 0)
        spdlog::warn("{}: frame {}: {} payload of {} bytes, shorter than its layout ({} bytes): skipped, as is every such frame", path(),
                     frame_number_, message_.name, frame.size, message_.payload_bytes);
      continue;
    }
    const double raw = static_cast<double>(u32_at(frame.payload));
    if (have_time_ && raw < last_raw_ - kTimestampWrap / 2) wraps_ += 1;
    last_raw_ = raw;
    const double time = (raw + wraps_ * kTimestampWrap) * 1e-6;
    if (strictly_increasing_ && have_time_ && time <= last_time_) continue;
    have_time_ = true;
    last_time_ = time;
    sample.time = time;
    sample.line = frame_number_;
    sample.values.resize(message_.fields.size());
    for (std::size_t i = 0; i < message_.fields.size(); ++i) sample.values[i] = value_at(frame.payload, message_.fields[i]);
    ++samples_;
    return true;
  }
  if (samples_ == 0)
    throw DataError(located(path(), 0, 0, std::string("no ") + message_.name + " message in " + std::to_string(frames_.counts().frames) +
                                              " good sbgECom frames (is it an sbgECom log, with that message enabled?)"));
  if (!*reported_) report_counts();
  *reported_ = true;
  return false;
}

void SbgMessageStream::report_counts() const {
  const auto& c = frames_.counts();
  const bool damaged = c.crc_errors > 0 || c.bad_frames > 0 || c.truncated || c.bytes_skipped > 0;
  const std::string text = fmt::format("{}: {} sbgECom frames read; {} with a CRC error, {} malformed, {} resynchronisations "
                                       "({} bytes skipped){}",
                                       path(), c.frames, c.crc_errors, c.bad_frames, c.resyncs, c.bytes_skipped,
                                       c.truncated ? "; the last frame is truncated" : "");
  if (damaged) {
    spdlog::warn("{}", text);
  } else {
    spdlog::info("{}", text);
  }
}

}  // namespace wavedir::io::detail

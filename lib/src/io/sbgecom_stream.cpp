#include "sbgecom_stream.hpp"

#include <cmath>
#include <cstring>

#include <spdlog/spdlog.h>

#include "utc_time.hpp"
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
                                   std::shared_ptr<bool> reported, double time_offset_s)
    : frames_(path),
      message_(*find_sbgecom_message(message)),
      strictly_increasing_(strictly_increasing),
      reported_(std::move(reported)),
      time_offset_s_(time_offset_s) {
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
    const double time = (raw + wraps_ * kTimestampWrap) * 1e-6 + time_offset_s_;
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

double sbgecom_utc_offset(const std::string& path) {
  constexpr std::uint8_t kUtcTime = 2;
  constexpr std::size_t kUtcPayloadBytes = 21;  // timestamp u32, status u16, year u16, month .. second u8, ns i32, GPS time of week u32
  SbgFrameReader frames(path);
  SbgFrame frame;
  bool have_raw = false;
  double last_raw = 0.0, wraps = 0.0;
  while (frames.next(frame)) {
    if (frame.message_class != 0 || frame.size < 4) continue;
    const double raw = static_cast<double>(u32_at(frame.payload));
    if (have_raw && raw < last_raw - kTimestampWrap / 2) wraps += 1;
    have_raw = true;
    last_raw = raw;
    if (frame.message != kUtcTime || frame.size < kUtcPayloadBytes) continue;
    const std::uint8_t* p = frame.payload;
    const unsigned status = static_cast<unsigned>(p[4] | (p[5] << 8));
    if (((status >> 6) & 0xFu) != 2) continue;
    const double fields[6] = {static_cast<double>(p[6] | (p[7] << 8)), static_cast<double>(p[8]), static_cast<double>(p[9]),
                              static_cast<double>(p[10]), static_cast<double>(p[11]), static_cast<double>(p[12])};
    if (!(fields[1] >= 1 && fields[1] <= 12 && fields[2] >= 1 && fields[2] <= 31 && fields[3] <= 23 && fields[4] <= 59 && fields[5] <= 60))
      continue;
    const double utc = days_since_epoch(fields[0], fields[1], fields[2]) * 86400.0 + fields[3] * 3600.0 + fields[4] * 60.0 + fields[5] +
                       static_cast<double>(static_cast<std::int32_t>(u32_at(p + 13))) * 1e-9;
    return utc - (raw + wraps * kTimestampWrap) * 1e-6;
  }
  throw DataError(located(path, 0, 0, "no UTC_TIME message with a valid UTC (status 2) in " + std::to_string(frames.counts().frames) +
                                          " good sbgECom frames: \"utc_time\" needs one (or set it false to keep the device's clock)"));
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

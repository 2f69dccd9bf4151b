#pragma once
// The sbgECom binary log messages (class 0x00, SBG_ECOM_CLASS_LOG_ECOM_0) that the sbgecom reader
// decodes, with where each canonical value sits in the little-endian payload. Every payload
// begins with the device's u32 timestamp in microseconds.
#include <cstdint>
#include <string>
#include <vector>

namespace wavedir::io::detail {

enum class SbgType { F32, F64, I32 };

struct SbgField {
  const char* canonical;  // the canonical column it feeds
  int offset;             // byte offset in the payload
  SbgType type;
  double scale;           // canonical = raw * scale
};

struct SbgMessage {
  const char* name;  // as the format file names it: "IMU_DATA", "EKF_EULER", ...
  std::uint8_t id;
  int payload_bytes;  // the layout's length; a shorter payload is a damaged frame, a longer one (newer firmware) is read
  std::vector<SbgField> fields;
};

const std::vector<SbgMessage>& sbgecom_messages();
const SbgMessage* find_sbgecom_message(const std::string& name);  // nullptr when unknown
std::vector<std::string> sbgecom_message_names();

}  // namespace wavedir::io::detail

#include <boost/crc.hpp>

#include "wavedir/io/sbgecom.hpp"

namespace wavedir::io {

std::uint16_t sbgecom_crc(const std::uint8_t* data, std::size_t size) {
  boost::crc_optimal<16, 0x1021, 0, 0, true, true> crc;  // 0x1021 reflected is 0x8408
  crc.process_bytes(data, size);
  return static_cast<std::uint16_t>(crc.checksum());
}

}  // namespace wavedir::io

#pragma once
// The sbgECom binary protocol of SBG Systems' INS (docs/formats.md): its frame checksum. The
// reader itself is chosen by a format file ("reader": "sbgecom", configs/formats/sbgecom-binary.json)
// and opened with open_log like any other format.
#include <cstddef>
#include <cstdint>

namespace wavedir::io {

// The CRC-16 of an sbgECom frame, over message, class, length and payload: polynomial 0x8408
// (0x1021 reflected), initial value 0, no final XOR; the parameters of CRC-16/KERMIT, whose
// check value for "123456789" is 0x2189. Written after the payload in little-endian order.
std::uint16_t sbgecom_crc(const std::uint8_t* data, std::size_t size);

}  // namespace wavedir::io

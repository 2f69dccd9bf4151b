#pragma once
// A LogReader over an export described by a format file: one or several source files merged
// onto one time base (the primary source's samples, or a uniform grid at rate_hz), each
// secondary source linearly interpolated, angles on the circle, quaternions normalized.
#include <memory>
#include <string>

#include "wavedir/io/format.hpp"
#include "wavedir/io/log_reader.hpp"

namespace wavedir::io::detail {

std::unique_ptr<LogReader> open_format_log(const std::string& input, LogFormat format);

}  // namespace wavedir::io::detail

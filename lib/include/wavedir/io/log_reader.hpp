#pragma once
// A stream of rows in the canonical schema (docs/design.md §4), read either from a canonical CSV
// or from another export through a format file (configs/formats/*.json). The stages (clean,
// eval on raw logs) read logs only through this interface.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "wavedir/io/format_params.hpp"

namespace wavedir::io {

class LogReader {
 public:
  virtual ~LogReader() = default;
  // Canonical column names, in the order next() fills the row.
  virtual const std::vector<std::string>& columns() const = 0;
  // Fills `row` (resized to columns().size()) with the next row; false at the end.
  // Values are converted to canonical units, frame (NED) and quaternion order.
  virtual bool next(std::vector<double>& row) = 0;
  // Source line of the current row (the primary file's line for merged formats), for messages.
  virtual std::int64_t line() const = 0;
  virtual const std::string& path() const = 0;
  // Nominal rate of the log in Hz when the source states it (format's rate_hz), else 0.
  virtual double rate_hz() const { return 0.0; }
  // The current row's text when the source is a comma-separated canonical CSV (so a stage can
  // pass unchanged values through verbatim instead of re-formatting them); empty otherwise.
  virtual std::string_view row_text() const { return {}; }
  // Tells the source which values the caller reads (one flag per column): a cell of a column
  // flagged 0 is still checked, with the same errors, but a plainly finite one may be left as
  // 0.0 instead of converted (CsvReader::numbers). True when the source does so; only a source
  // with row_text() does, so that the values can be had from it (fill_unused_numbers).
  virtual bool use_only(const std::vector<unsigned char>& used) {
    (void)used;
    return false;
  }
  // Opened with `sha256` (open_log): the SHA-256 of the file's bytes, hashed as they were read
  // (what next() has not read is read for it). Empty when the source does not hash: it is not
  // one regular file read whole (a FIFO, a format's sources), or was opened without it.
  virtual std::string sha256_hex() { return {}; }
};

// Opens `input`: a canonical CSV when `format_path` is empty, else an export described by the
// format file (for multi-file formats `input` is the folder that holds the source files).
// Errors are DataError (bad data, naming file:line:column) or ConfigError (bad format file,
// naming the file and the JSON key). `overrides` replace the format file's values (the config's
// `format` section); given with no format file they are a ConfigError naming the key.
// `sha256`: a canonical CSV hashes its bytes as it reads them (sha256_hex()).
std::unique_ptr<LogReader> open_log(const std::string& input, const std::string& format_path = "",
                                    const FormatOverrides& overrides = {}, bool sha256 = false);

struct LogFormat;
// The same with a format already loaded (load_format) and possibly adjusted by the caller.
std::unique_ptr<LogReader> open_log(const std::string& input, const LogFormat& format);

}  // namespace wavedir::io

#include "wavedir/io/log_reader.hpp"

#include "format_log_reader.hpp"
#include "wavedir/io/csv.hpp"
#include "wavedir/io/format.hpp"

namespace wavedir::io {
namespace {

// A canonical CSV: every column of its header, in the header's order; `time` is required.
class CanonicalLogReader : public LogReader {
 public:
  CanonicalLogReader(const std::string& path, bool sha256) : reader_(path, options(sha256)) { reader_.require_column("time"); }

  const std::vector<std::string>& columns() const override { return reader_.header(); }
  std::int64_t line() const override { return reader_.line(); }
  const std::string& path() const override { return reader_.path(); }
  std::string_view row_text() const override { return reader_.line_text(); }
  std::string sha256_hex() override { return reader_.sha256_hex(); }
  bool use_only(const std::vector<unsigned char>& used) override {
    used_ = used;
    return true;
  }

  bool next(std::vector<double>& row) override {
    if (!reader_.next()) return false;
    row.resize(reader_.header().size());
    if (used_.empty())
      reader_.numbers(row.data(), row.size());
    else
      reader_.numbers(row.data(), row.size(), used_);
    return true;
  }

 private:
  static CsvOptions options(bool sha256) {
    CsvOptions o;
    o.sha256 = sha256;
    return o;
  }
  CsvReader reader_;
  std::vector<unsigned char> used_;  // empty: every value is read
};

}  // namespace

std::unique_ptr<LogReader> open_log(const std::string& input, const std::string& format_path, const FormatOverrides& overrides,
                                    bool sha256) {
  require_format_file(overrides, input, format_path);
  if (format_path.empty()) return std::make_unique<CanonicalLogReader>(input, sha256);
  LogFormat format = load_format(format_path);
  if (overrides.yaw_offset_deg) format.yaw_offset_deg = *overrides.yaw_offset_deg;
  return detail::open_format_log(input, format);
}

std::unique_ptr<LogReader> open_log(const std::string& input, const LogFormat& format) { return detail::open_format_log(input, format); }

}  // namespace wavedir::io

#include "wavedir/io/stream_csv.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/io/csv.hpp"

namespace wavedir::io {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

// As CsvReader::number: empty is NaN, from_chars reads nan and inf; false when not a number.
bool parse_number(std::string_view cell, double& value) {
  if (cell.empty()) {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* first = cell.data();
  const char* const last = first + cell.size();
  if (*first == '+' && cell.size() > 1) ++first;
  const auto [stop, error] = std::from_chars(first, last, value);
  if (stop != last) return false;
  if (error == std::errc::result_out_of_range) value = std::strtod(std::string(cell).c_str(), nullptr);
  return error == std::errc() || error == std::errc::result_out_of_range;
}

}  // namespace

StreamCsvReader::StreamCsvReader(const std::string& path) : path_(path == "-" ? "<stdin>" : path), buf_(1 << 16) {
  if (path == "-") {
    fd_ = 0;
  } else {
    fd_ = open_interruptible(path.c_str(), O_RDONLY);
    if (fd_ < 0) throw DataError(path + ": cannot open: " + std::strerror(errno));
    own_fd_ = true;
  }
  std::string line;
  do {
    if (!next_line(line)) throw DataError(path_ + ": empty file");
  } while (trim(line).empty());
  std::string_view rest(line);
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);
  for (;;) {
    const auto comma = rest.find(',');
    const std::string name(trim(rest.substr(0, comma)));
    if (name.empty()) throw DataError(path_ + ":" + std::to_string(line_) + ": empty column name in the header");
    for (const auto& earlier : header_)
      if (earlier == name) throw DataError(path_ + ":" + std::to_string(line_) + ": duplicate column '" + name + "'");
    header_.push_back(name);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
}

StreamCsvReader::~StreamCsvReader() {
  if (own_fd_) ::close(fd_);
}

bool StreamCsvReader::next_line(std::string& line) {
  for (;;) {
    const char* start = buf_.data() + begin_;
    const std::size_t available = end_ - begin_;
    const void* nl = available ? std::memchr(start, '\n', available) : nullptr;
    if (nl != nullptr || (eof_ && available > 0)) {
      const std::size_t length = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - start) : available;
      line.assign(start, length);
      begin_ += nl ? length + 1 : length;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      ++line_;
      return true;
    }
    if (eof_) return false;
    // Keep the partial line; grow only for a line longer than the buffer.
    if (begin_ > 0) {
      std::memmove(buf_.data(), start, available);
      begin_ = 0;
      end_ = available;
    }
    if (end_ == buf_.size()) {
      if (buf_.size() >= kMaxLineBytes)
        throw DataError(path_ + ":" + std::to_string(line_ + 1) + ": a line longer than 16 MiB: not a text log (no line breaks?)");
      buf_.resize(2 * buf_.size());
    }
    const ssize_t got = read_interruptible(fd_, buf_.data() + end_, buf_.size() - end_);  // Ctrl-C while waiting for a line
    if (got < 0) {
      throw DataError(path_ + ":" + std::to_string(line_ + 1) + ": read error: " + std::strerror(errno));
    }
    if (got == 0) eof_ = true;
    // A text log holds no NUL byte: a binary stream (/dev/zero, sbgECom frames) is refused at
    // its first block instead of being split into lines of any length.
    if (got > 0 && std::memchr(buf_.data() + end_, '\0', static_cast<std::size_t>(got)) != nullptr)
      throw DataError(path_ + ":" + std::to_string(line_ + 1) + ": not a text file; use --format with a binary format " +
                      "(docs/formats.md)");
    end_ += static_cast<std::size_t>(got);
  }
}

StreamCsvReader::Status StreamCsvReader::next(std::vector<double>& row) {
  do {
    if (!next_line(text_)) return Status::End;
  } while (trim(text_).empty());
  row.resize(header_.size());
  std::string_view rest(text_);
  std::size_t k = 0;
  for (;;) {
    const auto comma = rest.find(',');
    if (k < row.size()) {
      const std::string_view cell = trim(rest.substr(0, comma));
      if (!parse_number(cell, row[k])) {
        error_ = path_ + ":" + std::to_string(line_) + ":" + std::to_string(k + 1) + ": non-numeric value '" +
                 std::string(cell.substr(0, 40)) + "' in column '" + header_[k] + "'";
        return Status::Bad;
      }
    }
    ++k;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (k != header_.size()) {
    error_ = path_ + ":" + std::to_string(line_) + ": expected " + std::to_string(header_.size()) + " fields, found " +
             std::to_string(k);
    return Status::Bad;
  }
  return Status::Row;
}

}  // namespace wavedir::io

#include "wavedir/io/csv.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#ifdef __AVX2__
#include <immintrin.h>
#endif
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/core/suggest.hpp"
#include "wavedir/io/plain_number.hpp"

namespace wavedir::io {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "CsvReader's split finds separators in little-endian words");

constexpr std::size_t kChunkBytes = 1 << 20;  // a stream's read buffer; the bytes checked for NUL
// A regular file is read, and rows are written, 256 KiB at a time: pieces that stay in the
// core's cache between the kernel's copy and the parse or format (3 to 8 % faster than 1 MiB
// on the simulator's sea logs). Its first read alone takes the whole first MiB, which is what
// the text check looks at.
constexpr std::size_t kReadBytes = 1 << 18;
constexpr std::size_t kWriteBufferBytes = 1 << 18;

std::string_view trim_spaces(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  return text;
}

// A cell may be quoted ("time"): the quotes are dropped. Separators inside quotes are not
// supported; wavedir's files are numeric and no export it reads quotes a separator.
std::string_view unquote(std::string_view text) {
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') return text.substr(1, text.size() - 2);
  return text;
}

bool is_blank(std::string_view line) { return trim_spaces(line).empty(); }

std::string shortened(std::string_view text) {
  constexpr std::size_t kMax = 40;
  return text.size() <= kMax ? std::string(text) : std::string(text.substr(0, kMax)) + "...";
}

}  // namespace

struct CsvReader::Impl {
  std::string path;
  CsvOptions options;
  int fd = -1;
  std::vector<char> buffer;  // sized by the constructor
  std::size_t begin = 0, end = 0;  // the unread bytes are buffer[begin, end)
  bool at_eof = false;
  bool checked_text = false;  // the first read has been checked for binary content
  std::size_t read_limit = 0;  // the most a read after the first asks for (0: no limit)
  std::int64_t line_number = 0;  // physical line of the last line handed out
  std::int64_t header_line = 0;
  std::vector<std::string> header;
  std::vector<std::string_view> fields;  // views into `buffer`, valid until the next refill
  std::string_view current_line;         // the row handed out by next(), also a view
  std::unique_ptr<Sha256> sha;           // fed every byte read (CsvOptions::sha256)
  std::string digest;                    // sha256_hex() once computed

  double parse(std::string_view cell, int column) const;

  ~Impl() {
    if (fd >= 0) ::close(fd);
  }

  // Keeps the partial last line, growing the buffer only for a line longer than it.
  void refill() {
    const std::size_t unread = end - begin;
    if (begin > 0 && unread > 0) std::memmove(buffer.data(), buffer.data() + begin, unread);
    begin = 0;
    end = unread;
    if (end == buffer.size()) {
      if (buffer.size() >= kMaxLineBytes)
        throw DataError(located(path, line_number + 1, 0, "a line longer than 16 MiB: not a text log (no line breaks?)"));
      buffer.resize(buffer.size() * 2);
    }
    std::size_t room = buffer.size() - end;
    if (checked_text && read_limit > 0) room = std::min(room, read_limit);
    // read(2), not fread: a FIFO or pipe that waits for data must still see Ctrl-C.
    const ssize_t got = read_interruptible(fd, buffer.data() + end, room);
    if (got < 0) throw DataError(located(path, line_number + 1, 0, std::string("read error: ") + std::strerror(errno)));
    if (got == 0) at_eof = true;
    if (sha) sha->update(buffer.data() + end, static_cast<std::size_t>(got));
    end += static_cast<std::size_t>(got);
    if (!checked_text) check_text();
  }

  // A text log holds no NUL byte; a binary one (sbgECom frames, whose class byte is 0) has many
  // in its first bytes. Refused at once, before it is split into "lines" of random length.
  void check_text() {
    checked_text = true;
    if (end > 0 && std::memchr(buffer.data(), '\0', end) != nullptr) refuse_binary();
  }
  void refuse_binary() const {
    throw DataError(located(path, 0, 0, "not a text file; use --format with a binary format (docs/formats.md)"));
  }

  // The next physical line without its "\n" or "\r\n"; false at the end of the file.
  bool next_line(std::string_view& line) {
    for (;;) {
      const char* start = buffer.data() + begin;
      const std::size_t available = end - begin;
      const char* newline = available ? static_cast<const char*>(std::memchr(start, '\n', available)) : nullptr;
      std::size_t length = 0;
      if (newline != nullptr) {
        length = static_cast<std::size_t>(newline - start);
        begin += length + 1;
      } else if (at_eof) {
        if (available == 0) return false;
        length = available;  // a last line without a newline
        begin = end;
      } else {
        refill();
        continue;
      }
      ++line_number;
      if (length > 0 && start[length - 1] == '\r') --length;
      line = std::string_view(start, length);
      // A carriage return inside the first line: the file ends its lines with CR alone (classic
      // Mac), and its whole content would read as one header line of "duplicate" columns.
      if (line_number == 1 && std::memchr(line.data(), '\r', line.size()) != nullptr)
        throw DataError(located(path, 1, 0, "lines end with a carriage return alone (CR, not LF or CR LF); "
                                            "convert the file first, e.g. tr '\\r' '\\n' < in.csv > out.csv"));
      return true;
    }
  }

  // The next line that is neither blank nor a comment.
  bool next_content_line(std::string_view& line) {
    while (next_line(line)) {
      if (line.empty() || (options.comment != '\0' && line.front() == options.comment)) continue;
      if (line.front() == ' ' && is_blank(line)) continue;
      return true;
    }
    return false;
  }

  // Fields are a few dozen bytes: a whole word of bytes is tested at a time (a bit per
  // separator byte) rather than calling memchr once per field.
  void split(std::string_view line) {
    fields.clear();
    const char* const data = line.data();
    const std::size_t size = line.size();
    constexpr std::uint64_t kLow7 = 0x7f7f7f7f7f7f7f7fULL, kOnes = 0x0101010101010101ULL;
    const std::uint64_t pattern = kOnes * static_cast<unsigned char>(options.separator);
    std::size_t field_start = 0, i = 0;
    const auto take = [&](std::size_t at) {
      fields.emplace_back(data + field_start, at - field_start);
      field_start = at + 1;
    };
#ifdef __AVX2__
    // 32 bytes at a time where the build targets AVX2 (-march=native).
    const __m256i wanted = _mm256_set1_epi8(options.separator);
    for (; i + 32 <= size; i += 32) {
      const __m256i chunk = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(data + i));
      for (auto hits = static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(chunk, wanted))); hits != 0;
           hits &= hits - 1)
        take(i + static_cast<std::size_t>(__builtin_ctz(hits)));
    }
#endif
    for (; i + 8 <= size; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, data + i, 8);
      const std::uint64_t x = word ^ pattern;  // a zero byte where the separator is
      // The high bit of each byte that is zero, exactly (no carry between bytes).
      std::uint64_t hits = ~(((x & kLow7) + kLow7) | x | kLow7);
      // Little-endian load: the lowest set bit is the first separator in memory.
      for (; hits != 0; hits &= hits - 1) take(i + static_cast<std::size_t>(__builtin_ctzll(hits)) / 8);
    }
    for (; i < size; ++i)
      if (data[i] == options.separator) take(i);
    fields.emplace_back(data + field_start, size - field_start);
  }

  void read_header() {
    std::string_view line;
    for (int skipped = 0; skipped < options.skip_lines; ++skipped)
      if (!next_line(line)) throw DataError(located(path, 0, 0, "empty file"));
    if (!options.column_names.empty()) {
      // Declared names, no header row: the data begins here.
      header = options.column_names;
      header_line = line_number;
      if (end == 0 && !at_eof) refill();  // the text check runs even before the first row
      return;
    }
    if (options.header_in_comment) {
      // "# year,month,...": the first non-blank line, without its comment character.
      do {
        if (!next_line(line)) throw DataError(located(path, 0, 0, "empty file"));
      } while (is_blank(line));
      if (options.comment == '\0' || line.front() != options.comment)
        throw DataError(located(path, line_number, 0, std::string("expected the header row to begin with the comment character '") +
                                                          (options.comment == '\0' ? std::string("(none set)") : std::string(1, options.comment)) + "'"));
      line.remove_prefix(1);
    } else if (!next_content_line(line)) {
      throw DataError(located(path, 0, 0, "empty file"));
    }
    header_line = line_number;
    if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 byte order mark
    split(line);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      std::string name(trim_spaces(unquote(trim_spaces(fields[i]))));
      if (name.empty()) throw DataError(located(path, header_line, static_cast<long long>(i + 1), "empty column name in the header"));
      for (const auto& earlier : header)
        if (earlier == name) throw DataError(located(path, header_line, static_cast<long long>(i + 1), "duplicate column '" + name + "'"));
      header.push_back(std::move(name));
    }
    if (options.units_row && !next_line(line)) throw DataError(located(path, header_line + 1, 0, "missing units row after the header"));
    fields.clear();
  }
};

CsvReader::CsvReader(const std::string& path, CsvOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->options = options;
  impl_->fd = open_interruptible(path.c_str(), O_RDONLY);
  if (impl_->fd < 0) throw DataError(located(path, 0, 0, std::string("cannot open: ") + std::strerror(errno)));
  // A small regular file gets a buffer of its size (plus one byte, so that the read that
  // finds the end does not grow it), not a whole chunk; refill() grows it for longer lines.
  struct stat info {};
  const bool regular = fstat(impl_->fd, &info) == 0 && S_ISREG(info.st_mode);
  const bool small = regular && static_cast<std::uint64_t>(info.st_size) < kChunkBytes;
  // A larger one is checked for NUL bytes over its first read of kChunkBytes, as a stream is,
  // and then read kReadBytes at a time into the front of that buffer.
  impl_->buffer.resize(small ? static_cast<std::size_t>(info.st_size) + 1 : kChunkBytes);
  if (regular && !small) impl_->read_limit = kReadBytes;
  if (options.sha256 && regular) impl_->sha = std::make_unique<Sha256>();
  impl_->fields.reserve(64);
  impl_->read_header();
}

CsvReader::~CsvReader() = default;

const std::string& CsvReader::path() const { return impl_->path; }
const std::vector<std::string>& CsvReader::header() const { return impl_->header; }

int CsvReader::column_index(std::string_view name) const {
  const auto& header = impl_->header;
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvReader::require_column(std::string_view name) const {
  const int index = column_index(name);
  if (index < 0)
    throw DataError(located(impl_->path, impl_->header_line, 0,
                            "missing column '" + std::string(name) + "'" + did_you_mean_suffix(name, impl_->header)));
  return index;
}

bool CsvReader::next() {
  std::string_view line;
  if (!impl_->next_content_line(line)) {
    impl_->fields.clear();
    return false;
  }
  impl_->split(line);
  impl_->current_line = line;
  const std::size_t named = impl_->header.size(), found = impl_->fields.size();
  if (found < named || found > named + static_cast<std::size_t>(impl_->options.extra_fields)) {
    const std::string expected = impl_->options.extra_fields > 0
                                     ? std::to_string(named) + " to " + std::to_string(named + static_cast<std::size_t>(impl_->options.extra_fields))
                                     : std::to_string(named);
    throw DataError(located(impl_->path, impl_->line_number, 0, "expected " + expected + " fields, found " + std::to_string(found)));
  }
  return true;
}

std::string CsvReader::sha256_hex() {
  Impl& in = *impl_;
  if (!in.sha || !in.digest.empty()) return in.digest;
  // Every byte read so far was hashed as it arrived: the rest is read, hashed and dropped.
  in.begin = in.end = 0;
  in.fields.clear();
  while (!in.at_eof) {
    throw_if_interrupted();
    in.refill();
    in.begin = in.end = 0;
  }
  in.digest = in.sha->finish_hex();
  return in.digest;
}

std::int64_t CsvReader::line() const { return impl_->line_number; }
std::string_view CsvReader::line_text() const { return impl_->current_line; }
std::size_t CsvReader::field_count() const { return impl_->fields.size(); }

std::string_view CsvReader::field(int column) const {
  if (column < 0 || static_cast<std::size_t>(column) >= impl_->fields.size())
    throw std::out_of_range("CsvReader::field: column " + std::to_string(column) + " of " + std::to_string(impl_->fields.size()));
  return trim_spaces(impl_->fields[static_cast<std::size_t>(column)]);
}

namespace {

std::string_view cell_text(std::string_view field) { return unquote(trim_spaces(field)); }

// The cell as a number (number()'s rules); false when it is not one.
bool to_number(std::string_view cell, double& value) {
  if (cell.empty()) {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* first = cell.data();
  const char* const last = first + cell.size();
  if (*first == '+' && cell.size() > 1) ++first;  // from_chars rejects an explicit plus sign
  const auto [stop, error] = std::from_chars(first, last, value);  // also reads nan, NaN, inf, -inf
  if (stop != last) return false;
  if (error == std::errc()) return true;
  // Out of range: from_chars leaves `value` alone; strtod gives +-inf or the denormal/zero.
  if (error != std::errc::result_out_of_range) return false;
  value = std::strtod(std::string(cell).c_str(), nullptr);
  return true;
}

}  // namespace

// The cell as a number, or the error for it.
double CsvReader::Impl::parse(std::string_view cell, int column) const {
  double value = 0.0;
  if (to_number(cell, value)) return value;
  throw DataError(located(path, line_number, column + 1,
                          "non-numeric value '" + shortened(cell) + "' in column '" + header[static_cast<std::size_t>(column)] + "'"));
}

double CsvReader::number(int column) const { return impl_->parse(cell_text(field(column)), column); }

void CsvReader::numbers(double* out, std::size_t count) const {
  if (count > impl_->fields.size())
    throw std::out_of_range("CsvReader::numbers: " + std::to_string(count) + " of " + std::to_string(impl_->fields.size()) + " fields");
  for (std::size_t i = 0; i < count; ++i) out[i] = impl_->parse(cell_text(impl_->fields[i]), static_cast<int>(i));
}

void CsvReader::numbers_of(const std::vector<int>& columns, double* out) const {
  const auto& fields = impl_->fields;
  for (const int column : columns) {
    if (column < 0 || static_cast<std::size_t>(column) >= fields.size())
      throw std::out_of_range("CsvReader::numbers_of: column " + std::to_string(column) + " of " + std::to_string(fields.size()));
    out[column] = impl_->parse(cell_text(fields[static_cast<std::size_t>(column)]), column);
  }
}

void CsvReader::numbers(double* out, std::size_t count, const std::vector<unsigned char>& used) const {
  if (count > impl_->fields.size() || used.size() != count)
    throw std::out_of_range("CsvReader::numbers: " + std::to_string(count) + " of " + std::to_string(impl_->fields.size()) +
                            " fields, " + std::to_string(used.size()) + " flags");
  const char* const readable_end = impl_->buffer.data() + impl_->buffer.size();
  for (std::size_t i = 0; i < count; ++i) {
    const std::string_view field = impl_->fields[i];
    // A plain cell has no spaces or quotes: the field is the cell.
    if (!used[i] && is_plain_finite_number(field, readable_end)) {
      out[i] = 0.0;
      continue;
    }
    out[i] = impl_->parse(cell_text(field), static_cast<int>(i));
  }
}

void fill_unused_numbers(std::string_view line, const std::vector<unsigned char>& used, double* out) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < used.size(); ++i) {
    const std::size_t comma = std::min(line.find(',', start), line.size());
    if (!used[i] && !to_number(cell_text(line.substr(start, comma - start)), out[i]))
      throw std::logic_error("fill_unused_numbers: field " + std::to_string(i + 1) + " is not a number");
    start = comma + 1;
  }
}

namespace {

constexpr std::size_t kMaxNumberChars = 24;  // the longest shortest-round-trip double: "-2.2250738585072014e-308"

// Writes the number at `out` (room for kMaxNumberChars) and returns the end.
char* write_number(char* out, double value) {
  if (std::isnan(value)) return std::copy_n("nan", 3, out);
  if (std::isinf(value)) return value > 0 ? std::copy_n("inf", 3, out) : std::copy_n("-inf", 4, out);
  return std::to_chars(out, out + kMaxNumberChars, value).ptr;
}

}  // namespace

void append_number(std::string& out, double value) {
  char text[kMaxNumberChars];
  out.append(text, write_number(text, value));
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header, char separator)
    : file_(path), columns_(header.size()), separator_(separator), buffer_(new char[kWriteBufferBytes]),
      capacity_(kWriteBufferBytes) {
  if (header.empty()) throw std::invalid_argument("CsvWriter: empty header for " + path);
  std::string line;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i].find(separator) != std::string::npos || header[i].find('\n') != std::string::npos)
      throw std::invalid_argument("CsvWriter: column name '" + header[i] + "' contains the separator or a newline");
    if (i > 0) line += separator_;
    line += header[i];
  }
  line += '\n';
  std::memcpy(room(line.size()), line.data(), line.size());
  used_ += line.size();
}

// The buffer is not initialized (its pages are touched only as rows fill them) and keeps a
// count of the bytes in use, so that a row is formatted in place without the zero fill a
// resize would do for every row.
char* CsvWriter::room(std::size_t bytes) {
  if (used_ + bytes > capacity_) {
    file_.write(buffer_.get(), used_);
    used_ = 0;
    if (bytes > capacity_) {
      buffer_.reset(new char[bytes]);
      capacity_ = bytes;
    }
  }
  return buffer_.get() + used_;
}

void CsvWriter::row(const double* values, std::size_t count) {
  if (count != columns_)
    throw std::invalid_argument("CsvWriter: row of " + std::to_string(count) + " values for " + std::to_string(columns_) + " columns in " + file_.path());
  char* const start = room(count * (kMaxNumberChars + 1) + 1);
  char* out = start;
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) *out++ = separator_;
    out = write_number(out, values[i]);
  }
  *out++ = '\n';
  used_ += static_cast<std::size_t>(out - start);
}

void CsvWriter::row_after_text(std::string_view fields_text, const double* values, std::size_t count) {
  char* const start = room(fields_text.size() + count * (kMaxNumberChars + 1) + 1);
  char* out = start;
  std::memcpy(out, fields_text.data(), fields_text.size());
  out += fields_text.size();
  for (std::size_t i = 0; i < count; ++i) {
    *out++ = separator_;
    out = write_number(out, values[i]);
  }
  *out++ = '\n';
  used_ += static_cast<std::size_t>(out - start);
}

void CsvWriter::commit() {
  file_.write(buffer_.get(), used_);
  used_ = 0;
  file_.commit();
}

const std::string& CsvWriter::path() const { return file_.path(); }

}  // namespace wavedir::io

#pragma once
// Streaming CSV: memory depends on the longest line, not on the file's length.
// Every error is a DataError located as "file:line:column: what" (1-based line and column;
// column = field number).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "wavedir/io/atomic_file.hpp"

namespace wavedir::io {

// The longest line a text log may have: a row of a few hundred numbers is a few kilobytes (a
// cell of several MiB is still read), so a longer "line" is a file that is not a log (no line
// breaks) and is refused, never read into memory whole.
inline constexpr std::size_t kMaxLineBytes = std::size_t{16} << 20;

struct CsvOptions {
  char separator = ',';
  bool units_row = false;   // a second header line of units, skipped
  int skip_lines = 0;       // lines before the header (banners), skipped
  char comment = '\0';      // lines starting with this char are skipped ('\0': none)
  bool header_in_comment = false;  // the header line begins with `comment`, which is removed
  // The file has no header row: these are its column names (after skip_lines, data starts).
  std::vector<std::string> column_names;
  // A row may carry up to this many unnamed fields after the named ones (ignored).
  int extra_fields = 0;
  // A regular file's bytes are hashed as they are read (CsvReader::sha256_hex), so that a
  // command's report need not read the file again.
  bool sha256 = false;
};

class CsvReader {
 public:
  // Opens the file and reads its header. Throws DataError: cannot open, "empty file", and
  // "not a text file" for a file whose first MiB holds a NUL byte (a binary log).
  explicit CsvReader(const std::string& path, CsvOptions options = {});
  ~CsvReader();
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

  const std::string& path() const;
  const std::vector<std::string>& header() const;
  int column_index(std::string_view name) const;    // -1 when absent
  int require_column(std::string_view name) const;  // DataError "file:1: missing column 'x'"

  // Advances to the next data row; false at the end of the file. Blank lines are skipped.
  // DataError "file:L: expected K fields, found M" on a wrong field count (K to K + extra_fields
  // fields are accepted).
  bool next();
  std::int64_t line() const;                 // file line number of the current row
  std::size_t field_count() const;
  std::string_view field(int column) const;  // raw text, surrounding spaces trimmed
  // The cell as a number. Empty cells, "nan" and "NaN" give NaN; "inf"/"-inf" give infinities.
  // DataError "file:L:C: non-numeric value 'abc' in column 'x'" otherwise.
  double number(int column) const;
  // number() of the first `count` fields (count <= field_count()) into out[0..count), in order:
  // one call per row for a reader that wants every cell.
  void numbers(double* out, std::size_t count) const;
  // numbers() for a reader that uses only some of the values: a cell whose column has
  // `used[column]` 0 is still checked, with the same error for a bad cell, but when it is
  // plainly a finite number (io/plain_number.hpp) it is not converted: out[column] is 0.0.
  // A non-finite or unusual cell is converted as number() does. `used` has count entries.
  void numbers(double* out, std::size_t count, const std::vector<unsigned char>& used) const;
  // number() of each of `columns`, in that order (the first bad cell is the error), into
  // out[column]: one call per row for a reader that wants some of the cells, by column number.
  void numbers_of(const std::vector<int>& columns, double* out) const;
  // The current row's text as it is in the file (without the line break), valid until next().
  std::string_view line_text() const;
  // With CsvOptions::sha256: reads what is left of the file unparsed and returns the SHA-256 of
  // all its bytes (64 hex characters); next() is false from then on. Empty for a FIFO or pipe,
  // or without the option.
  std::string sha256_hex();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The values numbers(out, count, used) left as 0.0, from the row's text (line_text() of a
// reader with the default options): the fields of `line` whose `used` flag is 0 are converted
// into out[field] as number() does. The line's cells were checked when it was read.
void fill_unused_numbers(std::string_view line, const std::vector<unsigned char>& used, double* out);

// Shortest text that parses back to the same double ("nan", "inf", "-inf" for non-finite).
// Appends to `out`.
void append_number(std::string& out, double value);

class CsvWriter {
 public:
  // Writes the header at once; rows go to an AtomicFile committed by commit().
  CsvWriter(const std::string& path, const std::vector<std::string>& header, char separator = ',');
  void row(const double* values, std::size_t count);  // count must equal the header's size
  void row(const std::vector<double>& values) { row(values.data(), values.size()); }
  // A row whose leading fields are `fields_text` verbatim (already separated, e.g. an input
  // line passed through unchanged), followed by `count` numbers. The caller guarantees that
  // the text holds header-size - count fields.
  void row_after_text(std::string_view fields_text, const double* values, std::size_t count);
  void commit();
  const std::string& path() const;

 private:
  char* room(std::size_t bytes);  // where `bytes` more fit in buffer_, flushing it first if need be
  AtomicFile file_;
  std::size_t columns_;
  char separator_;
  std::unique_ptr<char[]> buffer_;
  std::size_t capacity_ = 0, used_ = 0;  // bytes of buffer_, of them not yet written
};

}  // namespace wavedir::io

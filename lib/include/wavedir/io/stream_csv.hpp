#pragma once
// A canonical CSV read as it arrives, from a file or a pipe (streaming prediction): each row is
// handed out as soon as its line is complete (read(2) returns what a pipe holds, where fread
// would wait for a full buffer), and a row that cannot be read is reported, not thrown, so the
// stream goes on. Memory depends on the longest line only.
#include <cstdint>
#include <string>
#include <vector>

namespace wavedir::io {

class StreamCsvReader {
 public:
  // `path` "-" is standard input. Reads the header line; DataError naming the path when the
  // file cannot be opened, is empty, or the header has an empty or duplicate column name.
  explicit StreamCsvReader(const std::string& path);
  ~StreamCsvReader();
  StreamCsvReader(const StreamCsvReader&) = delete;
  StreamCsvReader& operator=(const StreamCsvReader&) = delete;

  const std::vector<std::string>& header() const { return header_; }
  const std::string& path() const { return path_; }

  enum class Status { Row, Bad, End };
  // Row: `row` holds one number per header column (empty cells and "nan" are NaN). Bad: the
  // line had another number of fields or a cell that is not a number; error() says which,
  // as "path:line: ...". Blank lines are skipped.
  Status next(std::vector<double>& row);
  const std::string& error() const { return error_; }
  std::int64_t line() const { return line_; }  // physical line of the last row or bad line

 private:
  bool next_line(std::string& line);
  std::string path_;
  int fd_ = -1;
  bool own_fd_ = false, eof_ = false;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;
  std::int64_t line_ = 0;
  std::vector<std::string> header_;
  std::string text_, error_;
};

}  // namespace wavedir::io

#pragma once
// Output rows held back until a decision about them: clean keeps a slow run that ends short
// and drops one that lasts stationary.min_duration_s, which can be the whole log. Memory is
// bounded: past `memory_bytes` the text goes to an unnamed temporary file in the output's
// folder (unlinked as soon as it is created, so nothing is left behind, even by kill -9).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "wavedir/io/csv.hpp"

namespace wavedir::data {

class PendingRows {
 public:
  // `output`: the path of the CSV the rows are for (its folder holds the temporary file).
  explicit PendingRows(std::string output, std::size_t memory_bytes = std::size_t{4} << 20);
  ~PendingRows();
  PendingRows(const PendingRows&) = delete;
  PendingRows& operator=(const PendingRows&) = delete;

  // One row, formatted as io::CsvWriter formats it: `text` verbatim (already comma-separated
  // fields, or empty), then the `count` numbers, all separated by commas.
  void add(std::string_view text, const double* values, std::size_t count);
  std::int64_t rows() const { return rows_; }
  bool spilled() const { return file_bytes_ > 0; }  // part of the text is in the temporary file

  // Writes the held rows to `writer`, in the order added, and forgets them.
  void flush_to(io::CsvWriter& writer);
  // Forgets the held rows.
  void clear();

 private:
  void spill();
  std::string output_;
  std::size_t memory_bytes_;
  std::string text_;  // rows not yet in the file, each ending in '\n'
  int fd_ = -1;       // the temporary file, once needed
  std::size_t file_bytes_ = 0;
  std::int64_t rows_ = 0;
};

}  // namespace wavedir::data

#include "wavedir/data/pending_rows.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "wavedir/core/error.hpp"

namespace wavedir::data {
namespace {

std::string reason() { return std::strerror(errno); }

// Hands each complete line of `text` (without its '\n') to the writer; returns the length of
// the unfinished tail.
std::size_t write_lines(std::string_view text, io::CsvWriter& writer) {
  std::size_t begin = 0;
  for (std::size_t nl; (nl = text.find('\n', begin)) != std::string_view::npos; begin = nl + 1)
    writer.row_after_text(text.substr(begin, nl - begin), nullptr, 0);
  return text.size() - begin;
}

}  // namespace

PendingRows::PendingRows(std::string output, std::size_t memory_bytes)
    : output_(std::move(output)), memory_bytes_(memory_bytes) {}

PendingRows::~PendingRows() {
  if (fd_ >= 0) ::close(fd_);
}

void PendingRows::add(std::string_view text, const double* values, std::size_t count) {
  text_.append(text);
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0 || !text.empty()) text_ += ',';
    io::append_number(text_, values[i]);
  }
  text_ += '\n';
  ++rows_;
  if (text_.size() >= memory_bytes_) spill();
}

void PendingRows::spill() {
  if (fd_ < 0) {
    const std::filesystem::path target(output_);
    std::string name = (target.parent_path() / ("." + target.filename().string() + ".pending.XXXXXX")).string();
    std::vector<char> buffer(name.begin(), name.end());
    buffer.push_back('\0');
    fd_ = ::mkstemp(buffer.data());
    if (fd_ < 0) throw DataError(located(output_, 0, 0, "cannot create a temporary file beside the output: " + reason()));
    ::unlink(buffer.data());  // only the descriptor refers to it from now on
  }
  for (std::size_t done = 0; done < text_.size();) {
    const ssize_t wrote = ::write(fd_, text_.data() + done, text_.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) throw DataError(located(output_, 0, 0, "cannot write the temporary file of held rows: " + reason()));
    done += static_cast<std::size_t>(wrote);
  }
  file_bytes_ += text_.size();
  text_.clear();
}

void PendingRows::flush_to(io::CsvWriter& writer) {
  if (file_bytes_ > 0) {
    if (::lseek(fd_, 0, SEEK_SET) != 0) throw DataError(located(output_, 0, 0, "cannot read back held rows: " + reason()));
    std::string chunk;
    std::size_t carried = 0;  // bytes of an unfinished line at the front of `chunk`
    for (std::size_t left = file_bytes_; left > 0;) {
      chunk.resize(carried + std::min<std::size_t>(left, std::size_t{1} << 20));
      const ssize_t got = ::read(fd_, chunk.data() + carried, chunk.size() - carried);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) throw DataError(located(output_, 0, 0, "cannot read back held rows: " + reason()));
      chunk.resize(carried + static_cast<std::size_t>(got));
      left -= static_cast<std::size_t>(got);
      carried = write_lines(chunk, writer);
      chunk.erase(0, chunk.size() - carried);
    }
    // The file holds whole lines only, so nothing is carried over into the text in memory.
  }
  write_lines(text_, writer);
  clear();
}

void PendingRows::clear() {
  text_.clear();
  rows_ = 0;
  if (file_bytes_ > 0) {
    if (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) != 0)
      throw DataError(located(output_, 0, 0, "cannot reset the temporary file of held rows: " + reason()));
    file_bytes_ = 0;
  }
}

}  // namespace wavedir::data

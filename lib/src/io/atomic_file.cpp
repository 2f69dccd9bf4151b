#include "wavedir/io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

#include "wavedir/core/error.hpp"
#include "wavedir/io/output_plan.hpp"

namespace fs = std::filesystem;

namespace wavedir::io {
namespace {

std::atomic<unsigned long> g_temp_counter{0};

std::string system_reason() { return std::strerror(errno); }

// "<dir>/.<name>.<pid>.<counter>.tmp": hidden, unique per process and call, and in the same
// folder as the target so that rename() cannot cross a file system.
std::string temp_path_for(const std::string& path) {
  const fs::path target(path);
  const std::string name = "." + target.filename().string() + "." + std::to_string(::getpid()) + "." +
                           std::to_string(g_temp_counter.fetch_add(1)) + ".tmp";
  return (target.parent_path() / name).string();
}

// Makes the rename durable; failure here is not fatal (the data itself was fsynced).
void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_path_(temp_path_for(path_)) {
  if (fs::path(path_).filename().empty()) throw DataError(located(path_, 0, 0, "not a file name"));
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) throw DataError(located(path_, 0, 0, "cannot create output file: " + system_reason()));
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : path_(std::move(other.path_)),
      temp_path_(std::move(other.temp_path_)),
      file_(std::exchange(other.file_, nullptr)),
      committed_(std::exchange(other.committed_, true)) {}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_ && !temp_path_.empty()) std::remove(temp_path_.c_str());
}

void AtomicFile::write(const void* data, std::size_t bytes) {
  if (file_ == nullptr) throw DataError(located(path_, 0, 0, "write after commit"));
  if (bytes != 0 && std::fwrite(data, 1, bytes, file_) != bytes)
    throw DataError(located(path_, 0, 0, "cannot write: " + system_reason()));
}

void AtomicFile::commit() {
  if (file_ == nullptr) throw DataError(located(path_, 0, 0, "committed twice"));
  std::FILE* file = std::exchange(file_, nullptr);
  const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const std::string flush_reason = flushed ? "" : system_reason();
  const bool closed = std::fclose(file) == 0;
  if (!flushed || !closed) throw DataError(located(path_, 0, 0, "cannot write: " + (flushed ? system_reason() : flush_reason)));
  // Inside an output transaction the rename waits for the transaction's commit.
  if (OutputTransaction::stage(path_, temp_path_)) {
    committed_ = true;
    return;
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0)
    throw DataError(located(path_, 0, 0, "cannot rename the temporary file into place: " + system_reason()));
  committed_ = true;
  sync_folder(fs::path(path_).parent_path());
}

void write_file_atomic(const std::string& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

std::string read_file(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw DataError(located(path, 0, 0, "cannot open: " + system_reason()));
  std::string text;
  char chunk[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0) text.append(chunk, got);
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw DataError(located(path, 0, 0, "cannot read"));
  return text;
}

}  // namespace wavedir::io

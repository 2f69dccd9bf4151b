#include "wavedir/core/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"

namespace wavedir {
namespace {

constexpr std::size_t kBlockBytes = std::size_t{1} << 16;

[[noreturn]] void refuse(TextFileRole role, const std::string& message) {
  if (role == TextFileRole::Config) throw ConfigError(message);
  throw DataError(message);
}

// "16 MiB", "256 MiB"; bytes below one MiB as bytes.
std::string size_text(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes, const std::string& what, TextFileRole role) {
  // read(2), not an ifstream (which retries a read that a signal interrupted): a file given
  // as a FIFO must not make Ctrl-C wait for a writer.
  struct File {
    int fd;
    ~File() {
      if (fd >= 0) ::close(fd);
    }
  } file{open_interruptible(path.c_str(), O_RDONLY)};
  if (file.fd < 0) refuse(role, path + ": cannot open the file (" + std::strerror(errno) + ")");
  const auto too_large = [&](const std::string& size) {
    refuse(role, path + ": more than the " + size_text(max_bytes) + " a " + what + " may have (" + size + ")");
  };
  struct stat info {};
  if (::fstat(file.fd, &info) == 0 && S_ISREG(info.st_mode) && static_cast<std::uintmax_t>(info.st_size) > max_bytes)
    too_large(std::to_string(info.st_size) + " bytes");

  std::string text;
  char block[kBlockBytes];
  ssize_t got = 0;
  while ((got = read_interruptible(file.fd, block, sizeof block)) > 0) {
    const auto bytes = static_cast<std::size_t>(got);
    if (const void* nul = std::memchr(block, '\0', bytes))
      refuse(role, path + ": not a text file (a NUL byte at offset " +
                       std::to_string(text.size() + static_cast<std::size_t>(static_cast<const char*>(nul) - block)) + ")");
    if (text.size() + bytes > max_bytes) too_large("at least " + std::to_string(text.size() + bytes) + " bytes");
    text.append(block, bytes);
  }
  if (got < 0) refuse(role, path + ": read error: " + std::strerror(errno));
  return text;
}

}  // namespace wavedir

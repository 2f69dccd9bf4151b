#include "wavedir/io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "wavedir/core/error.hpp"

namespace wavedir::io {

FolderLock::FolderLock(const std::string& folder, const std::string& command)
    : path_((std::filesystem::path(folder) / ".wavedir.lock").string()) {
  // The holder removes the file before it releases the lock, so a lock taken on a file that is
  // no longer at the path (removed between our open and our flock) is taken again on the new one.
  while (true) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw DataError(path_ + ": cannot create the lock file (" + std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd_);
      fd_ = -1;
      if (error == EWOULDBLOCK) throw DataError("another wavedir " + command + " is writing " + folder + " (it holds " + path_ + ")");
      throw DataError(path_ + ": cannot lock the output folder (" + std::strerror(error) + ")");
    }
    struct stat held {}, at_path {};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &at_path) == 0 && held.st_dev == at_path.st_dev &&
        held.st_ino == at_path.st_ino)
      return;
    ::close(fd_);
  }
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace wavedir::io

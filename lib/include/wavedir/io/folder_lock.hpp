#pragma once
// One writer per output folder (docs/reliability.md "Outputs"): a command that builds shared
// state in its output folder (a sweep's trials) holds an exclusive flock(2) on
// "<folder>/.wavedir.lock" while it writes there, so that a second run on the same folder fails
// at once instead of building the same files beside the first. The lock file is removed when the
// lock is released; a flock dies with its process, so a run killed with SIGKILL leaves at most
// an unlocked file, which the next run takes over.
#include <string>

namespace wavedir::io {

class FolderLock {
 public:
  // `folder` must exist. DataError (exit 1) "another wavedir <command> is writing <folder>" when
  // another process holds the lock; DataError naming the lock file when it cannot be created.
  FolderLock(const std::string& folder, const std::string& command);
  ~FolderLock();  // removes the lock file, then releases the lock
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace wavedir::io

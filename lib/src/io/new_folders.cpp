#include "wavedir/io/new_folders.hpp"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace wavedir::io {

NewFolders::NewFolders(const std::vector<Folder>& candidates) {
  std::error_code ec;
  for (const auto& c : candidates) {
    if (fs::exists(c.path, ec)) continue;
    const fs::path path = fs::path(c.path).lexically_normal();
    missing_.push_back({path.string(), c.with_contents});
    // The parents it needs are made too (OUT of OUT/rung-2/shard-1): removed when left empty.
    for (fs::path p = path.parent_path(); !p.empty() && p != p.root_path() && !fs::exists(p, ec); p = p.parent_path())
      if (std::none_of(missing_.begin(), missing_.end(), [&](const Folder& f) { return f.path == p.string(); }))
        missing_.push_back({p.string(), false});
  }
  // A folder's path is longer than its parent's: the longest first removes children first.
  std::stable_sort(missing_.begin(), missing_.end(), [](const Folder& a, const Folder& b) { return a.path.size() > b.path.size(); });
}

NewFolders::~NewFolders() {
  if (kept_) return;
  for (const auto& f : missing_) {
    std::error_code ec;
    if (!fs::is_directory(fs::symlink_status(f.path, ec))) continue;  // not made, or replaced by something else
    if (f.with_contents) fs::remove_all(f.path, ec);
    else fs::remove(f.path, ec);  // fails, as wanted, on a folder that is not empty
  }
}

}  // namespace wavedir::io

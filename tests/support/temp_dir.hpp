#pragma once
// A fresh, empty folder under the system's temp dir, removed with everything in it when the
// TempDir goes out of scope. Tests write their inputs here and check what a command left behind.
#include <string>
#include <string_view>
#include <vector>

namespace wavedir::test {

class TempDir {
 public:
  TempDir();  // creates "<tmp>/wavedir-test-XXXXXX"
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  // "<dir>/<name>" (no check that it exists).
  std::string file(std::string_view name) const;
  // Writes `text` to "<dir>/<name>" (creating parent folders) and returns the full path.
  std::string write(std::string_view name, std::string_view text) const;
  // Names of the entries in the folder (not recursive), sorted; hidden files included.
  std::vector<std::string> entries() const;

 private:
  std::string path_;
};

bool file_exists(const std::string& path);
std::string read_text(const std::string& path);

}  // namespace wavedir::test

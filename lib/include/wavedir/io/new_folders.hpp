#pragma once
// The folders a command may create for its outputs, removed again when it fails, so that a
// failed command leaves no folder it made (docs/reliability.md "Outputs"). Named before the
// work starts, each is remembered only when it does not exist yet; unless keep() is called, the
// destructor removes the remembered ones, deepest first: a plain one only when it is empty by
// then (a folder holding work kept on purpose, such as a sweep's finished trials, stays), one
// marked `with_contents` (files that are copies, such as sweep merge's trials) whole.
#include <string>
#include <vector>

namespace wavedir::io {

class NewFolders {
 public:
  struct Folder {
    std::string path;
    bool with_contents = false;
  };
  explicit NewFolders(const std::vector<Folder>& candidates);
  ~NewFolders();
  NewFolders(const NewFolders&) = delete;
  NewFolders& operator=(const NewFolders&) = delete;

  void keep() { kept_ = true; }  // the command succeeded

 private:
  std::vector<Folder> missing_;  // deepest first
  bool kept_ = false;
};

}  // namespace wavedir::io

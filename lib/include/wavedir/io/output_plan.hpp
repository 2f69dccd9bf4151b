#pragma once
// What a command reads and writes, declared before any work (docs/design.md §4, docs/reliability.md
// "Outputs"): an OutputPlan lists the inputs and outputs by the options that name them, and an
// OutputTransaction made from it
//   1. refuses (ConfigError, exit 2) any output that is one of the inputs or another output, by
//      file identity: device and inode (std::filesystem::equivalent) for paths that exist, the
//      weakly canonical path for paths that do not exist yet, so symbolic links, hard links and
//      "./" do not slip through; an output folder that contains an input, and an output inside an
//      input folder, count as the same;
//   2. refuses (ConfigError) an output whose place cannot be written: a file name that is a
//      folder ("sub/"), a folder that does not exist (except inside an output folder, which the
//      command creates) or is not writable;
//   3. removes stale temporaries of its outputs: files of the AtomicFile pattern
//      ".<name>.<pid>.<counter>.tmp" whose pid is not a live process (a run killed with
//      SIGKILL), and nothing else;
//   4. then stages every AtomicFile committed onto one of its outputs (a declared output file, or
//      a file directly inside a declared output folder): the temporary is flushed, fsynced and
//      closed but not renamed. commit() renames them all, in the order they were staged; a
//      transaction destroyed without commit() (an error, Ctrl-C) removes them, so a failed
//      command leaves none of its outputs, new or half-written.
// A crash (SIGKILL, power loss) between two renames of commit() leaves the outputs renamed so
// far in their new state, the others in their old state with their temporaries beside them;
// the next run writing them removes those temporaries (3). Commands stage their report last, so
// a report on disk means every output it describes was renamed before it.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace wavedir::io {

class OutputPlan {
 public:
  // A file or folder the command reads (a folder: every file in it). "" is ignored; "-" is
  // standard input, which no output may be when it is redirected from a file. `option` names
  // it in errors: "--input".
  void input(const std::string& option, const std::string& path);
  // A file the command writes. "" is ignored (an optional output not asked for).
  void output_file(const std::string& option, const std::string& path);
  // A folder the command writes its files in, created by the command when missing.
  void output_folder(const std::string& option, const std::string& path);

  struct Entry {
    std::string option, path;
    bool folder = false;
  };
  const std::vector<Entry>& inputs() const { return inputs_; }
  const std::vector<Entry>& outputs() const { return outputs_; }

  // Steps 1 and 2 above, and the same file given twice as an input: throws ConfigError naming
  // both options and the path, or the option and the place that cannot be written (a create is
  // tried there, so /proc and /sys are refused before any work).
  void check() const;

 private:
  struct StdinFile {
    std::string option;
    dev_t device;
    ino_t inode;
  };
  std::vector<Entry> inputs_, outputs_;
  std::optional<StdinFile> stdin_file_;
};

// Removes the stale temporaries of `output` (step 3): for a file, ".<name>.<pid>.<n>.tmp" beside
// it; for a folder, every ".<any>.<pid>.<n>.tmp" file directly inside it. Only files whose pid is
// not a live process; returns how many were removed. Errors are ignored (a later run retries).
int remove_stale_temporaries(const std::string& output, bool folder);
// The same for the temporary folders ".tmp-<name>-<pid>" that `parent` holds (a sweep of an
// older wavedir built its window sets in them): removed with their contents when the pid is not
// a live process.
int remove_stale_temp_folders(const std::string& parent);
// Whether `pid` is a live process (ours included).
bool process_alive(long pid);

class OutputTransaction {
 public:
  // Checks `plan` (OutputPlan::check), removes stale temporaries, then stages (step 4).
  explicit OutputTransaction(const OutputPlan& plan);
  ~OutputTransaction();  // removes every staged temporary unless committed
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  // Renames every staged file onto its target, then syncs their folders. Throws DataError
  // naming the file, before any rename, when a target is a folder; and when a rename fails (the
  // temporaries not yet renamed are removed).
  void commit();
  // How many files are staged now.
  std::size_t staged() const;

  // Called by AtomicFile::commit() with a finished temporary: true when an open transaction
  // takes it (it will be renamed onto `target` by that transaction's commit), false when no
  // transaction covers `target` (the caller renames it at once).
  static bool stage(const std::string& target, const std::string& temp_path);
  // Renames the staged temporary of `target` into place now, outside its transaction: the one
  // output a failed command keeps on purpose (train's incomplete checkpoint). False when
  // nothing of `target` is staged.
  static bool publish_now(const std::string& target);

 private:
  struct Staged {
    std::string target, temp;
  };
  bool covers(const std::string& key) const;
  std::vector<std::string> files_, folders_;  // weakly canonical
  std::vector<Staged> staged_;
  bool committed_ = false;
};

}  // namespace wavedir::io

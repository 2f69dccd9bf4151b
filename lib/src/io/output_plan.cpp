#include "wavedir/io/output_plan.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>

#include <fcntl.h>
#include <sys/stat.h>
#include <signal.h>
#include <unistd.h>

#include "wavedir/core/error.hpp"

namespace fs = std::filesystem;

namespace wavedir::io {
namespace {

// The path's identity when it may not exist yet: absolute, symbolic links of the existing part
// resolved, "." and ".." removed, no trailing separator.
std::string key_of(const std::string& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  fs::path key = fs::weakly_canonical(absolute, ec);
  if (ec) key = absolute.lexically_normal();
  std::string text = key.string();
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  return text;
}

bool exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

bool is_folder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

// Same file: device and inode when both exist (hard and symbolic links), else the same key.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (exists(a) && exists(b)) return fs::equivalent(a, b, ec) && !ec;
  return key_of(a) == key_of(b);
}

// `inner` lies somewhere below the folder `outer` (not the folder itself).
bool inside(const std::string& inner, const std::string& outer) {
  const fs::path in(key_of(inner)), out(key_of(outer));
  auto i = in.begin();
  for (auto o = out.begin(); o != out.end(); ++o, ++i) {
    if (i == in.end() || *i != *o) return false;
  }
  return i != in.end();
}

// Whether a file can be created in `folder`, tried for real: permissions alone pass a folder of
// a virtual file system (/proc, /sys), where a create then fails only after all the work. The
// probe's name follows the AtomicFile pattern, so one left by a crash is removed as stale.
// `why` gets the system's reason when it cannot.
bool writable_folder(const std::string& folder, std::string* why = nullptr) {
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    if (why) *why = std::strerror(errno);
    return false;
  }
  const std::string probe = (fs::path(folder) / (".wavedir-probe." + std::to_string(::getpid()) + ".0.tmp")).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    if (errno == EEXIST) return true;  // our own probe of a moment ago: the folder takes files
    if (why) *why = std::strerror(errno);
    return false;
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

bool all_digits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

// The pid of an AtomicFile temporary ".<name>.<pid>.<counter>.tmp"; `name` empty matches any
// name. -1 when `file` is not of that pattern.
long temp_file_pid(const std::string& file, const std::string& name) {
  const std::string suffix = ".tmp";
  if (file.size() < 1 + suffix.size() || file.front() != '.' || file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
    return -1;
  const std::string stem = file.substr(1, file.size() - 1 - suffix.size());  // "<name>.<pid>.<counter>"
  const auto dot2 = stem.rfind('.');
  if (dot2 == std::string::npos || dot2 == 0) return -1;
  const auto dot1 = stem.rfind('.', dot2 - 1);
  if (dot1 == std::string::npos || dot1 == 0) return -1;
  const std::string pid = stem.substr(dot1 + 1, dot2 - dot1 - 1), counter = stem.substr(dot2 + 1);
  if (!all_digits(pid) || !all_digits(counter) || pid.size() > 18) return -1;
  if (!name.empty() && stem.substr(0, dot1) != name) return -1;
  return std::stol(pid);
}

// Every open transaction; AtomicFile::commit() asks them, from any thread.
std::mutex g_mutex;
std::vector<OutputTransaction*> g_open;

}  // namespace

void OutputPlan::input(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  if (path == "-") {
    // Standard input redirected from a file (< raw.csv) is that file: no output may be it.
    struct stat st {};
    if (::fstat(STDIN_FILENO, &st) == 0 && S_ISREG(st.st_mode)) stdin_file_ = {option, st.st_dev, st.st_ino};
    return;
  }
  inputs_.push_back({option, path, is_folder(path)});
}

void OutputPlan::output_file(const std::string& option, const std::string& path) {
  if (!path.empty()) outputs_.push_back({option, path, false});
}

void OutputPlan::output_folder(const std::string& option, const std::string& path) {
  if (!path.empty()) outputs_.push_back({option, path, true});
}

void OutputPlan::check() const {
  const std::string never = "; inputs are never modified";
  if (stdin_file_) {
    for (const auto& out : outputs_) {
      struct stat st {};
      if (::stat(out.path.c_str(), &st) == 0 && st.st_dev == stdin_file_->device && st.st_ino == stdin_file_->inode)
        throw ConfigError(out.option + " " + out.path + " is the file standard input reads (" + stdin_file_->option +
                          " -)" + never);
    }
  }
  for (const auto& out : outputs_) {
    const bool out_folder = out.folder || is_folder(out.path);
    for (const auto& in : inputs_) {
      if (same_file(out.path, in.path))
        throw ConfigError(out.option + " " + out.path + " is the same file as " + in.option + " " + in.path + never);
      if (out_folder && inside(in.path, out.path))
        throw ConfigError(out.option + " " + out.path + " is a folder that holds " + in.option + " " + in.path + never);
      if (in.folder && inside(out.path, in.path))
        throw ConfigError(out.option + " " + out.path + " is inside the folder " + in.option + " " + in.path + never);
    }
  }
  for (std::size_t a = 0; a < outputs_.size(); ++a) {
    for (std::size_t b = a + 1; b < outputs_.size(); ++b) {
      if (same_file(outputs_[a].path, outputs_[b].path))
        throw ConfigError(outputs_[b].option + " " + outputs_[b].path + " is the same file as " + outputs_[a].option + " " +
                          outputs_[a].path + "; every output needs its own path");
    }
  }
  // One file given twice as an input (window --input X --input X, also through a link) would
  // count its data twice, or put the same windows in training and test.
  for (std::size_t a = 0; a < inputs_.size(); ++a) {
    for (std::size_t b = a + 1; b < inputs_.size(); ++b) {
      if (same_file(inputs_[a].path, inputs_[b].path))
        throw ConfigError(inputs_[b].option + " " + inputs_[b].path + " is the same file as " + inputs_[a].option + " " +
                          inputs_[a].path + "; give each input once");
    }
  }
  // Where each output goes can be written, or created by the command.
  auto created_by_command = [&](const std::string& folder) {
    return std::any_of(outputs_.begin(), outputs_.end(), [&](const Entry& e) {
      return e.folder && (key_of(e.path) == key_of(folder) || inside(folder, e.path));
    });
  };
  for (const auto& out : outputs_) {
    const std::string what = out.option + " " + out.path;
    if (!out.folder) {
      if (fs::path(out.path).filename().empty() || is_folder(out.path))
        throw ConfigError(what + ": is a folder, give a file name");
      std::string parent = fs::path(out.path).parent_path().string();
      if (parent.empty()) parent = ".";
      if (!exists(parent)) {
        if (created_by_command(parent)) continue;
        throw ConfigError(what + ": the folder " + parent + " does not exist");
      }
      if (!is_folder(parent)) throw ConfigError(what + ": " + parent + " is not a folder");
      std::string why;
      if (!writable_folder(parent, &why)) throw ConfigError(what + ": the folder " + parent + " is not writable (" + why + ")");
      continue;
    }
    if (exists(out.path)) {
      if (!is_folder(out.path)) throw ConfigError(what + ": exists and is not a folder");
      std::string why;
      if (!writable_folder(out.path, &why)) throw ConfigError(what + ": the folder is not writable (" + why + ")");
      continue;
    }
    // A folder to create: its nearest existing ancestor must be a writable folder.
    fs::path ancestor = fs::absolute(out.path).lexically_normal();
    while (!ancestor.empty() && !exists(ancestor.string())) ancestor = ancestor.parent_path();
    if (ancestor.empty() || !is_folder(ancestor.string()))
      throw ConfigError(what + ": cannot be created (" + ancestor.string() + " is not a folder)");
    std::string why;
    if (!writable_folder(ancestor.string(), &why))
      throw ConfigError(what + ": cannot be created, the folder " + ancestor.string() + " is not writable (" + why + ")");
  }
}

bool process_alive(long pid) {
  if (pid <= 0) return true;  // not a process id: never treat it as dead
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

int remove_stale_temporaries(const std::string& output, bool folder) {
  const fs::path target(output);
  std::string dir = folder ? output : target.parent_path().string();
  if (dir.empty()) dir = ".";
  const std::string name = folder ? "" : target.filename().string();
  if (!folder && name.empty()) return 0;
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = temp_file_pid(it->path().filename().string(), name);
    if (pid < 0 || process_alive(pid) || !it->is_regular_file(ec)) continue;
    std::error_code rm;
    if (fs::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

int remove_stale_temp_folders(const std::string& parent) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string file = it->path().filename().string();
    const auto dash = file.rfind('-');
    if (file.rfind(".tmp-", 0) != 0 || dash == std::string::npos || dash <= 5) continue;
    const std::string pid = file.substr(dash + 1);
    if (!all_digits(pid) || pid.size() > 18 || process_alive(std::stol(pid)) || !it->is_directory(ec)) continue;
    std::error_code rm;
    if (fs::remove_all(it->path(), rm) > 0) ++removed;
  }
  return removed;
}

OutputTransaction::OutputTransaction(const OutputPlan& plan) {
  plan.check();
  for (const auto& out : plan.outputs()) {
    remove_stale_temporaries(out.path, out.folder);
    (out.folder ? folders_ : files_).push_back(key_of(out.path));
  }
  std::lock_guard<std::mutex> lock(g_mutex);
  g_open.push_back(this);
}

OutputTransaction::~OutputTransaction() {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_open.erase(std::remove(g_open.begin(), g_open.end(), this), g_open.end());
  for (const auto& s : staged_) std::remove(s.temp.c_str());
}

bool OutputTransaction::covers(const std::string& key) const {
  if (std::find(files_.begin(), files_.end(), key) != files_.end()) return true;
  const std::string parent = fs::path(key).parent_path().string();
  return std::find(folders_.begin(), folders_.end(), parent) != folders_.end();
}

std::size_t OutputTransaction::staged() const {
  std::lock_guard<std::mutex> lock(g_mutex);
  return staged_.size();
}

bool OutputTransaction::stage(const std::string& target, const std::string& temp_path) {
  const std::string key = key_of(target);
  std::lock_guard<std::mutex> lock(g_mutex);
  for (auto it = g_open.rbegin(); it != g_open.rend(); ++it) {
    OutputTransaction& t = **it;
    if (t.committed_ || !t.covers(key)) continue;
    // Written twice: the later version wins, the earlier temporary goes.
    for (auto s = t.staged_.begin(); s != t.staged_.end(); ++s) {
      if (key_of(s->target) == key) {
        std::remove(s->temp.c_str());
        t.staged_.erase(s);
        break;
      }
    }
    t.staged_.push_back({target, temp_path});
    return true;
  }
  return false;
}

bool OutputTransaction::publish_now(const std::string& target) {
  const std::string key = key_of(target);
  std::lock_guard<std::mutex> lock(g_mutex);
  for (auto* t : g_open) {
    for (auto s = t->staged_.begin(); s != t->staged_.end(); ++s) {
      if (key_of(s->target) != key) continue;
      const bool renamed = std::rename(s->temp.c_str(), s->target.c_str()) == 0;
      if (!renamed) std::remove(s->temp.c_str());
      t->staged_.erase(s);
      return renamed;
    }
  }
  return false;
}

void OutputTransaction::commit() {
  std::lock_guard<std::mutex> lock(g_mutex);
  // The one rename failure known in advance: a folder where a file goes. Checked for every
  // target before the first rename, so that it leaves all the old outputs as they were.
  for (const auto& s : staged_) {
    if (is_folder(s.target)) throw DataError(located(s.target, 0, 0, "is a folder, not replaced by an output file"));
  }
  std::set<std::string> folders;
  while (!staged_.empty()) {
    const Staged s = staged_.front();
    if (std::rename(s.temp.c_str(), s.target.c_str()) != 0)
      throw DataError(located(s.target, 0, 0, std::string("cannot rename the temporary file into place: ") + std::strerror(errno)));
    staged_.erase(staged_.begin());
    const std::string parent = fs::path(s.target).parent_path().string();
    folders.insert(parent.empty() ? "." : parent);
  }
  committed_ = true;
  g_open.erase(std::remove(g_open.begin(), g_open.end(), this), g_open.end());
  // Make the renames durable; failure here is not fatal (the data itself was fsynced).
  for (const auto& folder : folders) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0) continue;
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace wavedir::io

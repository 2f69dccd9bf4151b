#pragma once
// The built `wavedir` as a child process the test controls: started without a shell, signalled,
// waited for with a deadline, its I/O counters and peak memory read (Linux /proc, wait4).
#include <sys/resource.h>
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace wavedir::test {

// Starts WAVEDIR_BINARY with `args`; stdout and stderr go to the files named, standard input is
// `stdin_fd` (or /dev/null when -1).
pid_t spawn_wavedir(const std::vector<std::string>& args, const std::string& out_path, const std::string& err_path,
                    int stdin_fd = -1);

struct ChildEnd {
  bool exited = false;  // false: still running at the deadline, and killed (SIGKILL)
  int exit_code = -1;   // when exited; 128 + signal when a signal ended it
  double seconds = 0;   // from the call to its end
  long max_rss_kib = 0; // its peak resident set (wait4's ru_maxrss)
};
// Waits at most `timeout_s` for `pid`.
ChildEnd wait_child(pid_t pid, double timeout_s);

// Bytes the process has read so far (rchar of /proc/PID/io); -1 once it is gone.
std::int64_t bytes_read(pid_t pid);

}  // namespace wavedir::test

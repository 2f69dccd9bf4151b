#include "wavedir/core/interrupt.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

#include "wavedir/core/error.hpp"

namespace wavedir {
namespace {
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_signal(int) { g_interrupted = 1; }
}  // namespace

void install_interrupt_handler() {
  // sigaction rather than std::signal: glibc's signal() sets SA_RESTART, which resumes a
  // blocked read after the handler, so a command waiting on an idle FIFO ignored Ctrl-C.
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A closed terminal (SIGHUP) is a stop like any other: a training saves its state, outputs
  // are removed (the default action would kill the process with nothing saved).
  sigaction(SIGHUP, &action, nullptr);
}

bool interrupt_requested() { return g_interrupted != 0; }

void throw_if_interrupted() {
  if (g_interrupted) throw Interrupted();
}

int open_interruptible(const char* path, int flags) {
  for (;;) {
    throw_if_interrupted();
    const int fd = ::open(path, flags | O_CLOEXEC);
    if (fd >= 0 || errno != EINTR) return fd;
    throw_if_interrupted();  // an open of a FIFO waits for a writer
  }
}

ssize_t read_interruptible(int fd, void* data, std::size_t bytes) {
  for (;;) {
    throw_if_interrupted();
    // A signal between the check above and a blocking read would be lost until data came:
    // wait in short polls instead, checking the flag between them.
    pollfd ready{fd, POLLIN, 0};
    const int polled = ::poll(&ready, 1, 200);
    if (polled == 0 || (polled < 0 && errno == EINTR)) continue;
    const ssize_t got = ::read(fd, data, bytes);
    if (got >= 0 || errno != EINTR) return got;
  }
}

}  // namespace wavedir

#pragma once
// Ctrl-C handling: SIGINT, SIGTERM and SIGHUP only set a flag; long loops poll it and throw
// Interrupted, so destructors run and temporary outputs are removed (exit code 130).
// The handlers are installed without SA_RESTART, so a read blocked on a pipe, a FIFO or a
// terminal returns EINTR at the signal instead of waiting for data that may never come.
#include <cstddef>

#include <sys/types.h>

namespace wavedir {

void install_interrupt_handler();
bool interrupt_requested();
void throw_if_interrupted();  // throws wavedir::Interrupted when the flag is set

// open(2) and read(2) for readers that may block (FIFOs, pipes, standard input): a call
// interrupted by SIGINT, SIGTERM or SIGHUP throws Interrupted; one interrupted by any other signal is
// retried. Otherwise they return what the system call returned (errno set on -1).
int open_interruptible(const char* path, int flags);
ssize_t read_interruptible(int fd, void* data, std::size_t bytes);

}  // namespace wavedir

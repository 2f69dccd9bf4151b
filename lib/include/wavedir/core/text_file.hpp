#pragma once
// Text files that wavedir reads whole into memory (configs, transects and tolerances files,
// reports, trial files), read with bounds: a file that is not text, or larger than its kind of
// file can be, is refused after its first block, not after filling memory (docs/reliability.md).
#include <cstddef>
#include <string>

namespace wavedir {

// What a refusal throws: ConfigError (exit 2) for the files a user writes, DataError (exit 1)
// for the files wavedir wrote itself (docs/design.md §5).
enum class TextFileRole { Config, Data };

// A config, a transects or a tolerances file: far beyond any hand-written one.
constexpr std::size_t kConfigTextMaxBytes = std::size_t{16} << 20;
// A report or a trial file that wavedir wrote (a sweep's report lists its whole plan).
constexpr std::size_t kReportTextMaxBytes = std::size_t{256} << 20;

// The bytes of the file at `path` (a regular file, a FIFO or a device), or an error naming it:
//   "<path>: cannot open the file (<reason>)", "<path>: read error: <reason>"
//   "<path>: not a text file (a NUL byte at offset N)"
//   "<path>: more than the 16 MiB a <what> may have (N bytes)"
// A regular file is measured before it is read; any other file is read in 64 KiB blocks and
// refused at the block that passes `max_bytes`, so the memory taken never exceeds `max_bytes`
// plus one block whatever the file (/dev/zero has no size to stat). Every block is checked for
// NUL bytes as it arrives, so a binary file fails at its first block. A read that SIGINT or
// SIGTERM interrupts throws Interrupted (a FIFO without a writer does not hold Ctrl-C).
std::string read_text_file(const std::string& path, std::size_t max_bytes, const std::string& what, TextFileRole role);

}  // namespace wavedir

#pragma once

#include <optional>
#include <string>

#include "source/limits.h"

namespace mien {

// The bytes of the file at `path`, which must be a regular file of at most `limit.bytes`;
// nullopt with `error` set to a readable reason otherwise ("is a folder, not a file", "is a
// FIFO, not a regular file", "is 20 MiB, more than the 16 MiB mien reads for a script", or the
// system's reason such as "No such file or directory").
//
// The file is checked before it is opened (stat), opened without blocking (O_NONBLOCK, so a FIFO
// with no writer cannot hang the open), checked again on the open descriptor (fstat: what was
// opened is what was read), and read no further than the limit (a file that grows while it is
// read, or a /proc file whose size says 0, still stops there).
std::optional<std::string> read_input_file(const std::string& path, InputLimit limit,
                                           std::string& error);

// "4 KiB", "16 MiB": a size as messages give it.
std::string describe_size(std::size_t bytes);

}  // namespace mien

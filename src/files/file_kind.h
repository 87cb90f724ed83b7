#pragma once

#include <sys/types.h>

namespace mien {

// What a file that is not a regular one is, as messages name it ("a folder", "a FIFO (named
// pipe)", "a character device", ...), from its stat(2) mode: why mien will not read it as an
// input nor write over it as an output.
const char* file_kind_name(mode_t mode);

}  // namespace mien

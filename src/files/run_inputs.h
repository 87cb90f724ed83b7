#pragma once

#include <string>

namespace mien {

// The files this run has read, by device and inode, so that no output replaces one of them
// (`mien convert a.mien -o a.mien`, a hard link, a symlink to the script: all the same file).
// Readers call remember_input() for every file they open; a path that cannot be stat'ed is
// ignored (the read fails on its own). Thread-safe.
void remember_input(const std::string& path);
void remember_input(int descriptor);

// True when the file with this device and inode was read by this run.
bool is_input_of_this_run(unsigned long long device, unsigned long long inode);

// Forgets every input (tests that run several verbs in one process).
void forget_inputs();

}  // namespace mien

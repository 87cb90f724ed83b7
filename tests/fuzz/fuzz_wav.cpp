// A WAVE file (`@audio take.wav`): the RIFF chunks, the format header and the samples, mixed down
// to mono. read_wav reads a path, so the bytes go into an anonymous in-memory file named by its
// /proc/self/fd link: nothing is written to disk.

#include <sys/mman.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "speech/wav_file.h"

namespace {
int memory_file = -1;
std::string memory_path;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    memory_file = memfd_create("mien-fuzz-wav", 0);
    if (memory_file < 0)
        std::abort();
    memory_path = "/proc/self/fd/" + std::to_string(memory_file);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (ftruncate(memory_file, 0) != 0 ||
        pwrite(memory_file, data, size, 0) != static_cast<ssize_t>(size))
        std::abort();
    mien::PcmAudio audio;
    std::string error;
    (void)mien::read_wav(memory_path, audio, error);
    return 0;
}

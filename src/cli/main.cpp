#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "cli/verb.h"
#include "files/temporary_file.h"

int main(int argc, char** argv) {
    // Freed memory handed back to the OS is paid again, page by page, on the next touch (about
    // 14 us a page on this project's VMs); keep it in the process instead.
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
    mallopt(M_TOP_PAD, 64 * 1024 * 1024);
    mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);

    std::vector<std::string> args(argv + 1, argv + argc);
    const bool terminal = isatty(STDERR_FILENO);
    const bool colour = terminal && std::getenv("NO_COLOR") == nullptr;
    // A signal that ends mien takes its temporary files with it (files/temporary_file.h).
    mien::remove_temporaries_on_signals();
    const int code = mien::cli::run_mien(args, std::cout, std::cerr, colour, terminal);
    // What went to standard output must have arrived (`mien convert -o - > /dev/full`).
    if (!std::cout.flush() && code == mien::cli::kExitOk) {
        std::cerr << "mien: cannot write to standard output\n";
        return mien::cli::kExitIo;
    }
    return code;
}

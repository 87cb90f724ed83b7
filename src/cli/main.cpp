#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "cli/verb.h"

int main(int argc, char** argv) {
    // Freed memory handed back to the OS is paid again, page by page, on the next touch (about
    // 14 us a page on this project's VMs); keep it in the process instead.
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
    mallopt(M_TOP_PAD, 64 * 1024 * 1024);
    mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);

    std::vector<std::string> args(argv + 1, argv + argc);
    const bool terminal = isatty(STDERR_FILENO);
    const bool colour = terminal && std::getenv("NO_COLOR") == nullptr;
    return mien::cli::run_mien(args, std::cout, std::cerr, colour, terminal);
}

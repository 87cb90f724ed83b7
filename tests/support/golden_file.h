#pragma once

// Golden files: committed text a test's output must equal, regenerated after an intended change
// with MIEN_UPDATE_GOLDEN=1 in the environment, and the diff then reviewed like code.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/file_text.h"

namespace mien::test {

// Whether this run writes the golden files instead of comparing with them (MIEN_UPDATE_GOLDEN=1).
inline bool updating_golden_files() {
    const char* update = std::getenv("MIEN_UPDATE_GOLDEN");
    return update != nullptr && std::string(update) == "1";
}

// Compares `actual` with the golden file at `path`; when updating, writes the file (and its
// folder) instead. "" when they match, else the first line that differs and how to regenerate:
// use it as EXPECT_EQ(compare_golden(path, actual), "").
inline std::string compare_golden(const std::filesystem::path& path, const std::string& actual) {
    const std::string shown = path.string();
    if (updating_golden_files()) {
        std::error_code ignored;
        std::filesystem::create_directories(path.parent_path(), ignored);
        std::ofstream out(path, std::ios::binary);
        out << actual;
        return out ? "" : "cannot write " + shown;
    }
    if (!std::filesystem::exists(path))
        return shown + " is missing; run the test with MIEN_UPDATE_GOLDEN=1 to create it";
    const std::string expected = file_text(path);
    if (expected == actual)
        return "";
    // Point at the first differing line, which is what a reviewer needs.
    std::istringstream a(expected), b(actual);
    std::string la, lb;
    int line = 1;
    while (true) {
        const bool ga = static_cast<bool>(std::getline(a, la));
        const bool gb = static_cast<bool>(std::getline(b, lb));
        if (!ga && !gb)
            break;
        if (!ga || !gb || la != lb) {
            return shown + ":" + std::to_string(line) +
                   " differs\n  expected: " + (ga ? la : "(end of file)") +
                   "\n  actual:   " + (gb ? lb : "(end of file)") +
                   "\n(MIEN_UPDATE_GOLDEN=1 regenerates the golden files; review the diff)";
        }
        ++line;
    }
    return shown + " differs in line endings or the final newline";
}

}  // namespace mien::test

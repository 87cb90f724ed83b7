#pragma once

// The third-party data beside the repository (../shared: OpenFace's test table, the aligners'
// TextGrids, ICT's head ...), which is never copied into it and which a user's clone has not:
// a test that needs it skips, saying what is missing.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "source/source_file.h"

namespace mien::test {

// The path of `relative` in ../shared: shared_path("data/openface/OpenFace_Test.csv").
inline std::string shared_path(std::string_view relative) {
    return std::string(MIEN_SHARED_DIR) + "/" + std::string(relative);
}

// OpenFace 2.2's own output for its test video: the one real AU table the tests read.
inline const std::string kOpenFaceTestTable = shared_path("data/openface/OpenFace_Test.csv");

// ICT FaceKit's neutral head, the imported face the tests carry the rig to.
inline const std::string kIctHead = shared_path("faces/ict-facekit/generic_neutral_mesh.obj");

// `path` read as an input of `limit` (source/source_file.h); null, with the test failed by the
// reason, when it cannot be read.
inline SourceFilePtr read_shared_file(const std::string& path, InputLimit limit) {
    std::string error;
    SourceFilePtr file = read_source_file(path, limit, error);
    if (!file)
        ADD_FAILURE() << "cannot read " << path << ": " << error;
    return file;
}

// The files of the folder `folder` (a path) whose names end in `extension`, in name order: the
// same on every machine, as a directory's own order is not.
inline std::vector<std::filesystem::path> files_in(const std::string& folder,
                                                   std::string_view extension) {
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (entry.path().extension() == extension)
            paths.push_back(entry.path());
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

}  // namespace mien::test

// Skips the running test when `path` (a file or folder of ../shared) is absent (a statement:
// `REQUIRE_SHARED(path);`).
#define REQUIRE_SHARED(path)                                             \
    do {                                                                 \
        if (!std::filesystem::exists(path))                              \
            GTEST_SKIP() << "no " << (path) << " (../shared is absent)"; \
    } while (false)

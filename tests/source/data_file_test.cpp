#include "source/data_file.h"

#include <gtest/gtest.h>

#include "source/limits.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

TEST(DataFile, AFileThatCannotBeReadIsOneErrorSayingWhatItIs) {
    std::vector<Diagnostic> diagnostics;
    const SourceFilePtr file = read_data_file(
        "/nonexistent/mien/blend.rules", input_limits::kBlendRules, "blend rules", diagnostics);
    EXPECT_EQ(file, nullptr);
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].severity, Severity::error);
    EXPECT_EQ(diagnostics[0].message,
              "cannot read the blend rules '/nonexistent/mien/blend.rules': No such file or "
              "directory");
}

TEST(DataFile, AFileThatCanBeReadAddsNothing) {
    const test::ScratchFolder scratch;
    const std::string path = scratch.write("visemes.txt", "sil 0\n");
    std::vector<Diagnostic> diagnostics;
    const SourceFilePtr file =
        read_data_file(path, input_limits::kVisemeTable, "viseme table", diagnostics);
    ASSERT_NE(file, nullptr);
    EXPECT_EQ(file->text(), "sil 0\n");
    EXPECT_TRUE(diagnostics.empty());
}

}  // namespace
}  // namespace mien

// `mien aus --markdown` is docs/au-gallery.md, and every picture it shows is committed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "cli/verb.h"
#include "facs/action_unit.h"
#include "support/golden_file.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

TEST(AuGallery, MarkdownIsTheGalleryPage) {
    const VerbRun r = run({"aus", "--markdown"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    for (const ActionUnit& au : au_catalogue()) {
        EXPECT_NE(r.out.find("alt=\"AU" + std::to_string(au.number) + "\">"), std::string::npos)
            << "AU" << au.number;
    }
    EXPECT_NE(r.out.find("| L46 | wink | "), std::string::npos);

    const fs::path page = fs::path(MIEN_SOURCE_DIR) / "docs" / "au-gallery.md";
    EXPECT_EQ(test::compare_golden(page, r.out), "") << "docs/au-gallery.md is out of date";
}

TEST(AuGallery, EveryPictureIsCommitted) {
    const VerbRun r = run({"aus", "--markdown"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    const std::regex image("src=\"(images/au/[^\"]+)\"");
    std::set<std::string> pictures;
    for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), image);
         it != std::sregex_iterator(); ++it) {
        pictures.insert((*it)[1]);
    }
    EXPECT_GT(pictures.size(), static_cast<std::size_t>(kAuCount));  // the AUs and the neutrals
    for (const std::string& picture : pictures) {
        EXPECT_TRUE(fs::exists(fs::path(MIEN_SOURCE_DIR) / "docs" / picture))
            << picture << ": run 'mien aus --gallery docs/images/au'";
    }
}

TEST(AuGallery, BadCommandLines) {
    EXPECT_EQ(run({"aus", "--gallery"}).code, kExitUsage);
    EXPECT_EQ(run({"aus", "--markdown", "12"}).code, kExitUsage);
    const VerbRun size = run({"aus", "--gallery", testing::TempDir(), "--size", "huge"});
    EXPECT_EQ(size.code, kExitUsage);
    EXPECT_NE(size.err.find("--size wants WIDTHxHEIGHT"), std::string::npos) << size.err;
}

}  // namespace
}  // namespace mien::cli

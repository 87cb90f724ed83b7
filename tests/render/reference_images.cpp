#include "render/reference_images.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "support/golden_file.h"

namespace mien::testing {

namespace fs = std::filesystem;

StillOptions small_still(ViewPreset view) {
    StillOptions o;
    o.width = 256;
    o.height = 256;
    o.view = view;
    return o;
}

void expect_matches_reference(const std::string& name, const Image& actual) {
    const fs::path reference = fs::path(MIEN_TEST_DIR) / "reference" / (name + ".png");
    std::string error;
    if (test::updating_golden_files()) {
        fs::create_directories(reference.parent_path());
        ASSERT_TRUE(write_png(actual, reference.string(), error)) << error;
        std::cout << "updated " << reference << '\n';
        return;
    }
    const auto expected = read_png(reference.string(), error);
    ASSERT_TRUE(expected) << reference << ": " << error
                          << " (create it with MIEN_UPDATE_GOLDEN=1 and look at it)";
    const ImageDifference d = compare_images(*expected, actual, kPixelTolerance);
    const bool ok =
        d.same_size && d.mean <= kMaxMeanDifference && d.fraction_over <= kMaxFractionOver;
    if (!ok) {
        const fs::path out = fs::path(MIEN_RENDER_OUTPUT_DIR);
        fs::create_directories(out);
        write_png(actual, (out / (name + ".actual.png")).string(), error);
        if (d.same_size)
            write_png(d.visual, (out / (name + ".diff.png")).string(), error);
        ADD_FAILURE() << name << " differs from " << reference << ": mean " << d.mean
                      << " levels, max " << d.max << ", " << d.fraction_over * 100.0
                      << " % of pixels over " << kPixelTolerance << " levels; see " << out / name
                      << ".actual.png and .diff.png (regenerate with MIEN_UPDATE_GOLDEN=1 after "
                         "an intended change, and look at the pictures)";
    }
}

}  // namespace mien::testing

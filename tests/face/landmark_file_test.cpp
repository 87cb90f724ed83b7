#include "face/landmark_file.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "face/default_head.h"

namespace mien {
namespace {

using L = Landmark;

TEST(LandmarkFile, ReadsNamedPointsInFileUnits) {
    const LandmarkFile file = parse_landmark_file(
        make_source("head.landmarks",
                    "# from the modelling tool\nmien-landmarks 1\nnose_tip 0 160 11  # cm\n"
                    "chin 0.5 150 9\n"),
        0.01f);
    ASSERT_TRUE(file.ok()) << format_diagnostics(file.diagnostics);
    EXPECT_EQ(file.count(), 2u);
    const auto nose = file.given[static_cast<std::size_t>(L::nose_tip)];
    ASSERT_TRUE(nose.has_value());
    EXPECT_NEAR(nose->y, 1.60f, 1e-6f);
    EXPECT_NEAR(file.given[static_cast<std::size_t>(L::chin)]->x, 0.005f, 1e-7f);

    FaceLandmarks fitted;
    const FaceLandmarks merged = apply_landmark_file(fitted, file);
    EXPECT_NEAR(merged[L::nose_tip].z, 0.11f, 1e-6f);
    EXPECT_EQ(merged[L::stomion], glm::vec3(0.0f));
}

TEST(LandmarkFile, ProblemsAreLocatedWithHints) {
    const LandmarkFile file = parse_landmark_file(
        make_source("head.landmarks",
                    "mien-landmarks 1\nnose_tipp 0 1 2\nchin 0 x 2\nstomion 1 2\nchin 1 2 3\n"
                    "chin 1 2 3\n"),
        1.0f);
    ASSERT_EQ(file.diagnostics.size(), 4u) << format_diagnostics(file.diagnostics);
    const std::string text = format_diagnostics(file.diagnostics);
    EXPECT_NE(text.find("head.landmarks:2:1: error: unknown landmark 'nose_tipp'"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("did you mean 'nose_tip'?"), std::string::npos);
    EXPECT_NE(text.find("head.landmarks:3:8: error: 'x' is not a number"), std::string::npos);
    EXPECT_NE(text.find("'stomion' wants three numbers"), std::string::npos);
    EXPECT_NE(text.find("head.landmarks:6:1: error: 'chin' is given twice"), std::string::npos);

    const LandmarkFile no_header =
        parse_landmark_file(make_source("h.landmarks", "nose_tip 0 1 2\n"), 1.0f);
    EXPECT_FALSE(no_header.ok());
    EXPECT_FALSE(parse_landmark_file(make_source("h.landmarks", ""), 1.0f).ok());
}

// Numbers are read with from_chars: whole, finite, independent of the locale (std::stof under
// a decimal-comma locale read "0.031" as 0 and stopped).
TEST(LandmarkFile, OnlyWholeFiniteNumbersAreNumbers) {
    for (const std::string& bad :
         std::vector<std::string>{"inf", "nan", "-inf", "1.2.3", "0,031", std::string(400, '9')}) {
        const LandmarkFile file = parse_landmark_file(
            make_source("h.landmarks", "mien-landmarks 1\nchin 0 " + bad + " 2\n"), 1.0f);
        EXPECT_NE(format_diagnostics(file.diagnostics)
                      .find("h.landmarks:2:8: error: '" + bad + "' is not a number"),
                  std::string::npos)
            << bad << "\n"
            << format_diagnostics(file.diagnostics);
    }
    const LandmarkFile cr = parse_landmark_file(
        make_source("h.landmarks", "mien-landmarks 1\rchin +0.5 1e2 2\rnose_tip 0 1 2\r"), 1.0f);
    ASSERT_TRUE(cr.ok()) << format_diagnostics(cr.diagnostics);
    EXPECT_EQ(cr.count(), 2u);
    EXPECT_FLOAT_EQ(cr.given[static_cast<std::size_t>(L::chin)]->y, 100.0f);
}

TEST(LandmarkFile, WhatIsWrittenReadsBack) {
    const FaceLandmarks& truth = default_head().landmarks;
    std::ostringstream out;
    write_landmark_file(out, truth, 0.01f, "fitted by mien\nsecond line");
    const LandmarkFile file = parse_landmark_file(make_source("x.landmarks", out.str()), 0.01f);
    ASSERT_TRUE(file.ok()) << format_diagnostics(file.diagnostics) << out.str();
    ASSERT_EQ(file.count(), kLandmarkCount);
    for (std::size_t l = 0; l < kLandmarkCount; ++l)
        EXPECT_LT(glm::length(*file.given[l] - truth.position[l]), 1e-6f);
    EXPECT_EQ(sidecar_landmark_path("/a/b/head.obj"), "/a/b/head.landmarks");
}

}  // namespace
}  // namespace mien

#include "blend/tracks_svg.h"

#include <gtest/gtest.h>

#include <sstream>

#include "blend/performance_sampler.h"
#include "perform/perform.h"
#include "support/built_performance.h"

namespace mien {
namespace {

TEST(TracksSvg, ShowsInstancesWordsAndActiveAus) {
    const PerformResult loaded =
        perform_file(std::string(MIEN_SOURCE_DIR) + "/tests/schedule/scripts/greeting.mien");
    ASSERT_TRUE(loaded.ok()) << format_diagnostics(loaded.diagnostics);
    const PerformanceSampler sampler(loaded.performance, loaded.rules);
    const auto frames = sample_frames(sampler, loaded.performance.duration(), 60);
    std::ostringstream out;
    write_tracks_svg(out, loaded.performance, frames, 60);
    const std::string svg = out.str();
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    for (const char* text :
         {">smile<", ">surprise<", ">1+2+5B+26<", ">lower face<", ">head<", ">Hello<", ">prize<",
          ">AU12<", ">lip corner puller<", ">AU45<", ">seconds<"}) {
        EXPECT_NE(svg.find(text), std::string::npos) << text;
    }
    // Idle drift stays below the lane threshold: no lane for it.
    EXPECT_EQ(svg.find(">AU61<"), std::string::npos);
}

TEST(TracksSvg, EscapesText) {
    PerformanceDraft draft;
    draft.name = "a<b&c";
    draft.timeline.words.push_back({"\"quoted\"", Seconds{0}, Seconds{0.3}, {}});
    draft.timeline.end = Seconds{0.3};
    const Performance p = test::built(draft);
    std::ostringstream out;
    write_tracks_svg(out, p, std::vector<AuFrame>(10), 30);
    EXPECT_NE(out.str().find("a&lt;b&amp;c"), std::string::npos);
    EXPECT_NE(out.str().find("&quot;quoted&quot;"), std::string::npos);
}

}  // namespace
}  // namespace mien

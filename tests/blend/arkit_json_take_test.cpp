// ARKit takes as JSON: mien's own --arkit-json reads back as its CSV does, NVIDIA Audio2Face's
// blend-shape export (composed here in its layout: exportFps, facsNames, weightMat) reads by its
// names, and every broken file is a located error.
#include "blend/arkit_json_take.h"

#include <gtest/gtest.h>

#include <sstream>

namespace mien {
namespace {

std::string formatted(const std::vector<Diagnostic>& diagnostics) {
    return format_diagnostics(diagnostics, {false, false});
}

std::size_t shape(std::string_view name) {
    return *arkit_shape_index(name);
}

std::vector<ArkitFrame> some_frames() {
    std::vector<ArkitFrame> frames(5);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        frames[i].shapes[shape("JawOpen")] = 0.1f * static_cast<float>(i);
        frames[i].shapes[shape("EyeBlinkRight")] = i == 2 ? 1.0f : 0.0f;
        frames[i].shapes[shape("TongueOut")] = 0.25f;
        frames[i].rotations[*live_link_rotation_index("HeadYaw")] = -0.05f * static_cast<float>(i);
        frames[i].rotations[*live_link_rotation_index("LeftEyePitch")] = 0.125f;
    }
    return frames;
}

LiveLinkRead read_text(const std::string& text, const std::string& name = "take.json") {
    return read_arkit_json_take(make_source(name, text));
}

TEST(ArkitJsonTake, MiensOwnJsonReadsBackAsItsCsvDoes) {
    const std::vector<ArkitFrame> frames = some_frames();
    std::ostringstream json, csv;
    write_arkit_json(json, frames, 30);
    write_live_link_csv(csv, frames, 30);
    EXPECT_TRUE(is_arkit_json_take(json.str()));
    EXPECT_FALSE(is_arkit_json_take(csv.str()));
    const LiveLinkRead a = read_text(json.str());
    const LiveLinkRead b = read_live_link_csv(make_source("take.csv", csv.str()), 30.0);
    ASSERT_TRUE(a.table) << formatted(a.diagnostics);
    ASSERT_TRUE(b.table) << formatted(b.diagnostics);
    EXPECT_TRUE(a.diagnostics.empty()) << formatted(a.diagnostics);
    ASSERT_EQ(a.table->frames.size(), frames.size());
    EXPECT_EQ(a.table->fps, 30);
    EXPECT_TRUE(a.table->has_head);
    EXPECT_TRUE(a.table->has_eyes);
    EXPECT_EQ(a.table->has_shape, b.table->has_shape);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        // Its times as written: seconds with six decimals.
        EXPECT_NEAR(a.table->times[i], b.table->times[i], 1e-6);
        EXPECT_NEAR(a.table->times[i], static_cast<double>(i) / 30, 1e-6);
        for (std::size_t k = 0; k < kArkitShapeCount; ++k)
            EXPECT_NEAR(a.table->frames[i].shapes[k], frames[i].shapes[k], 1e-6);
        for (std::size_t k = 0; k < kLiveLinkRotationCount; ++k)
            EXPECT_NEAR(a.table->frames[i].rotations[k], frames[i].rotations[k], 1e-6);
    }
}

TEST(ArkitJsonTake, AnAudio2FaceExportReadsByItsNames) {
    // Apple's spelling, in an order of its own, a subset of the 52, as Audio2Face writes them.
    const std::string text = R"({
  "exportFps": 24,
  "trackPath": "/World/audio2face/CoreFullface",
  "numPoses": 3,
  "numFrames": 3,
  "facsNames": ["jawOpen", "mouthSmileLeft", "eyeBlinkRight"],
  "weightMat": [
    [0.0, 0.5, 0.0],
    [0.25, 0.75, 1.0],
    [0.5, 1.0, 0.0]
  ],
  "joints": ["jaw"],
  "rotations": [[[0, 0, 0, 1]]],
  "translations": [[[0, 0, 0]]]
})";
    EXPECT_TRUE(is_arkit_json_take(text));
    const LiveLinkRead read = read_text(text);
    ASSERT_TRUE(read.table) << formatted(read.diagnostics);
    const LiveLinkTable& t = *read.table;
    ASSERT_EQ(t.frames.size(), 3u);
    EXPECT_EQ(t.fps, 24);
    EXPECT_NEAR(t.times[2], 2.0 / 24, 1e-12);
    EXPECT_FLOAT_EQ(t.frames[1].shapes[shape("JawOpen")], 0.25f);
    EXPECT_FLOAT_EQ(t.frames[1].shapes[shape("MouthSmileLeft")], 0.75f);
    EXPECT_FLOAT_EQ(t.frames[1].shapes[shape("EyeBlinkRight")], 1.0f);
    EXPECT_FLOAT_EQ(t.frames[1].shapes[shape("EyeBlinkLeft")], 0.0f);
    EXPECT_TRUE(t.has_shape[shape("JawOpen")]);
    EXPECT_FALSE(t.has_shape[shape("EyeBlinkLeft")]);
    EXPECT_FALSE(t.has_head);
    EXPECT_FALSE(t.has_eyes);
    // Its joints are not read, and it says so.
    const std::string notes = formatted(read.diagnostics);
    EXPECT_NE(
        notes.find("take.json:12:13: note: the joints' rotations and translations are not read"),
        std::string::npos)
        << notes;
}

TEST(ArkitJsonTake, EveryBrokenTakeIsALocatedError) {
    struct Case {
        std::string text, expected;
    };
    const Case cases[] = {
        {R"({"exportFps": 60, "facsNames": ["eyeBlinkLeft", "jawOpn"], "weightMat": [[0, 0]]})",
         "take.json:1:49: error: 'jawOpn' is no ARKit blend shape"},
        {R"({"exportFps": 60, "facsNames": ["eyeBlinkLeft"], "weightMat": [[0.1], [0.2, 0.3]]})",
         "take.json:1:71: error: a row of \"weightMat\" has 2 values for 1 names"},
        {R"({"exportFps": 60, "facsNames": ["jawOpen"], "weightMat": [[0.1], [0.3,]]})",
         "take.json:1:71: error: malformed JSON: expected a JSON value"},
        {"{\"exportFps\": 60, \"facsNames\": [\"jawOpen\"],\n \"weightMat\": [[0.1]]",
         "take.json:2:22: error: malformed JSON: expected ',' or '}' in the object"},
        {R"({"exportFps": 0, "facsNames": ["jawOpen"], "weightMat": [[0.1]]})",
         "take.json:1:15: error: \"exportFps\" must be above 0 and at most 1000 frames per second"},
        {R"({"exportFps": 60, "facsNames": ["jawOpen"]})",
         "take.json:1:1: error: the take has no \"weightMat\" member"},
        {R"({"exportFps": 60, "facsNames": ["jawOpen", "JawOpen"], "weightMat": [[0, 0]]})",
         "take.json:1:44: error: 'JawOpen' is named twice"},
        {R"({"exportFps": 60, "facsNames": ["jawOpen"], "weightMat": []})",
         "take.json:1:58: error: \"weightMat\" has no frames"},
        {R"({"format": "mien-arkit 2", "fps": 60, "shapes": [], "frames": []})",
         "take.json:1:12: error: 'mien-arkit 2' is no format mien reads"},
        {R"({"format": "mien-arkit 1", "fps": 60, "shapes": ["JawOpen"], "rotations": ["HeadYaw"],
 "frames": [{"time": 0, "shapes": [0], "rotations": [4]}]})",
         "take.json:2:54: error: a rotation of 4 is beyond ±π"},
        {R"({"format": "mien-arkit 1", "fps": 60, "shapes": ["JawOpen"],
 "frames": [{"time": 0.5, "shapes": [0]}, {"time": 0.5, "shapes": [0]}]})",
         "take.json:2:52: error: this frame's time (0.5 s) is not after the last one's"},
        {R"({"format": "mien-arkit 1", "fps": 60, "shapes": ["JawOpen"], "rotations": ["HeadYawn"],
 "frames": []})",
         "take.json:1:76: error: 'HeadYawn' is no ARKit rotation"},
        {R"(["not", "an", "object"])",
         "take.json:1:1: error: an ARKit take in JSON is an object, not an array"},
        {R"({"hello": "world"})",
         "take.json:1:1: error: a JSON object of no ARKit take layout mien reads"},
        {R"({"format": "mien-arkit 1", "fps": 60, "shapes": ["JawOpen"],
 "frames": [{"time": -1e300, "shapes": [0]}, {"time": 1e300, "shapes": [0]}]})",
         "take.json:2:46: error: this frame is 2e+300 s into the take, past 24 hours"},
        {R"({"exportFps": 0.0000078125, "facsNames": ["jawOpen"], "weightMat": [[0.1], [0.2]]})",
         "take.json:1:76: error: this frame is 128000 s into the take, past 24 hours"},
        {"{\"exportFps\": 60, \"facsNames\": [\"jaw\nOpen\"]}",
         "take.json:1:37: error: malformed JSON: a control character inside a string"},
    };
    for (const Case& c : cases) {
        const LiveLinkRead read = read_text(c.text);
        EXPECT_FALSE(read.table) << c.text;
        const std::string said = formatted(read.diagnostics);
        EXPECT_NE(said.find(c.expected), std::string::npos) << c.text << "\n" << said;
    }
    // The misspelt name gets a suggestion.
    const LiveLinkRead misspelt = read_text(cases[0].text);
    EXPECT_NE(formatted(misspelt.diagnostics).find("did you mean 'JawOpen'"), std::string::npos);
}

TEST(ArkitJsonTake, WeightsOutsideTheirRangeAreHeldWithOneWarning) {
    const LiveLinkRead read = read_text(
        R"({"exportFps": 60, "numFrames": 3, "facsNames": ["jawOpen"], "weightMat": [[1.5], [-0.25]]})");
    ASSERT_TRUE(read.table) << formatted(read.diagnostics);
    EXPECT_FLOAT_EQ(read.table->frames[0].shapes[shape("JawOpen")], 1.0f);
    EXPECT_FLOAT_EQ(read.table->frames[1].shapes[shape("JawOpen")], 0.0f);
    const std::string said = formatted(read.diagnostics);
    EXPECT_NE(said.find("1:76: warning: 2 weights outside 0..1 held at the nearer end"),
              std::string::npos)
        << said;
    EXPECT_NE(said.find("warning: \"numFrames\" is not the count of weightMat's rows found (2)"),
              std::string::npos)
        << said;
}

TEST(ArkitJsonTake, IsToldByItsFirstMembers) {
    EXPECT_TRUE(is_arkit_json_take("\xEF\xBB\xBF\n  {\"exportFps\": 60, \"facsNames\": []}"));
    EXPECT_TRUE(is_arkit_json_take("{\"format\" : \"mien-arkit 1\"}"));
    EXPECT_FALSE(is_arkit_json_take("{\"format\": \"gltf\"}"));
    EXPECT_FALSE(is_arkit_json_take("facsNames {happy} hello"));
    EXPECT_FALSE(is_arkit_json_take("[\"facsNames\"]"));
}

}  // namespace
}  // namespace mien

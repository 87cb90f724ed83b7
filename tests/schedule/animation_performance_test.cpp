#include "schedule/animation_performance.h"
#include "support/built_performance.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

LexiconEntry entry(std::string name, std::string code, int duration_ms, int onset, int offset,
                   std::vector<std::string> aliases = {}) {
    LexiconEntry e;
    e.name = std::move(name);
    e.aliases = std::move(aliases);
    e.aus = parse_facs_code(code).activations;
    e.duration = std::chrono::milliseconds{duration_ms};
    e.onset_percent = onset;
    e.offset_percent = offset;
    return e;
}

// A small dictionary with known numbers.
const Lexicon& test_lexicon() {
    static const Lexicon lexicon = [] {
        Lexicon l;
        // Names compare case-insensitively and without underscores, so "Smile" and
        // "HeadTurnRight" find these.
        EXPECT_TRUE(l.add(entry("smile", "6C+12D", 2000, 20, 80)));
        EXPECT_TRUE(l.add(entry("happy", "6+12", 1000, 25, 75)));
        EXPECT_TRUE(l.add(entry("head_turn_right", "52C", 1200, 25, 80, {"turn_right"})));
        return l;
    }();
    return lexicon;
}

AnimationFile read(std::string_view text) {
    AnimationRead r = read_animation(make_source("t.anim", std::string(text)));
    EXPECT_TRUE(r.animation) << format_diagnostics(r.diagnostics);
    return r.animation.value_or(AnimationFile{});
}

AnimationFile seed_file(const char* name) {
    std::string error;
    const SourceFilePtr file = read_source_file(std::string(MIEN_TEST_DIR) + "/anim/" + name,
                                                input_limits::kAnimation, error);
    EXPECT_TRUE(file) << error;
    AnimationRead r = read_animation(file);
    return r.animation.value_or(AnimationFile{});
}

TEST(AnimationPerformance, SeedTracksPlayInSequenceAndInParallel) {
    const AnimationDraft d =
        draft_from_animation(seed_file("seed_expression_tracks.anim"), test_lexicon());
    ASSERT_TRUE(d.diagnostics.empty()) << format_diagnostics(d.diagnostics);
    const auto& instances = d.draft.instances;
    ASSERT_EQ(instances.size(), 3u);
    // TRACK01: Smile for 100 % of 2000 ms at 56 %, then Happy.
    EXPECT_EQ(instances[0].name, "smile");
    EXPECT_NEAR(instances[0].envelope.start.count(), 0.0, 1e-12);
    EXPECT_NEAR(instances[0].envelope.apex_start.count(), 0.4, 1e-12);
    EXPECT_NEAR(instances[0].envelope.apex_end.count(), 1.6, 1e-12);
    EXPECT_NEAR(instances[0].envelope.end.count(), 2.0, 1e-12);
    EXPECT_FLOAT_EQ(instances[0].aus[1].left, 0.85f * 0.56f);  // 12D at INTENSITY 56
    EXPECT_EQ(instances[1].name, "happy");
    EXPECT_NEAR(instances[1].envelope.start.count(), 2.0, 1e-12);
    // TRACK02 runs at the same time from 0.
    EXPECT_EQ(instances[2].name, "head_turn_right");
    EXPECT_EQ(instances[2].region, FaceRegion::head);
    EXPECT_NEAR(instances[2].envelope.start.count(), 0.0, 1e-12);
    EXPECT_NEAR(instances[2].envelope.end.count(), 1.2, 1e-12);
    // Every item points back at its EXP line.
    EXPECT_EQ(instances[2].file->line_column(instances[2].source.begin).line, 13);
}

TEST(AnimationPerformance, TheSeedsNamesResolveInMiensDictionary) {
    const LexiconLoad load = load_lexicon_directory(std::string(MIEN_SOURCE_DIR) + "/lexicon");
    for (const char* name : {"Smile", "Happy", "HeadTurnRight", "Scared", "smile", "HAPPY"}) {
        EXPECT_NE(load.lexicon.find(name), nullptr) << name;
    }
    const AnimationDraft d =
        draft_from_animation(seed_file("seed_expression_tracks.anim"), load.lexicon);
    EXPECT_TRUE(d.diagnostics.empty()) << format_diagnostics(d.diagnostics);
    EXPECT_EQ(d.draft.instances.size(), 3u);
}

TEST(AnimationPerformance, LengthAndIntensityArePercentages) {
    const AnimationDraft d = draft_from_animation(
        read("{ FEM Animation File TRACK01 { EXP happy INTENSITY 50 LENGTH 250 } }"),
        test_lexicon());
    ASSERT_EQ(d.draft.instances.size(), 1u);
    const Envelope& e = d.draft.instances[0].envelope;
    EXPECT_NEAR(e.end.count(), 2.5, 1e-12);           // 250 % of 1000 ms
    EXPECT_NEAR(e.apex_start.count(), 0.625, 1e-12);  // ONSET 25 % of the stretched length
    EXPECT_FLOAT_EQ(d.draft.instances[0].aus[0].left, 0.5f);
}

TEST(AnimationPerformance, NeutralRestsAndFacsCodesAreAccepted) {
    const AnimationDraft d = draft_from_animation(
        read("{ FEM Animation File TRACK01 { EXP Neutral LENGTH 150 EXP 1+2+5B } }"),
        test_lexicon());
    ASSERT_TRUE(d.diagnostics.empty()) << format_diagnostics(d.diagnostics);
    ASSERT_EQ(d.draft.instances.size(), 1u);  // the rest is time, not an instance
    EXPECT_EQ(d.draft.instances[0].name, "1+2+5B");
    EXPECT_NEAR(d.draft.instances[0].envelope.start.count(), 1.5, 1e-12);
}

TEST(AnimationPerformance, UnknownNamesAreLocatedWithSuggestions) {
    const AnimationDraft d = draft_from_animation(
        read("{\nFEM Animation File\nTRACK01\n{\nEXP Smiel\nEXP 1+40\n}\n}"), test_lexicon());
    ASSERT_EQ(d.diagnostics.size(), 2u);
    EXPECT_EQ(format_diagnostic(d.diagnostics[0], {false, false}),
              "t.anim:5:5: error: unknown expression 'Smiel'\n  hint: did you mean 'smile'?\n");
    EXPECT_EQ(d.diagnostics[1].file->line_column(d.diagnostics[1].span.begin).line, 6);
}

TEST(AnimationPerformance, SeedKeyFramesAreCurvesAtPercentagesOfTheDuration) {
    const AnimationDraft d =
        draft_from_animation(seed_file("seed_key_frames.anim"), test_lexicon());
    ASSERT_EQ(d.draft.curves.size(), 2u);
    const AuCurve& au7 = d.draft.curves[0];
    EXPECT_EQ(au7.au, 7);
    ASSERT_EQ(au7.curve.times().size(), 4u);
    EXPECT_NEAR(au7.curve.times()[1], 0.805, 1e-12);                       // FRAME23 of 3500 ms
    EXPECT_NEAR(au7.curve.times()[3], 2.8, 1e-12);                         // FRAME80
    EXPECT_NEAR(au7.curve((0.805 + 1.68) / 2), (0.43 + 0.70) / 2, 1e-12);  // Linear
    EXPECT_NEAR(au7.release_start.count(), 3.5, 1e-12);
    const Performance p = test::built(d.draft);
    ChannelFrames frames;
    p.sample_channels(p.duration(), {}, frames);
    EXPECT_TRUE(frames[0].is_neutral());
}

TEST(AnimationPerformance, KeyFramesEndingAboveZeroReleaseToNeutral) {
    const AnimationDraft d = draft_from_animation(
        read("{ FEM Animation File DURATION 1000 INTERPOLATION_METHOD MonotoneCubic "
             "FRAME00 { AU12 0 } FRAME100 { AU12 80 } }"),
        test_lexicon());
    const Performance p = test::built(d.draft);
    ChannelFrames frames;
    p.sample_channels(Seconds{1.0}, {}, frames);
    EXPECT_NEAR(frames[0].get(12, Side::left), 0.8, 1e-6);
    p.sample_channels(Seconds{1.2}, {}, frames);
    EXPECT_NEAR(frames[0].get(12, Side::left), 0.4, 1e-6);  // halfway through the release
    p.sample_channels(p.duration(), {}, frames);
    EXPECT_TRUE(frames[0].is_neutral());
}

// LENGTH is a percentage of the expression's duration, so a large one makes a performance of
// years: idle blinks scheduled to its end took gigabytes. Past 24 hours it is an error at the
// item that goes past.
TEST(AnimationPerformance, APerformanceLongerThanADayIsALocatedError) {
    for (const char* length : {"1000000000", "4294967296", "100000000000000000000"}) {
        const std::string text = std::string("{\nFEM Animation File\nTRACK01\n{\nEXP Smile\n") +
                                 "LENGTH 100\nEXP Happy\nLENGTH " + length + "\n}\n}";
        const AnimationDraft d = draft_from_animation(read(text), test_lexicon());
        ASSERT_TRUE(d.diagnostics.empty()) << format_diagnostics(d.diagnostics);
        const std::optional<Diagnostic> error = performance_length_error(d.draft);
        ASSERT_TRUE(error) << length;
        EXPECT_EQ(error->start(), (LineColumn{7, 5})) << length;  // EXP Happy
        EXPECT_NE(error->message.find(" hours, more than the 24 hours mien makes"),
                  std::string::npos)
            << error->message;
    }
    const AnimationDraft fine = draft_from_animation(
        read("{\nFEM Animation File\nTRACK01\n{\nEXP Smile\nLENGTH 4000000\n}\n}"), test_lexicon());
    EXPECT_FALSE(performance_length_error(fine.draft));  // 80,000 s: less than a day
}

// A draft nobody checked still costs no more than a day: idle life and the time index stop at
// the limit.
TEST(AnimationPerformance, AnUncheckedLongDraftIsBoundedByADayAndRefused) {
    AnimationDraft d = draft_from_animation(
        read("{\nFEM Animation File\nTRACK01\n{\nEXP Smile\nLENGTH 100000000000000000000\n}\n}"),
        test_lexicon());
    IdleOptions idle;
    idle.enabled = true;
    add_idle_life(d.draft, idle);
    EXPECT_EQ(*d.draft.end, kLongestPerformance);
    EXPECT_LT(d.draft.instances.size(), 100000u);
    const PerformanceBuild built = Performance::build(std::move(d.draft));
    EXPECT_FALSE(built.ok()) << "a draft past the longest performance is refused, not cut";
    ASSERT_FALSE(built.diagnostics.empty());
    EXPECT_NE(built.diagnostics[0].message.find("24"), std::string::npos)
        << format_diagnostics(built.diagnostics);
}

TEST(AnimationPerformance, PerformancesWriteAsTracksAndReadBack) {
    PerformanceDraft draft;
    ExpressionInstance a;
    a.name = "happy";
    a.intensity = 0.8;
    a.entry_duration = Seconds{1.0};
    a.envelope = {Seconds{0.5}, Seconds{0.8}, Seconds{1.4}, Seconds{1.7}};
    a.aus = {{6, 0.8f, 0.8f}, {12, 0.8f, 0.8f}};
    ExpressionInstance b = a;  // overlaps a: goes to a second track
    b.name = "head_turn_right";
    b.region = FaceRegion::head;
    b.intensity = 1.0;
    b.entry_duration = Seconds{1.2};
    b.envelope = {Seconds{1.0}, Seconds{1.3}, Seconds{1.96}, Seconds{2.2}};
    ExpressionInstance c = a;  // after a: same track, after a Neutral gap
    c.envelope = a.envelope.shifted(Seconds{2.0});
    draft.instances = {a, b, c};
    const Performance p = test::built(draft);
    const AnimationFile file = animation_from_performance(p, test_lexicon());
    ASSERT_EQ(file.tracks.size(), 2u);
    ASSERT_EQ(file.tracks[0].items.size(), 4u);
    EXPECT_EQ(file.tracks[0].items[0], (TrackItem{"Neutral", 100, 50, {}}));
    EXPECT_EQ(file.tracks[0].items[1], (TrackItem{"happy", 80, 120, {}}));
    EXPECT_EQ(file.tracks[0].items[2], (TrackItem{"Neutral", 100, 80, {}}));

    // Read back: the same instances at the same times.
    const AnimationFile again = read(animation_text(file));
    EXPECT_EQ(again, file);
    const AnimationDraft back = draft_from_animation(again, test_lexicon());
    ASSERT_TRUE(back.diagnostics.empty()) << format_diagnostics(back.diagnostics);
    ASSERT_EQ(back.draft.instances.size(), 3u);
    const Performance q = test::built(back.draft);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(q.instances()[i].envelope.start.count(),
                    p.instances()[i].envelope.start.count(), 1e-6);
        EXPECT_NEAR(q.instances()[i].envelope.end.count(), p.instances()[i].envelope.end.count(),
                    1e-6);
        EXPECT_EQ(q.instances()[i].name, p.instances()[i].name);
        EXPECT_NEAR(q.instances()[i].intensity, p.instances()[i].intensity, 1e-9);
    }
}

}  // namespace
}  // namespace mien

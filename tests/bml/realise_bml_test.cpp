#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "bml/realise_bml.h"
#include "schedule/script_performance.h"
#include "script/check_script.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

const std::string kShared = MIEN_SHARED_DIR "/data/bml/";

const Lexicon& dictionary() {
    static const LexiconLoad load = load_lexicon_directory(MIEN_SOURCE_DIR "/lexicon");
    return load.lexicon;
}

// A BML text realised, its script checked and performed with the rate model: what each
// behaviour became and when it plays.
struct Realised {
    BmlRealisation bml;
    CheckedScript checked;
    PerformanceDraft draft;
    std::vector<Diagnostic> script_diagnostics;  // located in the BML

    // The checked emblems that behaviour `id` became, in order.
    std::vector<const ResolvedEmblem*> emblems(const std::string& id) const {
        std::vector<const ResolvedEmblem*> found;
        for (const ResolvedEmblem& e : checked.emblems) {
            const BmlOrigin* origin = bml.origin_of(e.span);
            if (origin && origin->id == id)
                found.push_back(&e);
        }
        return found;
    }
    const ResolvedEmblem& emblem(const std::string& id) const {
        const auto found = emblems(id);
        EXPECT_EQ(found.size(), 1u) << id << " in\n" << bml.script_file->text();
        static const ResolvedEmblem none;
        return found.empty() ? none : *found.front();
    }
    std::string head(const ResolvedEmblem& e) const {
        return std::string(bml.script_file->text().substr(e.head_span.begin, e.head_span.size()));
    }
    // The word a beat is (or "" for a pause, a paragraph or the end).
    std::string word_at(std::size_t beat) const {
        if (beat >= checked.beats.size() || checked.beats[beat].kind != BeatKind::word)
            return {};
        return std::string(
            bml.parse.script.text(bml.parse.script.words[checked.beats[beat].index]));
    }
    std::string anchor_word(const std::string& id) const { return word_at(emblem(id).anchor); }
    // The last word a span encloses.
    std::string last_word(const std::string& id) const { return word_at(emblem(id).end_beat - 1); }
    // The scheduled instance of the emblem (its start, its words in the timeline).
    const ExpressionInstance* instance(const ResolvedEmblem& e) const {
        for (const ExpressionInstance& i : draft.instances) {
            if (i.source == e.span)
                return &i;
        }
        return nullptr;
    }
    int count(Severity severity) const { return count_severity(bml.diagnostics, severity); }
    const Diagnostic* warning_containing(const std::string& text) const {
        for (const Diagnostic& d : bml.diagnostics) {
            if (d.message.find(text) != std::string::npos)
                return &d;
        }
        return nullptr;
    }
};

Realised realise(const SourceFilePtr& file, const BmlOptions& bml_options = {}) {
    Realised r;
    r.bml = realise_bml(file, dictionary(), bml_options);
    r.checked = check_script(r.bml.parse.script, dictionary());
    r.script_diagnostics = r.bml.located_in_bml(script_diagnostics(r.bml.parse, r.checked));
    ScriptPerformanceOptions options;
    options.idle.enabled = false;
    r.draft = draft_from_script(r.checked, script_timeline(r.checked, options), options);
    return r;
}

Realised realise_text(const std::string& text, const BmlOptions& options = {}) {
    return realise(make_source("inline.xml", text), options);
}

std::optional<Realised> realise_shared(const std::string& name) {
    std::string error;
    const SourceFilePtr file = read_source_file(kShared + name, input_limits::kBml, error);
    if (!file)
        return std::nullopt;
    return realise(file);
}

#define SHARED_OR_SKIP(var, name)                                    \
    const std::optional<Realised> var##_read = realise_shared(name); \
    if (!var##_read)                                                 \
        GTEST_SKIP() << "../shared/data/bml/" << name << " absent";  \
    const Realised& var = *var##_read

LineColumn at(const Realised& r, const Diagnostic& d) {
    return r.bml.bml_file->line_column(d.span.begin);
}

// The start a point emblem is scheduled at, against the start of its word: the scheduler's
// anticipation less the emblem's offset apart, within a frame at 30 fps.
void expect_starts_on_its_word(const Realised& r, const ResolvedEmblem& e) {
    const ExpressionInstance* i = r.instance(e);
    ASSERT_NE(i, nullptr);
    ASSERT_LT(i->first_word, r.draft.timeline.words.size());
    // The timed word is the script's word without its punctuation ("Hello" of "Hello,").
    const std::string& timed = r.draft.timeline.words[i->first_word].text;
    EXPECT_FALSE(timed.empty());
    EXPECT_EQ(r.word_at(e.anchor).rfind(timed, 0), 0u) << timed << " / " << r.word_at(e.anchor);
    const double word_start = r.draft.timeline.words[i->first_word].start.count();
    const double expected = word_start - ScheduleOptions{}.anticipation.count() +
                            std::chrono::duration<double>(e.shift).count();
    const double start =
        e.shape == EmblemShape::span ? i->envelope.apex_start.count() : i->envelope.start.count();
    EXPECT_NEAR(start, expected, 1.0 / 30.0);
}

// ---- the files in ../shared/data/bml -----------------------------------------------------------

TEST(RealiseBmlShared, AsapSummerSchoolLandsEverySyncReferenceOnItsWord) {
    SHARED_OR_SKIP(r, "asap_bmlscripts__bml1.xml");
    EXPECT_EQ(r.count(Severity::error), 0);
    EXPECT_TRUE(r.checked.ok()) << format_diagnostics(r.script_diagnostics);
    EXPECT_EQ(count_severity(r.script_diagnostics, Severity::warning), 0)
        << format_diagnostics(r.script_diagnostics) << r.bml.script_file->text();

    // ext:faceFacs au=1 amount=0.8 from s1:starstart to s1:starend: AU1 at 80 % over the word.
    const ResolvedEmblem& f1 = r.emblem("f1");
    EXPECT_EQ(r.head(f1), "1@80");
    EXPECT_EQ(f1.shape, EmblemShape::span);
    EXPECT_EQ(r.anchor_word("f1"), "state-of-the-art");
    EXPECT_EQ(r.last_word("f1"), "state-of-the-art");
    expect_starts_on_its_word(r, f1);
    EXPECT_EQ(r.anchor_word("f2"), "this");
    EXPECT_EQ(r.last_word("f2"), "school");
    EXPECT_EQ(r.anchor_word("f4"), "novel");

    // head NOD from starstart-0.5 to starstart+0.25 at amount 0.05: a point of 750 ms.
    const ResolvedEmblem& h3 = r.emblem("h3");
    EXPECT_EQ(h3.entry ? h3.entry->name : "", "nod");
    EXPECT_EQ(h3.shape, EmblemShape::point);
    EXPECT_EQ(h3.shift, std::chrono::milliseconds(-500));
    EXPECT_EQ(h3.duration, std::chrono::milliseconds(750));
    // AsapRealizer's amount is the nod's angle in radians: 0.05 rad is 2.86 degrees, AU54 at
    // 2.86 / 20 (the rig's head pitch at 100 %), the nod entry (AU54 at 30 %) at 47.7 %.
    constexpr double kDegrees = 180.0 / 3.14159265358979323846;
    EXPECT_NEAR(h3.intensity, 0.477, 1e-9);  // written to a tenth of a percent
    EXPECT_NEAR(0.05 * kDegrees / 20.0 / 0.30, 0.477, 5e-4);
    EXPECT_EQ(r.anchor_word("h3"), "state-of-the-art");
    expect_starts_on_its_word(r, h3);

    // head TILT from and1start-0.25 to and1end+0.25: a span over "and", whose rise starts 250 ms
    // before the word (a span's opening places its apex, the rise later).
    const ResolvedEmblem& h1 = r.emblem("h1");
    EXPECT_EQ(h1.entry ? h1.entry->name : "", "tilt_left");
    EXPECT_EQ(h1.shape, EmblemShape::span);
    ASSERT_NE(h1.entry, nullptr);
    EXPECT_EQ(h1.shift, std::chrono::milliseconds(-250) + h1.entry->onset_time());
    // amount 0.1 rad: 5.73 degrees of tilt, AU55 at 5.73 / 20, the entry (AU55 at 30 %) at 95.5 %.
    EXPECT_NEAR(h1.intensity, 0.955, 1e-9);
    const ExpressionInstance* tilt = r.instance(h1);
    ASSERT_NE(tilt, nullptr);
    ASSERT_LT(tilt->first_word, r.draft.timeline.words.size());
    EXPECT_NEAR(tilt->envelope.start.count(),
                r.draft.timeline.words[tilt->first_word].start.count() - 0.25 -
                    ScheduleOptions{}.anticipation.count(),
                1.0 / 30.0);
    EXPECT_EQ(h1.close_shift, std::chrono::milliseconds(250));
    EXPECT_EQ(r.anchor_word("h1"), "and");
    EXPECT_EQ(r.last_word("h1"), "and");
    EXPECT_EQ(r.anchor_word("h2"), "and");

    // gaze RIGHT 30 degrees, eyes only, ready (turned) at s1:start, held until the next gaze.
    const ResolvedEmblem& gaze1 = r.emblem("gaze1");
    EXPECT_EQ(r.head(gaze1), "62@100");
    EXPECT_EQ(gaze1.shift, std::chrono::milliseconds(0));
    expect_starts_on_its_word(r, gaze1);
    // It starts to turn before "If": the speech waits 400 ms for it (its rise and the
    // anticipation), so that it is not cut at the performance's start.
    ASSERT_NE(r.instance(gaze1), nullptr);
    EXPECT_GT(r.instance(gaze1)->envelope.start.count(), 0.0);
    EXPECT_NEAR(r.draft.timeline.words[0].start.count(), 0.4, 1e-9);
    EXPECT_EQ(r.anchor_word("gaze1"), "If");
    EXPECT_EQ(gaze1.shape, EmblemShape::span);
    EXPECT_EQ(r.word_at(gaze1.end_beat), "We");
    EXPECT_EQ(r.anchor_word("g2"), "We");
    EXPECT_EQ(r.anchor_word("g3"), "The");
    expect_starts_on_its_word(r, r.emblem("g2"));

    // The gestures are one warning at the first, naming the others.
    const Diagnostic* gestures = r.warning_containing("<gesture>");
    ASSERT_NE(gestures, nullptr);
    EXPECT_EQ(gestures->severity, Severity::warning);
    EXPECT_EQ(at(r, *gestures), (LineColumn{21, 2}));
    EXPECT_NE(gestures->message.find("nor the 7 more, at lines 22, 23, 24, 25, 26, 27, 28)"),
              std::string::npos)
        << gestures->message;
    EXPECT_EQ(r.count(Severity::warning), 1) << format_diagnostics(r.bml.diagnostics);
}

TEST(RealiseBmlShared, GretaWelcomePlacesAbsoluteTimesFromTheFirstWord) {
    SHARED_OR_SKIP(r, "BML-1-Welcome_490.xml");
    EXPECT_EQ(r.count(Severity::error), 0);
    EXPECT_TRUE(r.checked.ok()) << format_diagnostics(r.script_diagnostics);
    EXPECT_EQ(r.checked.settings.voice ? r.checked.settings.voice->value : "", "en");
    ASSERT_GE(r.bml.parse.script.words.size(), 15u);
    EXPECT_EQ(r.bml.parse.script.text(r.bml.parse.script.words[0]), "Hello,");

    // <face start=-0.6 end=2.125146><lexeme lexeme="joy"/>: happy (joy is its alias) from 600 ms
    // before the first word, for 2725 ms.
    const auto faces = r.emblems("b1_1");
    ASSERT_EQ(faces.size(), 1u);
    EXPECT_EQ(faces[0]->entry ? faces[0]->entry->name : "", "happy");
    EXPECT_EQ(faces[0]->shift, std::chrono::milliseconds(-600));
    EXPECT_EQ(faces[0]->duration, std::chrono::milliseconds(2725));
    EXPECT_EQ(r.word_at(faces[0]->anchor), "Hello,");

    // The head's directional lexeme Down_Aside_Right: down and tilted to the right.
    const auto heads = r.emblems("pa2_0");
    ASSERT_EQ(heads.size(), 1u);
    EXPECT_EQ(r.head(*heads[0]), "54@30+56@30");
    EXPECT_EQ(heads[0]->shift, std::chrono::milliseconds(-564));
    EXPECT_EQ(heads[0]->duration, std::chrono::milliseconds(2247));

    // "Hstar", Greta's face signal of a high pitch accent, raises the brows (an alias of
    // question_brows) from -0.6 to 1.68 s.
    const auto hstar = r.emblems("pa2_1");
    ASSERT_EQ(hstar.size(), 1u);
    EXPECT_EQ(hstar[0]->entry ? hstar[0]->entry->name : "", "question_brows");
    EXPECT_EQ(hstar[0]->shift, std::chrono::milliseconds(-600));
    EXPECT_EQ(hstar[0]->duration, std::chrono::milliseconds(2283));
    EXPECT_EQ(r.warning_containing("Hstar"), nullptr);

    // The second head (its id b1_0 is the gesture's too): from -0.25 to 0.5 s.
    ASSERT_GE(r.bml.origins.size(), 1u);
    const auto second_head = std::find_if(r.checked.emblems.begin(), r.checked.emblems.end(),
                                          [&](const ResolvedEmblem& e) {
                                              const BmlOrigin* o = r.bml.origin_of(e.span);
                                              return o && o->element == "head" && o->id == "b1_0";
                                          });
    ASSERT_NE(second_head, r.checked.emblems.end());
    EXPECT_EQ(second_head->shift, std::chrono::milliseconds(-250));
    EXPECT_EQ(second_head->duration, std::chrono::milliseconds(750));

    // Every behaviour starts before "Hello,": the speech waits for the earliest to rise whole,
    // and each starts on its time from the first word, within a frame.
    ASSERT_FALSE(r.draft.timeline.words.empty());
    EXPECT_NEAR(r.draft.timeline.words[0].start.count(), 0.8, 1e-9);
    for (const ResolvedEmblem& e : r.checked.emblems) {
        EXPECT_EQ(r.word_at(e.anchor), "Hello,");
        expect_starts_on_its_word(r, e);
        const ExpressionInstance* i = r.instance(e);
        ASSERT_NE(i, nullptr);
        EXPECT_GT(i->envelope.start.count(), 0.0) << i->name;
    }
    EXPECT_EQ(r.checked.emblems.size(), 4u);
    EXPECT_NE(r.warning_containing("<gesture>"), nullptr);
    EXPECT_NE(r.warning_containing("<pitchaccent>"), nullptr);
    EXPECT_NE(r.warning_containing("<boundary>"), nullptr);
}

TEST(RealiseBmlShared, MeaningMinerGazeShiftTurnsEyesAndHeadDown) {
    SHARED_OR_SKIP(r, "MeaningMiner_BML_Example.xml");
    EXPECT_EQ(r.count(Severity::error), 0);
    EXPECT_TRUE(r.checked.ok()) << format_diagnostics(r.script_diagnostics);
    EXPECT_EQ(r.bml.parse.script.words.size(), 16u);  // "That" ... "organized" "."
    // DOWN 30 degrees with modality TORSO: the eyes take 15 (60 % of their 25), the head 15
    // (75 % of its 20), from 1 s after the first word for 9 s. Without the words' times a point
    // (performed, a span over "That": BmlVerbs.MeaningMinersHeldGazeRisesInItsOwnTimeAndHolds).
    EXPECT_TRUE(r.bml.wants_beat_times);
    const ResolvedEmblem& gaze = r.emblem("gaze1");
    EXPECT_EQ(r.head(gaze), "64@60+54@75");
    EXPECT_EQ(gaze.shift, std::chrono::milliseconds(1000));
    EXPECT_EQ(gaze.duration, std::chrono::milliseconds(9000));
    EXPECT_EQ(r.anchor_word("gaze1"), "That");
    expect_starts_on_its_word(r, gaze);
    EXPECT_NE(r.warning_containing("<fml>"), nullptr);
}

TEST(RealiseBmlShared, AsapEmittersBecomeIdleLife) {
    SHARED_OR_SKIP(r, "asap_bmlscripts__blink_and_breathe.xml");
    EXPECT_EQ(r.count(Severity::error), 0);
    EXPECT_EQ(r.count(Severity::warning), 0);
    EXPECT_EQ(r.count(Severity::note), 2);
    EXPECT_TRUE(r.checked.ok());
    ASSERT_TRUE(r.checked.settings.idle);
    EXPECT_TRUE(r.checked.settings.idle->value);
}

TEST(RealiseBmlShared, AsapInterruptIsAWarning) {
    SHARED_OR_SKIP(r, "asap_bmlscripts__bml2.xml");
    EXPECT_EQ(r.count(Severity::error), 0);
    const Diagnostic* interrupt = r.warning_containing("interrupt is not realised");
    ASSERT_NE(interrupt, nullptr);
    EXPECT_EQ(at(r, *interrupt), (LineColumn{1, 112}));
    EXPECT_TRUE(r.checked.emblems.empty());
}

TEST(RealiseBmlShared, AsapNodWithoutSpeechPlaysOnAPauseOfItsLength) {
    SHARED_OR_SKIP(r, "asap_bmlscripts__bml3.xml");
    EXPECT_EQ(r.count(Severity::error) + r.count(Severity::warning), 0);
    // amount 0.2 rad (11.5 degrees) is past the nod entry's own reach (AU54 at 30 %: 6 degrees):
    // its AU as a FACS code at the intensity that turns that far, for the nod's own 600 ms.
    const ResolvedEmblem& nod = r.emblem("h1");
    EXPECT_EQ(r.head(nod), "54@57.3");
    EXPECT_EQ(nod.duration, std::chrono::milliseconds(600));
    ASSERT_LT(nod.anchor, r.checked.beats.size());
    EXPECT_EQ(r.checked.beats[nod.anchor].kind, BeatKind::pause);
    EXPECT_EQ(r.checked.pauses[r.checked.beats[nod.anchor].index].length,
              std::chrono::milliseconds(600))
        << r.bml.script_file->text();
}

// Every file in the folder realises without an error, and its script checks clean.
TEST(RealiseBmlShared, EveryFileRealisesAndChecks) {
    if (!fs::is_directory(kShared))
        GTEST_SKIP() << "../shared/data/bml absent";
    int files = 0;
    for (const auto& entry : fs::directory_iterator(kShared)) {
        const auto r = realise_shared(entry.path().filename().string());
        ASSERT_TRUE(r) << entry.path();
        EXPECT_EQ(r->count(Severity::error), 0) << entry.path();
        EXPECT_TRUE(r->checked.ok()) << entry.path() << format_diagnostics(r->script_diagnostics);
        ++files;
    }
    EXPECT_GE(files, 6);
}

// ---- dialects and features, inline ------------------------------------------------------------

TEST(RealiseBml, SmartBodyActWrapperAndFacsFace) {
    const Realised r = realise_text(
        "<act><participant id=\"brad\"/><bml>\n"
        "<speech id=\"sp1\" type=\"application/ssml+xml\">Hello <mark name=\"T1\"/>there "
        "<break time=\"300ms\"/> friend</speech>\n"
        "<face id=\"f\" type=\"facs\" au=\"12\" amount=\"0.5\" side=\"LEFT\" start=\"sp1:T1\"/>\n"
        "<sbm:event xmlns:sbm=\"urn:sbm\" stroke=\"sp1:T1\"/>\n"
        "</bml></act>");
    EXPECT_EQ(r.count(Severity::error), 0);
    EXPECT_EQ(r.head(r.emblem("f")), "L12@50");
    EXPECT_EQ(r.anchor_word("f"), "there");
    EXPECT_EQ(r.checked.pauses.size(), 1u);
    EXPECT_EQ(r.checked.pauses[0].length, std::chrono::milliseconds(300));
    const Diagnostic* event = r.warning_containing("<sbm:event>");
    ASSERT_NE(event, nullptr);
    EXPECT_EQ(at(r, *event), (LineColumn{4, 2}));
}

TEST(RealiseBml, FaceLexemesByBmlNameAliasAndMeaning) {
    const Realised r = realise_text(
        "<bml id=\"b\"><speech id=\"s\"><text>one <sync id=\"a\"/>two three</text></speech>"
        "<faceLexeme id=\"x\" lexeme=\"RAISE_LEFT_BROW\" start=\"s:a\" end=\"s:end\"/>"
        "<faceLexeme id=\"y\" lexeme=\"Eyebrows_Frown\" amount=\"0.5\" start=\"s:a+0.2\"/>"
        "<faceLexeme id=\"z\" lexeme=\"sulking\" start=\"x:end\"/>"
        "<faceLexeme id=\"q\" lexeme=\"smiel\"/></bml>");
    EXPECT_EQ(r.emblem("x").entry->name, "raise_left_brow");
    EXPECT_EQ(r.last_word("x"), "three");
    EXPECT_EQ(r.emblem("y").entry->name, "frown");
    EXPECT_NEAR(r.emblem("y").intensity, 0.5, 1e-9);
    EXPECT_EQ(r.emblem("y").shift, std::chrono::milliseconds(200));
    EXPECT_EQ(r.emblem("z").entry->name, "pout");  // its meaning: "sulking or mock displeasure"
    EXPECT_NE(r.warning_containing("'pout'"), nullptr);
    const Diagnostic* unknown = r.warning_containing("unknown lexeme 'smiel'");
    ASSERT_NE(unknown, nullptr);
    EXPECT_NE(unknown->hint.find("smile"), std::string::npos);
    EXPECT_TRUE(r.emblems("q").empty());
}

// <constraint>: <synchronize> aligns the named sync points with its ref (or with the first point
// that cannot move); <before> and <after> move a behaviour that breaks them; what cannot be
// satisfied, or told before timing, is a warning at the <sync ref>.
TEST(RealiseBml, ConstraintsAlignAndOrderTheBehaviours) {
    const Realised r = realise_text(
        "<bml id=\"b\">\n"
        "<speech id=\"s1\"><text>Hello <sync id=\"a\"/>there my <sync id=\"b\"/>dear friend "
        "<sync id=\"c\"/>today.</text></speech>\n"
        "<head id=\"h1\" lexeme=\"NOD\" start=\"s1:start\"/>\n"
        "<faceLexeme id=\"f1\" lexeme=\"smile\" start=\"s1:start\" end=\"s1:start+1\"/>\n"
        "<gaze id=\"g1\" offsetDirection=\"LEFT\" offsetAngle=\"20\" start=\"1\" end=\"1.5\"/>\n"
        "<faceLexeme id=\"f2\" lexeme=\"frown\" start=\"s1:c\" end=\"s1:c+0.5\"/>\n"
        "<faceLexeme id=\"f3\" lexeme=\"blink\" start=\"s1:a+0.1\"/>\n"
        "<constraint id=\"c1\">\n"
        "  <synchronize ref=\"s1:b\"><sync ref=\"h1:stroke\"/></synchronize>\n"
        "  <synchronize><sync ref=\"f1:start\"/><sync ref=\"s1:a-0.2\"/></synchronize>\n"
        "  <before ref=\"s1:a\"><sync ref=\"g1:end\"/></before>\n"
        "  <after ref=\"s1:c\"><sync ref=\"s1:b\"/></after>\n"
        "  <before ref=\"s1:b\"><sync ref=\"f2:start\"/></before>\n"
        "  <after ref=\"s1:a\"><sync ref=\"f3:start\"/></after>\n"
        "</constraint>\n"
        "</bml>\n");
    EXPECT_EQ(r.count(Severity::error), 0);
    EXPECT_TRUE(r.checked.ok()) << format_diagnostics(r.script_diagnostics);

    // The nod's stroke (its apex) on "dear": it starts its rise before the word.
    const ResolvedEmblem& h1 = r.emblem("h1");
    EXPECT_EQ(r.anchor_word("h1"), "dear");
    const LexiconEntry* nod = dictionary().find_name("nod");
    ASSERT_NE(nod, nullptr);
    EXPECT_EQ(h1.shift, -std::chrono::duration_cast<std::chrono::milliseconds>(nod->onset_time()));
    // The smile keeps its second and moves to 200 ms before "there", the moment it is held to.
    const ResolvedEmblem& f1 = r.emblem("f1");
    EXPECT_EQ(r.anchor_word("f1"), "there");
    EXPECT_EQ(f1.shift, std::chrono::milliseconds(-200));
    EXPECT_EQ(f1.duration, std::chrono::milliseconds(1000));
    expect_starts_on_its_word(r, f1);
    // The frown would start after "dear": it moves back to start there, keeping its 500 ms.
    const ResolvedEmblem& f2 = r.emblem("f2");
    EXPECT_EQ(r.anchor_word("f2"), "dear");
    EXPECT_EQ(f2.shift, std::chrono::milliseconds(0));
    EXPECT_EQ(f2.duration, std::chrono::milliseconds(500));
    expect_starts_on_its_word(r, f2);
    // The blink already comes after s1:a: it stays.
    EXPECT_EQ(r.anchor_word("f3"), "there");
    EXPECT_EQ(r.emblem("f3").shift, std::chrono::milliseconds(100));

    // g1 ends 1.5 s after "Hello": before "there" or not depends on the words' times, which
    // decide it when the file is performed (a note here; BeforeAndAfterAreDecidedByTheWordsTimes).
    const Diagnostic* unknown = r.warning_containing("whether 'g1:end' comes before 's1:a'");
    ASSERT_NE(unknown, nullptr);
    EXPECT_EQ(unknown->severity, Severity::note);
    EXPECT_TRUE(r.bml.wants_beat_times);
    EXPECT_EQ(at(r, *unknown), (LineColumn{11, 33}));
    EXPECT_EQ(r.emblem("g1").shift, std::chrono::milliseconds(1000));
    // Two sync points of the speech cannot be reordered.
    const Diagnostic* fixed = r.warning_containing("'s1:b' cannot be after 's1:c'");
    ASSERT_NE(fixed, nullptr);
    EXPECT_EQ(at(r, *fixed), (LineColumn{12, 32}));
    EXPECT_EQ(r.warning_containing("<constraint>"), nullptr);
    EXPECT_EQ(r.count(Severity::warning), 1) << format_diagnostics(r.bml.diagnostics);
}

// An order that depends on how long the words take is only noted without their times; with the
// times of a first realisation's beats it is decided, and a behaviour that breaks it moves to
// the moment it is held to, exactly.
TEST(RealiseBml, BeforeAndAfterAreDecidedByTheWordsTimes) {
    const std::string text =
        "<bml id=\"b\">\n"
        "<speech id=\"s1\"><text>Hello <sync id=\"a\"/>there my <sync id=\"b\"/>dear "
        "friend.</text></speech>\n"
        "<gaze id=\"g1\" offsetDirection=\"LEFT\" offsetAngle=\"20\" start=\"1\" end=\"1.5\"/>\n"
        "<faceLexeme id=\"f1\" lexeme=\"smile\" start=\"1\" end=\"1.4\"/>\n"
        "<faceLexeme id=\"f2\" lexeme=\"frown\" start=\"s1:b-0.6\" end=\"s1:b-0.2\"/>\n"
        "<constraint>\n"
        "  <before ref=\"s1:a\"><sync ref=\"g1:end\"/></before>\n"
        "  <after ref=\"s1:a\"><sync ref=\"f1:start\"/></after>\n"
        "  <after ref=\"s1:a+0.4\"><sync ref=\"f2:start\"/></after>\n"
        "</constraint>\n"
        "</bml>\n";
    const Realised untimed = realise_text(text);
    EXPECT_TRUE(untimed.bml.wants_beat_times);
    EXPECT_EQ(untimed.count(Severity::warning), 0) << format_diagnostics(untimed.bml.diagnostics);
    EXPECT_EQ(untimed.count(Severity::note), 3) << format_diagnostics(untimed.bml.diagnostics);
    EXPECT_NE(untimed.warning_containing("whether 'g1:end' comes before 's1:a' depends on how "
                                         "long the words between them take"),
              nullptr);
    EXPECT_EQ(untimed.emblem("g1").shift, std::chrono::milliseconds(1000));  // as written
    ASSERT_EQ(untimed.bml.beats.size(), 5u);

    // Hello 0-0.4, there 0.4-0.7, my 0.7-0.9, dear 0.9-1.2, friend. 1.2-1.6 (seconds).
    BmlOptions options;
    options.beat_times = {{0.0, 0.4}, {0.4, 0.7}, {0.7, 0.9}, {0.9, 1.2}, {1.2, 1.6}};
    const Realised r = realise_text(text, options);
    EXPECT_FALSE(r.bml.wants_beat_times);
    EXPECT_EQ(r.count(Severity::warning), 0) << format_diagnostics(r.bml.diagnostics);
    EXPECT_EQ(r.count(Severity::note), 0) << format_diagnostics(r.bml.diagnostics);
    EXPECT_TRUE(r.checked.ok()) << format_diagnostics(r.script_diagnostics);
    // g1 would end 1.5 s after "Hello" began, after "there" (0.4 s): it moves back whole to end
    // as "there" starts, keeping its 500 ms.
    const ResolvedEmblem& g1 = r.emblem("g1");
    EXPECT_EQ(r.anchor_word("g1"), "there");
    EXPECT_EQ(g1.shift, std::chrono::milliseconds(-500));
    EXPECT_EQ(g1.duration, std::chrono::milliseconds(500));
    // f1 starts at 1.0 s, after "there" (0.4 s): already satisfied, it stays as written.
    EXPECT_EQ(r.anchor_word("f1"), "Hello");
    EXPECT_EQ(r.emblem("f1").shift, std::chrono::milliseconds(1000));
    // f2 would start at 0.3 s, before s1:a+0.4 (0.8 s): it moves forward to that moment.
    const ResolvedEmblem& f2 = r.emblem("f2");
    EXPECT_EQ(r.anchor_word("f2"), "there");
    EXPECT_EQ(f2.shift, std::chrono::milliseconds(400));
    EXPECT_EQ(f2.duration, std::chrono::milliseconds(400));
}

// A behaviour held between two moments of one word: without the words' times a point (which
// would rise over ONSET % of its whole length); with them a span over that word that rises in
// its own time and holds until the behaviour's end. Head movements and blinks stay strokes.
TEST(RealiseBml, ABehaviourHeldWithinOneWordIsASpanOverIt) {
    const std::string text =
        "<bml id=\"b\"><speech id=\"s1\"><text>Hello <sync id=\"a\"/>there my dear.</text>"
        "</speech>\n"
        "<ext:faceFacs xmlns:ext=\"http://www.bml-initiative.org/bml/coreextensions-1.0\" "
        "id=\"f\" au=\"1\" amount=\"0.8\" start=\"s1:a\" end=\"s1:a+3\"/>\n"
        "<head id=\"h\" lexeme=\"NOD\" start=\"s1:a\" end=\"s1:a+3\"/>\n"
        "<faceLexeme id=\"k\" lexeme=\"smile\" start=\"s1:a\" end=\"s1:a+0.5\"/>\n"
        "</bml>\n";
    const Realised untimed = realise_text(text);
    EXPECT_TRUE(untimed.bml.wants_beat_times);
    EXPECT_EQ(untimed.emblem("f").shape, EmblemShape::point);
    EXPECT_EQ(untimed.emblem("f").duration, std::chrono::milliseconds(3000));

    BmlOptions options;
    options.beat_times = {{0.0, 0.4}, {0.4, 0.7}, {0.7, 0.9}, {0.9, 1.3}};
    const Realised r = realise_text(text, options);
    EXPECT_TRUE(r.checked.ok()) << format_diagnostics(r.script_diagnostics);
    const ResolvedEmblem& f = r.emblem("f");
    EXPECT_EQ(f.shape, EmblemShape::span);
    EXPECT_EQ(r.anchor_word("f"), "there");
    EXPECT_EQ(r.last_word("f"), "there");
    // The apex after a FACS code's rise (250 ms); held until 3 s after "there" began, which is
    // 2.7 s after it ends (the close counts from the end of the word it follows).
    EXPECT_EQ(f.shift, std::chrono::milliseconds(250));
    EXPECT_EQ(f.close_shift, std::chrono::milliseconds(2700));
    const ExpressionInstance* i = r.instance(f);
    ASSERT_NE(i, nullptr);
    // In the rate model's timeline, whatever its words' times: the hold ends 3 s after the
    // apex's word starts only when the times given are the timeline's; here it ends 2.7 s after
    // the word's own end.
    const TimedWord& there = r.draft.timeline.words[i->first_word];
    EXPECT_NEAR(i->envelope.apex_end.count(), there.end.count() + 2.7, 1e-6);
    // The nod stays a point of 3 s (a stroke is not held), and so does the smile held for less
    // than its entry plays by itself.
    EXPECT_EQ(r.emblem("h").shape, EmblemShape::point);
    EXPECT_EQ(r.emblem("k").shape, EmblemShape::point);
    EXPECT_EQ(r.emblem("k").duration, std::chrono::milliseconds(500));
}

// A BML rotation's amount is its angle in radians (AsapRealizer): past the head's reach it turns
// as far as it goes, with a warning at the amount; its strokes are the entry's AUs as codes.
TEST(RealiseBml, AHeadRotationsAmountIsItsAngle) {
    const Realised r = realise_text(
        "<bml id=\"b\"><speech id=\"s\"><text>No, never.</text></speech>\n"
        "<head id=\"h\" lexeme=\"SHAKE\" amount=\"1\" repetition=\"1\" start=\"s:start\"/>\n"
        "<head id=\"n\" lexeme=\"NOD\" amount=\"0.0524\" start=\"s:start\"/>\n"
        "</bml>\n");
    const Diagnostic* reach = r.warning_containing(
        "amount 1 is 57 degrees, past the head's reach (30 degrees): it turns as far as it goes");
    ASSERT_NE(reach, nullptr) << format_diagnostics(r.bml.diagnostics);
    EXPECT_EQ(at(r, *reach), (LineColumn{2, 37}));
    const auto strokes = r.emblems("h");
    ASSERT_EQ(strokes.size(), 2u);
    EXPECT_EQ(r.head(*strokes[0]), "51@100");  // the turn, then back
    EXPECT_EQ(r.head(*strokes[1]), "52@100");
    // 0.0524 rad is 3 degrees: half the nod entry's 6 (AU54 at 30 % of 20 degrees).
    EXPECT_NEAR(r.emblem("n").intensity, 0.5, 1e-3);
}

// mien has no scene: a gaze target is straight ahead, then the offset, with a warning at the
// target; the camera (the viewer) is what the face looks at anyway, silently.
TEST(RealiseBml, AGazeTargetIsADirectionWithAWarning) {
    const Realised r = realise_text(
        "<bml id=\"b\"><speech id=\"s\"><text>look over there now</text></speech>\n"
        "<gaze id=\"g\" target=\"table\" offsetDirection=\"RIGHT\" offsetAngle=\"20\" "
        "influence=\"EYES\" start=\"s:start\" end=\"s:end\"/>\n"
        "<gaze id=\"c\" target=\"camera\" offsetDirection=\"LEFT\" offsetAngle=\"15\" "
        "influence=\"EYES\" start=\"s:end\"/>\n"
        "</bml>\n");
    const Diagnostic* target =
        r.warning_containing("gaze target 'table' is read as straight ahead");
    ASSERT_NE(target, nullptr) << format_diagnostics(r.bml.diagnostics);
    EXPECT_EQ(at(r, *target), (LineColumn{2, 14}));
    EXPECT_EQ(r.count(Severity::warning), 1) << format_diagnostics(r.bml.diagnostics);
    // RIGHT 20 degrees with the eyes only: AU62 at 20 / 30 of the eyes' reach.
    EXPECT_EQ(r.head(r.emblem("g")), "62@66.7");
    EXPECT_EQ(r.head(r.emblem("c")), "61@50");
}

// A speech's sync point cannot move: a constraint that names one moves the behaviour on its other
// side, the other way. A synchronize of two behaviours holds the second to the first.
TEST(RealiseBml, ConstraintsMoveTheSideThatCan) {
    const Realised r = realise_text(
        "<bml id=\"b\"><speech id=\"s\"><text>one <sync id=\"x\"/>two three</text></speech>\n"
        "<faceLexeme id=\"f\" lexeme=\"smile\" start=\"s:start\" end=\"s:start+0.4\"/>\n"
        "<faceLexeme id=\"g\" lexeme=\"frown\" start=\"s:x+0.3\" end=\"s:x+0.8\"/>\n"
        "<faceLexeme id=\"k\" lexeme=\"blink\" start=\"s:start\"/>\n"
        "<constraint><before ref=\"f:start\"><sync ref=\"s:x\"/></before>\n"
        "<synchronize><sync ref=\"g:start\"/><sync ref=\"k:start+0.1\"/></synchronize>"
        "</constraint></bml>\n");
    EXPECT_EQ(r.count(Severity::warning), 0) << format_diagnostics(r.bml.diagnostics);
    // "s:x before f:start" moves f after s:x: it starts on "two", keeping its 400 ms.
    EXPECT_EQ(r.anchor_word("f"), "two");
    EXPECT_EQ(r.emblem("f").shift, std::chrono::milliseconds(0));
    EXPECT_EQ(r.emblem("f").duration, std::chrono::milliseconds(400));
    // k:start+0.1 is at g:start (s:x+0.3): the blink starts 200 ms into "two".
    EXPECT_EQ(r.anchor_word("k"), "two");
    EXPECT_EQ(r.emblem("k").shift, std::chrono::milliseconds(200));
    expect_starts_on_its_word(r, r.emblem("k"));
}

TEST(RealiseBml, ContradictoryConstraintsAreAWarningAndTheLastHolds) {
    const Realised r = realise_text(
        "<bml id=\"b\"><speech id=\"s\"><text>one <sync id=\"x\"/>two three</text></speech>\n"
        "<faceLexeme id=\"f\" lexeme=\"smile\" start=\"s:x\" end=\"s:x+0.4\"/>\n"
        "<constraint><after ref=\"s:x+0.5\"><sync ref=\"f:start\"/></after>\n"
        "<before ref=\"s:x+0.2\"><sync ref=\"f:start\"/></before></constraint></bml>\n");
    const ResolvedEmblem& f = r.emblem("f");
    EXPECT_EQ(f.shift, std::chrono::milliseconds(200));
    EXPECT_EQ(f.duration, std::chrono::milliseconds(400));
    const Diagnostic* contradiction = r.warning_containing("'f:start' cannot be after 's:x+0.5'");
    ASSERT_NE(contradiction, nullptr) << format_diagnostics(r.bml.diagnostics);
    EXPECT_EQ(at(r, *contradiction), (LineColumn{3, 45}));
}

// NVBG's <lips>: warned about and left out, unless asked for (--lips bml); then every viseme is
// an ARPAbet phone timed from its block's first word.
TEST(RealiseBml, LipsAreWarnedUnlessTheyAreToMoveTheMouth) {
    const std::string text =
        "<bml><speech id=\"sp1\"><text>Come on</text></speech>\n"
        "<lips viseme=\"Kg\" articulation=\"1.0\" start=\"0.05\" end=\"0.12\"/>\n"
        "<lips viseme=\"BMP\" articulation=\"1.0\" start=\"0.25\" end=\"0.33\"/>\n"
        "<lips viseme=\"_\" start=\"0.7\" end=\"0.8\"/><lips viseme=\"tTeeth\" start=\"0.8\"/>\n"
        "<lips viseme=\"Ah\" start=\"0.9\" end=\"0.5\"/></bml>\n";
    const Realised warned = realise_text(text);
    EXPECT_TRUE(warned.bml.lips.empty());
    const Diagnostic* lips = warned.warning_containing("<lips>");
    ASSERT_NE(lips, nullptr);
    EXPECT_EQ(at(warned, *lips), (LineColumn{2, 2}));
    EXPECT_NE(lips->hint.find("--lips bml"), std::string::npos);

    BmlOptions options;
    options.lips = true;
    BmlRealisation asked = realise_bml(make_source("inline.xml", text), dictionary(), options);
    EXPECT_EQ(asked.diagnostics.size(), 1u) << format_diagnostics(asked.diagnostics);
    EXPECT_NE(asked.diagnostics[0].message.find("ends before it starts"), std::string::npos);
    ASSERT_EQ(asked.lips.size(), 4u);
    EXPECT_EQ(asked.lips[0].label, "K");
    EXPECT_EQ(asked.lips[1].label, "B");
    EXPECT_EQ(asked.lips[2].label, "");  // silence
    EXPECT_EQ(asked.lips[3].label, "TH");
    EXPECT_DOUBLE_EQ(asked.lips[1].start, 0.25);
    EXPECT_DOUBLE_EQ(asked.lips[1].end, 0.33);
    EXPECT_NEAR(asked.lips[3].end - asked.lips[3].start, 0.1, 1e-12);  // no end: 100 ms
    // Counted from "Come", the first word; located at the viseme's value.
    const std::string_view script = asked.script_file->text();
    EXPECT_EQ(script.substr(asked.lips[0].anchor.begin, asked.lips[0].anchor.size()), "Come");
    EXPECT_EQ(asked.bml_file->line_column(asked.lips[1].bml.begin), (LineColumn{3, 15}));
}

TEST(RealiseBml, AppendedBlocksFollowAndCountTheirTimesFromTheirOwnStart) {
    const Realised r = realise_text(
        "<bmls><bml id=\"a\"><speech id=\"s\"><text>first block</text></speech></bml>"
        "<bml id=\"b\" xmlns:bmla=\"http://www.asap-project.org/bmla\" bmla:chunkAfter=\"a\">"
        "<speech id=\"s\"><text>second <sync id=\"m\"/>block</text></speech>"
        "<head id=\"n\" lexeme=\"SHAKE\" repetition=\"2\" start=\"s:m\" end=\"s:m+1.2\"/>"
        "<faceLexeme id=\"t\" lexeme=\"smile\" start=\"0.5\"/></bml>"
        "<bml id=\"c\" composition=\"APPEND\"><head id=\"k\" lexeme=\"NOD\" start=\"0.2\" "
        "end=\"0.8\"/></bml></bmls>");
    EXPECT_EQ(r.count(Severity::error), 0);
    EXPECT_EQ(r.anchor_word("t"), "second");
    EXPECT_EQ(r.emblem("t").shift, std::chrono::milliseconds(500));
    // SHAKE twice in 1.2 s: four strokes of 300 ms, turning one way and back.
    const auto strokes = r.emblems("n");
    ASSERT_EQ(strokes.size(), 4u);
    EXPECT_EQ(strokes[0]->entry ? strokes[0]->entry->name : "", "shake");
    EXPECT_EQ(r.head(*strokes[1]), "52@30");
    EXPECT_EQ(strokes[3]->shift, std::chrono::milliseconds(900));
    EXPECT_EQ(strokes[3]->duration, std::chrono::milliseconds(300));
    EXPECT_EQ(r.word_at(strokes[0]->anchor), "block");
    // The last block has no speech: it plays on a pause after the second block.
    const ResolvedEmblem& k = r.emblem("k");
    EXPECT_EQ(r.checked.beats[k.anchor].kind, BeatKind::pause);
    EXPECT_EQ(k.anchor, r.checked.beats.size() - 1);
    EXPECT_EQ(k.duration, std::chrono::milliseconds(600));
}

// A reference to another behaviour's ready or stroke is its apex: its start and its rise.
TEST(RealiseBml, AStrokeReferenceIsTheOtherBehavioursApex) {
    const Realised r = realise_text(
        "<bml><speech id=\"s\"><text>one <sync id=\"x\"/>two three</text></speech>\n"
        "<faceLexeme id=\"f\" lexeme=\"smile\" start=\"s:x\" end=\"s:x+1.5\"/>\n"
        "<head id=\"n\" lexeme=\"NOD\" start=\"f:stroke\"/>\n"
        "<head id=\"e\" lexeme=\"NOD\" start=\"f:end-0.2\"/></bml>\n");
    const LexiconEntry* smile = dictionary().find_name("smile");
    ASSERT_NE(smile, nullptr);
    EXPECT_EQ(r.anchor_word("n"), "two");
    EXPECT_EQ(r.emblem("n").shift,
              std::chrono::duration_cast<std::chrono::milliseconds>(smile->onset_time()));
    EXPECT_EQ(r.emblem("e").shift, std::chrono::milliseconds(1300));
}

TEST(RealiseBml, BadReferencesAreWarningsAtTheAttribute) {
    const Realised r = realise_text(
        "<bml><speech id=\"s\"><text>a <sync id=\"one\"/>b</text></speech>\n"
        "<faceLexeme id=\"x\" lexeme=\"smile\" start=\"s:onw\"/>\n"
        "<faceLexeme id=\"y\" lexeme=\"smile\" start=\"nobody:start\"/>\n"
        "<faceLexeme id=\"z\" lexeme=\"smile\" start=\"soon\"/>\n"
        "<constraint id=\"c\"/></bml>");
    EXPECT_EQ(r.count(Severity::error), 0);
    const Diagnostic* sync = r.warning_containing("no sync point 'onw'");
    ASSERT_NE(sync, nullptr);
    EXPECT_EQ(at(r, *sync), (LineColumn{2, 42}));
    EXPECT_NE(sync->hint.find("one"), std::string::npos);
    EXPECT_NE(r.warning_containing("no behaviour 'nobody'"), nullptr);
    EXPECT_NE(r.warning_containing("neither a time nor a sync reference"), nullptr);
    EXPECT_NE(r.warning_containing("<constraint>"), nullptr);
    EXPECT_TRUE(r.checked.emblems.empty());
}

// A time from the file is untrusted: 1e300 seconds once overflowed the conversion to whole
// milliseconds. It is held just past the longest performance (2 x 24 h), for the script's length
// check to refuse where the performance is made.
TEST(RealiseBml, AbsurdTimesAreHeldJustPastTheLongestPerformance) {
    const Realised r = realise_text(
        "<bml><speech id=\"s\"><text>hello there</text></speech>\n"
        "<faceLexeme id=\"x\" lexeme=\"smile\" start=\"1e300\" end=\"-1e300\"/>\n"
        "<faceLexeme id=\"y\" lexeme=\"smile\" start=\"s:start+1e300\"/></bml>");
    const std::string_view script = r.bml.script_file->text();
    EXPECT_NE(script.find("172800000ms"), std::string_view::npos) << script;
    EXPECT_EQ(script.find("922337203685477580"), std::string_view::npos) << script;
}

TEST(RealiseBml, WordsAreEscapedSoThatTheScriptSaysThem) {
    const Realised r =
        realise_text("<bml><speech id=\"s\"><text>{smile} #1 @home :-) a\\b</text></speech></bml>");
    EXPECT_TRUE(r.checked.ok()) << r.bml.script_file->text();
    EXPECT_TRUE(r.checked.emblems.empty()) << r.bml.script_file->text();
    ASSERT_EQ(r.bml.parse.script.words.size(), 5u);
    EXPECT_EQ(r.bml.parse.script.spoken_text(r.bml.parse.script.words[0]), "{smile}");
    EXPECT_EQ(r.bml.parse.script.text(r.bml.parse.script.words[3]), "\\:-)");
}

TEST(RealiseBml, ScriptProblemsAreLocatedAtTheBehaviour) {
    // Two spans of the same AU that overlap: the check's warning comes back to the second one.
    const Realised r = realise_text(
        "<bml><speech id=\"s\"><text><sync id=\"a\"/>one <sync id=\"b\"/>two "
        "<sync id=\"c\"/>three</text></speech>\n"
        "<faceFacs id=\"f\" au=\"1\" start=\"s:a\" end=\"s:c\"/>\n"
        "<faceFacs id=\"g\" au=\"1\" start=\"s:b\" end=\"s:end\"/></bml>");
    ASSERT_FALSE(r.script_diagnostics.empty()) << r.bml.script_file->text();
    const Diagnostic& d = r.script_diagnostics.front();
    EXPECT_EQ(d.file, r.bml.bml_file);
    EXPECT_EQ(at(r, d).line, 3);
    EXPECT_NE(d.message.find("in the realised script"), std::string::npos);
}

TEST(RealiseBml, MalformedXmlIsAnErrorAndRealisesNothing) {
    const Realised r = realise_text("<bml>\n<speech id=\"s\">hi</bml>");
    ASSERT_EQ(r.count(Severity::error), 1);
    EXPECT_EQ(at(r, r.bml.diagnostics[0]), (LineColumn{2, 18}));
    EXPECT_TRUE(r.bml.parse.script.words.empty());
}

TEST(RealiseBml, ARootThatIsNotBmlIsAnError) {
    const Realised r = realise_text("<svg><rect/></svg>");
    ASSERT_EQ(r.count(Severity::error), 1);
    EXPECT_NE(r.bml.diagnostics[0].message.find("not a BML file"), std::string::npos);
}

// SmartBody's convention: a recording named as its BML file, with its alignment beside it.
TEST(BmlFileKind, TheRecordingBesideAFileIsNamedAsIt) {
    const std::set<std::string> files{"dir/turn.TextGrid", "dir/turn.wav", "dir/alone.wav",
                                      "dir/sub.srt"};
    const auto exists = [&](const std::string& p) { return files.count(p) > 0; };
    const BmlRecording turn = bml_recording_beside("dir/turn.xml", exists);
    EXPECT_EQ(turn.timing, "turn.TextGrid");
    EXPECT_EQ(turn.audio, "turn.wav");
    // A recording without its alignment is not used (mien does not align recordings itself).
    EXPECT_EQ(bml_recording_beside("dir/alone.xml", exists).timing, "");
    EXPECT_EQ(bml_recording_beside("dir/alone.xml", exists).audio, "");
    EXPECT_EQ(bml_recording_beside("dir/sub.xml", exists).timing, "sub.srt");
    EXPECT_EQ(bml_recording_beside("dir/sub.xml", exists).audio, "");
    BmlOptions options;
    options.audio = turn.audio;
    options.timing = turn.timing;
    const Realised r = realise(
        make_source("dir/turn.xml", "<bml><speech id=\"s\"><text>Hello.</text></speech></bml>"),
        options);
    EXPECT_NE(r.bml.script_file->text().find("@audio \"turn.wav\"\n@timing \"turn.TextGrid\"\n"),
              std::string::npos)
        << r.bml.script_file->text();
}

TEST(BmlFileKind, ByExtensionOrContent) {
    EXPECT_TRUE(is_bml_file("a.xml", "hello"));
    EXPECT_TRUE(is_bml_file("a.BML", ""));
    EXPECT_TRUE(is_bml_file("a.mien", "\xEF\xBB\xBF  <?xml version=\"1.0\"?><bml/>"));
    EXPECT_TRUE(is_bml_file("a.txt", "<!-- note -->\n<bml id=\"x\">"));
    EXPECT_TRUE(is_bml_file("a", "<act>"));
    EXPECT_FALSE(is_bml_file("a.mien", "<bmlx> is a word"));
    EXPECT_FALSE(is_bml_file("a.mien", "Hello {smile} there"));
    EXPECT_FALSE(is_bml_file("a.mien", "<!-- unterminated"));
}

}  // namespace
}  // namespace mien

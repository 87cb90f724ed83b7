#include "script/check_script.h"

#include <gtest/gtest.h>

#include "facs/action_unit.h"
#include "test_lexicon.h"

namespace mien {
namespace {

using std::chrono::milliseconds;

struct Checked {
    ScriptParse parse;
    CheckedScript checked;
    std::vector<Diagnostic> all;
};

// Keeps the parse alive next to the checked script that points into it.
std::unique_ptr<Checked> check(std::string text) {
    auto c = std::make_unique<Checked>();
    c->parse = parse_script(make_source("t.mien", std::move(text)));
    CheckOptions options;
    options.directives.check_files = false;
    c->checked = check_script(c->parse.script, test::test_lexicon(), options);
    c->all = script_diagnostics(c->parse, c->checked);
    return c;
}

std::string messages(const std::vector<Diagnostic>& all) {
    std::string out;
    for (const Diagnostic& d : all) {
        const LineColumn at = d.start();
        out += std::to_string(at.line) + ":" + std::to_string(at.column) + " " +
               severity_name(d.severity) + ": " + d.message + "\n";
    }
    return out;
}

TEST(CheckScript, BeatsAreWordsPausesAndParagraphs) {
    const auto c = check("One {pause} two.\n\n{pause 1.5s} Three");
    ASSERT_EQ(messages(c->all), "");
    const auto& beats = c->checked.beats;
    ASSERT_EQ(beats.size(), 6u);
    EXPECT_EQ(beats[0].kind, BeatKind::word);
    EXPECT_EQ(beats[1].kind, BeatKind::pause);
    EXPECT_EQ(beats[3].kind, BeatKind::paragraph_break);
    EXPECT_EQ(beats[4].kind, BeatKind::pause);
    ASSERT_EQ(c->checked.pauses.size(), 2u);
    EXPECT_EQ(c->checked.pauses[0].length, kDefaultPause);
    EXPECT_FALSE(c->checked.pauses[0].explicit_length);
    EXPECT_EQ(c->checked.pauses[1].length, milliseconds(1500));
    EXPECT_EQ(beats[5].index, 2u);  // word "Three"
}

TEST(CheckScript, PointEmblemAnchorsToTheNextBeatAndTakesTheEntryDuration) {
    const auto c = check("Hello {happy} you {pause} {nod ~2s +100ms}");
    const auto& e = c->checked.emblems;
    ASSERT_EQ(e.size(), 2u);
    EXPECT_EQ(e[0].shape, EmblemShape::point);
    EXPECT_EQ(e[0].entry->name, "happy");
    EXPECT_EQ(e[0].anchor, 1u);
    EXPECT_EQ(e[0].duration, milliseconds(2000));
    EXPECT_FALSE(e[0].explicit_duration);
    EXPECT_EQ(e[1].anchor, 3u);  // nothing follows: the warning below
    EXPECT_EQ(e[1].duration, milliseconds(2000));
    EXPECT_TRUE(e[1].explicit_duration);
    EXPECT_EQ(e[1].shift, milliseconds(100));
    EXPECT_EQ(messages(c->all), "1:27 warning: emblem at the end with no text after it\n");
}

TEST(CheckScript, SpansCoverTheirWords) {
    const auto c = check("Oh {smile} it is you {/smile +200ms} again");
    ASSERT_EQ(messages(c->all), "");
    ASSERT_EQ(c->checked.emblems.size(), 1u);
    const ResolvedEmblem& r = c->checked.emblems[0];
    EXPECT_EQ(r.shape, EmblemShape::span);
    EXPECT_EQ(r.anchor, 1u);
    EXPECT_EQ(r.end_beat, 4u);
    EXPECT_EQ(r.close_shift, milliseconds(200));
    EXPECT_EQ(r.duration, milliseconds(0));
    EXPECT_EQ(c->parse.script.text(r.close_span), "{/smile +200ms}");
}

TEST(CheckScript, AliasesAndCaseCloseTheSameSpan) {
    const auto c = check("{Joy} yes {/happy}");
    ASSERT_EQ(messages(c->all), "");
    EXPECT_EQ(c->checked.emblems.at(0).shape, EmblemShape::span);
}

TEST(CheckScript, NestedSpansOfDifferentEntriesAndCrossingAreFine) {
    const auto c = check("{happy} a {surprise} b {/happy} c {/surprise}");
    ASSERT_EQ(messages(c->all), "");
    EXPECT_EQ(c->checked.emblems[0].end_beat, 2u);
    EXPECT_EQ(c->checked.emblems[1].end_beat, 3u);
}

TEST(CheckScript, ACloseMatchesTheNearestOpening) {
    const auto c = check("{smile} a {smile} b {/smile} c");
    ASSERT_EQ(messages(c->all), "");
    EXPECT_EQ(c->checked.emblems[0].shape, EmblemShape::point);
    EXPECT_EQ(c->checked.emblems[1].shape, EmblemShape::span);
}

TEST(CheckScript, BareSymbolsAreEmblemsNotWords) {
    const auto c = check("Great :-) really ;-) \\:-) :-)x");
    ASSERT_EQ(messages(c->all), "");
    const auto& e = c->checked.emblems;
    ASSERT_EQ(e.size(), 2u);
    EXPECT_TRUE(e[0].from_symbol);
    EXPECT_EQ(e[0].entry->name, "happy");
    EXPECT_EQ(e[0].anchor, 1u);
    EXPECT_EQ(e[1].entry->name, "wink");
    // Escaped or glued to text, a symbol is a word.
    EXPECT_EQ(c->checked.beats.size(), 4u);
}

TEST(CheckScript, SymbolsInBraces) {
    const auto c = check("{:-( 50%} oh");
    ASSERT_EQ(messages(c->all), "");
    EXPECT_EQ(c->checked.emblems.at(0).entry->name, "sad");
    EXPECT_DOUBLE_EQ(c->checked.emblems.at(0).intensity, 0.5);
}

TEST(CheckScript, FacsLiteralsAndLetterIntensity) {
    const auto c = check("{1+2+5B+26 C} wow");
    ASSERT_EQ(messages(c->all), "");
    const ResolvedEmblem& r = c->checked.emblems.at(0);
    EXPECT_EQ(r.entry, nullptr);
    ASSERT_EQ(r.aus().size(), 4u);
    EXPECT_EQ(r.aus()[2].au, 5);
    EXPECT_DOUBLE_EQ(r.aus()[2].intensity, 0.30);
    EXPECT_DOUBLE_EQ(r.intensity, 0.55);
    EXPECT_EQ(r.duration, kDefaultFacsDuration);
}

TEST(CheckScript, SideModifierSetsUnilateralAus) {
    const auto c = check("{smile R} hm {1+12 L} hm");
    ASSERT_EQ(messages(c->all), "");
    const auto& e = c->checked.emblems;
    EXPECT_EQ(e[0].side, Side::right);
    ASSERT_EQ(e[0].aus().size(), 1u);
    EXPECT_EQ(e[0].aus()[0].side, Side::right);
    // Only the AUs that FACS lets be scored L or R take the side.
    for (const AuActivation& a : e[1].aus()) {
        EXPECT_EQ(a.side, find_au(a.au)->can_be_unilateral ? Side::left : Side::both) << a.au;
    }
}

TEST(CheckScript, EntryUsedAsItIsKeepsItsOwnAus) {
    const auto c = check("{smirk} so");
    const ResolvedEmblem& r = c->checked.emblems.at(0);
    EXPECT_TRUE(r.activations.empty());
    EXPECT_EQ(r.aus().data(), r.entry->aus.data());
}

TEST(CheckScript, UnknownNameSuggestsTheClosestEntries) {
    const auto c = check("{smiel} hi");
    ASSERT_EQ(c->all.size(), 1u);
    EXPECT_EQ(c->all[0].message, "unknown expression 'smiel'");
    EXPECT_EQ(c->all[0].hint, "did you mean 'smile'? `mien lexicon list` shows every entry");
    EXPECT_EQ(c->all[0].span, (Span{1, 6}));
}

TEST(CheckScript, ClosesOfAnUnknownOpeningAreNotReportedAgain) {
    const auto c = check("{smiel} hi {/smiel}");
    EXPECT_EQ(messages(c->all), "1:2 error: unknown expression 'smiel'\n");
}

TEST(CheckScript, UnclosedSpanAcrossAParagraphSaysWhereItOpened) {
    const auto c = check("{smile} Hello.\n\nThere {/smile}");
    ASSERT_EQ(c->all.size(), 1u);
    const Diagnostic& d = c->all[0];
    EXPECT_EQ(d.message, "'{/smile}' closes a span opened in an earlier paragraph");
    ASSERT_EQ(d.related.size(), 1u);
    EXPECT_EQ(d.related[0].span, (Span{0, 7}));
    EXPECT_EQ(d.related[0].message, "the span is opened here");
    EXPECT_EQ(c->checked.emblems[0].shape, EmblemShape::point);
}

TEST(CheckScript, Settings) {
    const auto c = check("@voice en-us 170wpm 40\n@idle off\n@face default\nHi");
    ASSERT_EQ(messages(c->all), "");
    const ScriptSettings& s = c->checked.settings;
    EXPECT_EQ(s.voice->value, "en-us");
    EXPECT_EQ(s.rate_wpm->value, 170);
    EXPECT_EQ(s.pitch->value, 40);
    EXPECT_FALSE(s.idle->value);
    EXPECT_EQ(s.face->value, "default");
    EXPECT_FALSE(s.audio);
}

TEST(CheckScript, MissingFilesAreErrorsWhenFilesAreChecked) {
    const ScriptParse p = parse_script(make_source("/nonexistent/dir/t.mien", "@audio a.wav\nHi"));
    const CheckedScript c = check_script(p.script, test::test_lexicon());
    ASSERT_EQ(c.diagnostics.size(), 1u);
    EXPECT_EQ(c.diagnostics[0].message, "audio file 'a.wav' does not exist");
}

TEST(CheckScript, LexiconDirectiveIsResolvedAgainstTheScript) {
    const ScriptParse p = parse_script(make_source("some/dir/t.mien", "@lexicon ../dict\nHi"));
    EXPECT_EQ(lexicon_directive(p.script), "some/dict");
}

TEST(CheckScript, DiagnosticsAreSortedAndSeveral) {
    const auto c = check("{nod L} {smile 120%} {smiel} {/happy} x");
    EXPECT_EQ(messages(c->all),
              "1:6 error: 'nod' cannot be one-sided\n"
              "1:16 warning: intensity 120% is above 100%\n"
              "1:23 error: unknown expression 'smiel'\n"
              "1:30 warning: '{/happy}' closes a span that was never opened\n");
}

}  // namespace
}  // namespace mien

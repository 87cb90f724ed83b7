// Whatever the bytes, parse and check terminate, never crash, and keep every Span inside the
// text. Deterministic: the generators are seeded.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>

#include "script/ast_dump.h"
#include "script/check_script.h"
#include "support/file_text.h"
#include "test_lexicon.h"

namespace mien {
namespace {

void expect_sound(const std::string& text) {
    const ScriptParse p = parse_script(make_source("fuzz.mien", text));
    CheckOptions options;
    options.directives.check_files = false;
    const CheckedScript c = check_script(p.script, test::test_lexicon(), options);
    const auto inside = [&](Span s) { return s.begin <= s.end && s.end <= text.size(); };
    for (const Word& w : p.script.words)
        ASSERT_TRUE(inside(w.span));
    for (const Emblem& e : p.script.emblems) {
        ASSERT_TRUE(inside(e.span));
        ASSERT_TRUE(inside(e.head_span));
        ASSERT_LE(e.next_word, p.script.words.size());
    }
    std::size_t formatted = 0;
    for (const Diagnostic& d : script_diagnostics(p, c)) {
        ASSERT_TRUE(inside(d.span)) << d.message;
        for (const RelatedLocation& r : d.related)
            ASSERT_TRUE(inside(r.span));
        // Excerpts must not read out of bounds (a few suffice: each prints a whole line).
        if (formatted++ < 20)
            (void)format_diagnostic(d);
    }
    for (const ResolvedEmblem& r : c.emblems) {
        ASSERT_LE(r.anchor, c.beats.size());
        if (r.shape == EmblemShape::span) {
            ASSERT_LE(r.end_beat, c.beats.size());
        }
    }
    (void)dump_ast(p.script);
    (void)dump_checked(c);
}

TEST(Robustness, RandomBytes) {
    std::mt19937 random(12345);
    for (int round = 0; round < 300; ++round) {
        std::string text(random() % 400, '\0');
        for (char& c : text)
            c = static_cast<char>(random() % 256);
        expect_sound(text);
    }
}

TEST(Robustness, RandomScriptAlphabet) {
    // Bytes the grammar cares about, so that the random text reaches deep into the rules.
    const std::string alphabet = "{}{}/\\#@~+-%. \t\n\n\"smile 80%~2s+1ms LRC1+2AUpause:-)";
    std::mt19937 random(99);
    for (int round = 0; round < 2000; ++round) {
        std::string text(random() % 120, ' ');
        for (char& c : text)
            c = alphabet[random() % alphabet.size()];
        expect_sound(text);
    }
}

TEST(Robustness, EveryPrefixOfTheExampleScripts) {
    const std::filesystem::path scripts = std::filesystem::path(MIEN_SOURCE_DIR) / "scripts";
    int checked = 0;
    for (const auto& item : std::filesystem::directory_iterator(scripts)) {
        if (item.path().extension() != ".mien")
            continue;
        const std::string all = file_text(item.path());
        for (std::size_t n = 0; n <= all.size(); ++n)
            expect_sound(all.substr(0, n));
        ++checked;
    }
    EXPECT_GE(checked, 5);
}

TEST(Robustness, MutatedScripts) {
    const std::string base =
        "@voice en 160wpm\nHello {smile 80% ~2s} there! {1+2+5B} :-)\n\n{happy} yes {/happy}\n";
    std::mt19937 random(7);
    for (int round = 0; round < 2000; ++round) {
        std::string text = base;
        for (int edits = 1 + static_cast<int>(random() % 4); edits > 0; --edits) {
            const std::size_t at = random() % (text.size() + 1);
            switch (random() % 3) {
                case 0:
                    text.insert(at, 1, static_cast<char>(random() % 256));
                    break;
                case 1:
                    if (at < text.size())
                        text.erase(at, 1);
                    break;
                default:
                    if (at < text.size())
                        text[at] = static_cast<char>(random() % 128);
            }
        }
        expect_sound(text);
    }
}

// One paragraph of N openings that never close, N closings of nothing and a run of 2.5 N
// braces as deep: an error at nearly every emblem, each on the same long line.
std::string pathological_paragraph(int n) {
    std::string text;
    for (int i = 0; i < n; ++i)
        text += "{smile} a ";
    for (int i = 0; i < n; ++i)
        text += "{/smile} ";
    const auto depth = static_cast<std::size_t>(n) * 5 / 2;
    return text + std::string(depth, '{') + std::string(depth, '}');
}

// The fastest of three parses and checks of TEXT (the least disturbed by the rest of the
// machine), in seconds; each run also checks that the results are sound.
double fastest_check_seconds(const std::string& text) {
    double fastest = 1e300;
    for (int run = 0; run < 3; ++run) {
        const auto start = std::chrono::steady_clock::now();
        expect_sound(text);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
        fastest = std::min(fastest, took.count());
    }
    return fastest;
}

// Twenty times the input must cost about twenty times the work, not four hundred (a quadratic
// rescan, such as a line lookup that starts again from the line's beginning for every emblem).
// Only the ratio is asserted, with room for a loaded machine: 50 lies well above linear (20,
// about 26 for n log n) and far below quadratic (400); a rescan of the line per emblem passes it.
TEST(Robustness, LongPathologicalInputsStayLinear) {
    const std::string small = pathological_paragraph(1000);
    const std::string large = pathological_paragraph(20000);
    const double small_seconds = fastest_check_seconds(small);
    const double large_seconds = fastest_check_seconds(large);
    EXPECT_LT(large_seconds / small_seconds, 50.0)
        << "checking " << small.size() << " bytes took " << small_seconds << " s, " << large.size()
        << " bytes " << large_seconds << " s";
}

}  // namespace
}  // namespace mien

// Random sequences of timeline edits (seeded, so every run makes the same ones), each performed
// by the real pipeline (parse, check, espeak-ng's timing when it is there, schedule): the
// script must always check clean, its performance must be the timeline the edits made (every
// block where the edit said, within a frame), and its words, comments and directives must be
// those it had.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "edit/script_edit.h"
#include "perform/perform.h"
#include "speech/espeak_synthesizer.h"

namespace mien {
namespace {

constexpr double kFrame = 1.0 / 30.0;

// A block of the timeline as the edits left it.
struct Block {
    std::string name;
    bool span = false;
    double start = 0, end = 0, intensity = 1;
};

std::string describe(const std::vector<Block>& blocks) {
    std::ostringstream out;
    for (const Block& b : blocks)
        out << "  " << b.name << (b.span ? " span " : " point ") << b.start << " .. " << b.end
            << " x" << b.intensity << "\n";
    return out.str();
}

bool by_name_and_start(const Block& a, const Block& b) {
    return a.name != b.name ? a.name < b.name : a.start < b.start;
}

// The performance's expression instances of the script as blocks: a point's envelope, a span's
// apex (ScriptEditor's times).
// Which is which is read from the text (`editor`, made from it): an instance knows its emblem.
std::vector<Block> performed_blocks(const PerformResult& result, const ScriptEditor& editor) {
    std::vector<Block> blocks;
    for (const ExpressionInstance& i : result.performance.instances()) {
        if (i.channel != Channel::expression || !i.file)
            continue;
        const auto emblem = editor.emblem_at(i.source.begin);
        const bool span = emblem && editor.emblems()[*emblem].shape == EmblemShape::span;
        blocks.push_back({i.name, span, (span ? i.envelope.apex_start : i.envelope.start).count(),
                          (span ? i.envelope.apex_end : i.envelope.end).count(), i.intensity});
    }
    return blocks;
}

// The text with its emblems taken out, blanks run together and lines that held only emblems
// dropped: what no timeline edit may change (words, punctuation, comments, directives, blank
// lines). Escaped braces are text.
std::vector<std::string> without_emblems(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::string kept;
        bool had_emblem = false;
        for (std::size_t i = 0; i < line.size(); ++i) {
            if (line[i] == '\\' && i + 1 < line.size()) {
                kept += line.substr(i, 2);
                ++i;
            } else if (line[i] == '{') {
                had_emblem = true;
                while (i < line.size() && line[i] != '}')
                    ++i;
            } else if (line[i] == ' ' || line[i] == '\t') {
                if (!kept.empty() && kept.back() != ' ')
                    kept += ' ';
            } else {
                kept += line[i];
            }
        }
        while (!kept.empty() && kept.back() == ' ')
            kept.pop_back();
        if (had_emblem && kept.empty())
            continue;
        lines.push_back(kept);
    }
    return lines;
}

const char* const kScript =
    "# A script to edit: comments, a directive, paragraphs, spans, modifiers.\n"
    "@idle off   # no blinks, so that every instance is an edit's\n"
    "\n"
    "{eyebrow_flash} Hello there, my friend! {smile 70%} It is so good to see you again. "
    "{/smile}\n"
    "How have you been?   {question_brows} Well, I hope. {/question_brows} {nod ~900ms}\n"
    "\n"
    "# the second paragraph\n"
    "Come in, {1+2+5B -100ms} come in.\tThe kettle is on, and \\{tea\\} is nearly ready.\n";

const char* const kHeads[] = {"nod", "surprise", "frown", "1+2", "12C+6B", "eyebrow_flash"};

class TimelineEditProperties : public ::testing::TestWithParam<int> {};

TEST_P(TimelineEditProperties, RandomEditsPerformAsTheTimelineShows) {
    const std::string path = testing::TempDir() + "/timeline-edits.mien";
    PerformRequest request;
    PerformCache cache;
    std::mt19937 random(static_cast<std::uint32_t>(GetParam()));
    auto uniform = [&](double a, double b) {
        return std::uniform_real_distribution<double>(a, b)(random);
    };
    std::string text = kScript;
    const std::vector<std::string> kept_text = without_emblems(text);
    std::vector<Block> model;
    int applied = 0, refused = 0;
    for (int step = 0; step < 40; ++step) {
        const PerformResult result = perform_source(make_source(path, text), request, cache);
        ASSERT_TRUE(result.ok()) << "step " << step << ":\n" << text;
        ScriptEditor editor(make_source(path, text), result.lexicon->lexicon, {},
                            result.performance.timeline());
        ASSERT_TRUE(editor.ok()) << editor.problem();
        if (step == 0) {
            for (const EditableEmblem& e : editor.emblems())
                model.push_back({e.name, e.shape == EmblemShape::span, e.start.count(),
                                 e.end.count(), e.intensity});
        }
        // The performance is the model, block for block.
        std::vector<Block> performed = performed_blocks(result, editor);
        std::sort(performed.begin(), performed.end(), by_name_and_start);
        std::sort(model.begin(), model.end(), by_name_and_start);
        ASSERT_EQ(performed.size(), model.size()) << "step " << step << "\nperformed:\n"
                                                  << describe(performed) << "edited:\n"
                                                  << describe(model) << text;
        for (std::size_t i = 0; i < model.size(); ++i) {
            const Block& want = model[i];
            const Block& got = performed[i];
            ASSERT_EQ(got.name, want.name) << "step " << step << "\n" << text;
            EXPECT_NEAR(got.start, std::max(0.0, want.start), kFrame)
                << "step " << step << ": " << want.name << "\n"
                << text;
            EXPECT_NEAR(got.end, want.end, kFrame) << "step " << step << ": " << want.name << "\n"
                                                   << text;
            EXPECT_NEAR(got.intensity, want.intensity, 1e-9) << want.name;
        }
        if (testing::Test::HasFailure())
            return;
        EXPECT_EQ(without_emblems(text), kept_text) << text;

        // One random edit of a random block.
        const double length = editor.words().back().end.count();
        const double at = uniform(0.3, length - 0.3);
        const Snap snap = random() % 2 ? Snap::free : Snap::to_words;
        const int kind = static_cast<int>(random() % 8);
        std::size_t b = model.empty() ? 0 : random() % model.size();
        if (kind == 7) {  // a split wants a span: the first from b on, if there is one
            for (std::size_t k = 0; k < model.size(); ++k) {
                if (model[(b + k) % model.size()].span) {
                    b = (b + k) % model.size();
                    break;
                }
            }
        }
        std::optional<std::size_t> emblem;
        for (std::size_t i = 0; i < editor.emblems().size() && !model.empty(); ++i) {
            const EditableEmblem& e = editor.emblems()[i];
            if (e.name == model[b].name && std::abs(e.start.count() - model[b].start) < 2e-3 &&
                std::abs(e.end.count() - model[b].end) < 2e-3)
                emblem = i;
        }
        if (!model.empty()) {
            ASSERT_TRUE(emblem) << "block " << model[b].name << " not in the text\n" << text;
        }
        EditOutcome out;
        std::optional<Block> added;
        std::string what;
        switch (model.empty() ? 4 : kind) {
            case 0: {
                what = "move";
                out = editor.move(*emblem, Seconds(at), snap);
                if (out.ok()) {
                    if (snap == Snap::free) {
                        EXPECT_NEAR(out.start.count(), at, 1e-3);
                    }
                    if (!model[b].span) {
                        EXPECT_NEAR((out.end - out.start).count(), model[b].end - model[b].start,
                                    2e-3);
                    }
                    model[b].start = out.start.count();
                    model[b].end = out.end.count();
                }
                break;
            }
            case 1: {
                what = "set_start";
                out = editor.set_start(*emblem, Seconds(model[b].start + uniform(-0.6, 0.4)), snap);
                if (out.ok()) {
                    EXPECT_NEAR(out.end.count(), model[b].end, 2e-3) << "the end moved";
                    model[b].start = out.start.count();
                    model[b].end = out.end.count();
                }
                break;
            }
            case 2: {
                what = "set_end";
                const double end = model[b].end + uniform(-0.4, 0.8);
                out = editor.set_end(*emblem, Seconds(std::max(end, model[b].start + 0.45)), snap);
                if (out.ok()) {
                    EXPECT_NEAR(out.start.count(), model[b].start, 2e-3) << "the start moved";
                    model[b].end = out.end.count();
                }
                break;
            }
            case 3: {
                what = "set_intensity";
                const double percent = std::round(uniform(10, 150));
                out = editor.set_intensity(*emblem, percent);
                if (out.ok())
                    model[b].intensity = percent / 100.0;
                break;
            }
            case 4: {
                const char* head = kHeads[random() % std::size(kHeads)];
                what = std::string("insert ") + head;
                out = editor.insert(head, Seconds(at), snap);
                if (out.ok()) {
                    // Its performed name: the entry's, or the code's canonical form.
                    const ScriptEditor inserted(make_source(path, out.text),
                                                result.lexicon->lexicon, {}, Timeline{});
                    const auto i = inserted.emblem_at(out.emblem);
                    ASSERT_TRUE(i);
                    const std::string name = inserted.emblems()[*i].name;
                    added = Block{name, false, out.start.count(), out.end.count(), 1.0};
                }
                break;
            }
            case 5: {
                what = "remove";
                out = editor.remove(*emblem);
                if (out.ok())
                    model.erase(model.begin() + static_cast<std::ptrdiff_t>(b));
                break;
            }
            case 6: {
                what = "duplicate";
                out = editor.duplicate(*emblem, Seconds(at), snap);
                if (out.ok()) {
                    added = model[b];
                    added->start = out.start.count();
                    added->end = out.end.count();
                }
                break;
            }
            case 7: {
                what = "split";
                const EditableEmblem& e = editor.emblems()[*emblem];
                out = editor.split(*emblem, Seconds(at));
                if (out.ok()) {
                    // The first part now ends with the word before the second's.
                    std::size_t cut = *e.first_word + 1;
                    for (std::size_t w = cut; w <= *e.last_word; ++w)
                        if (std::abs((editor.words()[w].start.count() - 0.12) - at) <
                            std::abs((editor.words()[cut].start.count() - 0.12) - at))
                            cut = w;
                    added = model[b];
                    added->start = out.start.count();
                    added->end = out.end.count();
                    model[b].end = editor.words()[cut - 1].end.count();
                } else {
                    EXPECT_TRUE(e.shape == EmblemShape::point || e.first_word == e.last_word)
                        << out.error;
                }
                break;
            }
        }
        if (added)
            model.push_back(*added);
        if (std::getenv("MIEN_TRACE_EDITS"))
            std::cerr << "step " << step << ": " << what << " -> " << (out.ok() ? "ok" : out.error)
                      << "\n"
                      << out.text;
        if (out.ok()) {
            ++applied;
            text = out.text;
        } else {
            ++refused;
            EXPECT_EQ(out.text, text) << "a refused " << what << " changed the text";
        }
    }
    // Most edits are possible: a refusal is a split of a point, or an edit that would have
    // closed a span across a paragraph.
    EXPECT_GT(applied, 30) << applied << " applied, " << refused << " refused";
    RecordProperty("edits applied", applied);
    if (!EspeakSynthesizer::available())
        std::cerr << "(espeak-ng is absent: timed by the rate model)\n";
}

INSTANTIATE_TEST_SUITE_P(Seeds, TimelineEditProperties, ::testing::Values(1, 2, 3, 4, 5));

}  // namespace
}  // namespace mien

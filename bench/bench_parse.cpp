// Parse and check throughput of the script language on a generated ~10 MB script: prose with
// punctuation, point emblems with modifiers, spans, FACS codes, bare symbols, pauses, comments
// and paragraphs, in proportions like those of the example scripts. docs/performance.md records
// the figures.
//
//   build/bench/bench_parse --benchmark_min_time=2
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "lexicon/lexicon.h"
#include "script/check_script.h"
#include "script/parse_script.h"
#include "source/source_file.h"

namespace mien {
namespace {

constexpr std::size_t kScriptBytes = 10 * 1000 * 1000;

const std::vector<std::string> kWords = {
    "the",    "a",      "of",      "and",         "to",        "in",     "it",     "is",    "was",
    "you",    "that",   "he",      "she",         "for",       "on",     "with",   "as",    "at",
    "they",   "be",     "this",    "from",        "have",      "one",    "had",    "by",    "word",
    "but",    "not",    "what",    "all",         "were",      "when",   "we",     "there", "can",
    "said",   "each",   "which",   "do",          "their",     "time",   "if",     "will",  "way",
    "about",  "many",   "then",    "them",        "would",     "write",  "like",   "so",    "these",
    "her",    "long",   "make",    "thing",       "see",       "him",    "two",    "has",   "look",
    "more",   "day",    "could",   "go",          "come",      "did",    "number", "sound", "no",
    "most",   "people", "my",      "over",        "know",      "water",  "than",   "call",  "first",
    "who",    "may",    "down",    "side",        "been",      "now",    "find",   "head",  "boat",
    "summer", "storm",  "morning", "grandfather", "wonderful", "don't",  "isn't",  "café",  "naïve",
    "really", "again",  "listen",  "everything",  "nothing",   "because"};
const std::vector<std::string> kPunctuation = {",", ".", "?", "!", ";", ":", "...", "\u2026"};
// Point emblems and spans use different entries, so that a close never pairs with a point
// that carries a duration (which would be an error, and this measures clean scripts).
const std::vector<std::string> kNames = {
    "smile", "happy",  "surprise",      "fear",           "anger",     "nod",
    "shake", "blink",  "eyebrow_flash", "question_brows", "doubt",     "slight_smile",
    "smirk", "relief", "tilt_left",     "look_left",      "head_down", "duchenne_smile"};
const std::vector<std::string> kSpanNames = {"interest", "sad", "thinking", "skepticism",
                                             "broad_smile"};
const std::vector<std::string> kModifiers = {"80%",   "C",   "~2s", "+200ms",
                                             "-0.1s", "40%", "E",   "~500ms 60% +100ms"};
const std::vector<std::string> kSided = {"{wink L}", "{smile R}", "{smirk L 70%}"};
const std::vector<std::string> kCodes = {"1+2+5B+26", "R12A+R14A", "6+12C", "4C", "AU12", "1+4+15"};
const std::vector<std::string> kSymbols = {":-)", ";-)", ":-(", ":-D"};

// A deterministic script of about `bytes` bytes.
std::string generate_script(std::size_t bytes) {
    std::mt19937 random(2004);
    const auto pick = [&](const std::vector<std::string>& from) -> const std::string& {
        return from[random() % from.size()];
    };
    std::string text;
    text.reserve(bytes + 1024);
    text += "# generated benchmark script\n@voice en 160wpm 50\n@idle on\n\n";
    while (text.size() < bytes) {
        std::vector<std::string> open_spans;
        const int lines = 3 + static_cast<int>(random() % 6);
        for (int line = 0; line < lines; ++line) {
            if (random() % 10 == 0)
                text += "# a note to the performer about this line\n";
            const int words = 8 + static_cast<int>(random() % 8);
            for (int w = 0; w < words; ++w) {
                const unsigned roll = random() % 100;
                if (roll < 6) {
                    text += "{" + pick(kNames) + "} ";
                } else if (roll < 9) {
                    text += "{" + pick(kNames) + " " + pick(kModifiers) + "} ";
                } else if (roll < 10) {
                    text += "{" + pick(kCodes) + "} ";
                } else if (roll < 11 && open_spans.empty()) {
                    open_spans.push_back(pick(kSpanNames));
                    text += "{" + open_spans.back() + "} ";
                } else if (roll < 12 && !open_spans.empty()) {
                    text += "{/" + open_spans.back() + "} ";
                    open_spans.pop_back();
                } else if (roll < 13) {
                    text += pick(kSymbols) + " ";
                } else if (roll < 14) {
                    text += "{pause 300ms} ";
                } else if (roll < 15) {
                    text += pick(kSided) + " ";
                }
                std::string word = pick(kWords);
                if (w == 0)
                    word[0] = static_cast<char>(std::toupper(word[0]));
                text += word;
                if (random() % 7 == 0 || w + 1 == words)
                    text += pick(kPunctuation);
                text += w + 1 == words ? "\n" : " ";
            }
        }
        for (const std::string& name : open_spans)
            text += "{/" + name + "} done.\n";
        text += "\n";
    }
    return text;
}

// MIEN_BENCH_SCRIPT=FILE writes the generated script to FILE, to see (or check) what is measured.
const SourceFilePtr& script_file() {
    static const SourceFilePtr file = [] {
        std::string text = generate_script(kScriptBytes);
        if (const char* path = std::getenv("MIEN_BENCH_SCRIPT"))
            std::ofstream(path) << text;
        return make_source("bench.mien", std::move(text));
    }();
    return file;
}

const LexiconLoad& lexicon() {
    static const LexiconLoad load = load_lexicon_directory(MIEN_SOURCE_DIR "/lexicon");
    return load;
}

void BM_ParseScript(benchmark::State& state) {
    const SourceFilePtr& file = script_file();
    std::size_t words = 0;
    for (auto _ : state) {
        ScriptParse parse = parse_script(file);
        words = parse.script.words.size();
        benchmark::DoNotOptimize(parse);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * file->text().size()));
    state.counters["words"] = static_cast<double>(words);
}
BENCHMARK(BM_ParseScript)->Unit(benchmark::kMillisecond);

void BM_ParseAndCheckScript(benchmark::State& state) {
    const SourceFilePtr& file = script_file();
    if (has_errors(lexicon().diagnostics) || lexicon().lexicon.size() == 0) {
        state.SkipWithError("lexicon/ did not load");
        return;
    }
    std::size_t emblems = 0, problems = 0;
    for (auto _ : state) {
        ScriptParse parse = parse_script(file);
        CheckedScript checked = check_script(parse.script, lexicon().lexicon);
        emblems = checked.emblems.size();
        problems = parse.diagnostics.size() + checked.diagnostics.size();
        benchmark::DoNotOptimize(checked);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * file->text().size()));
    state.counters["emblems"] = static_cast<double>(emblems);
    // A generated script with problems would measure the error paths instead.
    state.counters["diagnostics"] = static_cast<double>(problems);
}
BENCHMARK(BM_ParseAndCheckScript)->Unit(benchmark::kMillisecond);

// The check pass alone, over one parse, to see where parse + check spends its time.
void BM_CheckScript(benchmark::State& state) {
    const SourceFilePtr& file = script_file();
    if (has_errors(lexicon().diagnostics) || lexicon().lexicon.size() == 0) {
        state.SkipWithError("lexicon/ did not load");
        return;
    }
    const ScriptParse parse = parse_script(file);
    for (auto _ : state) {
        CheckedScript checked = check_script(parse.script, lexicon().lexicon);
        benchmark::DoNotOptimize(checked);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * file->text().size()));
}
BENCHMARK(BM_CheckScript)->Unit(benchmark::kMillisecond);

// line:column of every emblem of 100,000 on one line (1.3 MB), as the `tracks` summary and
// diagnostics ask for them: each lookup must cost a block of counting, not the line before it
// (the issue-16 case took 25 s when it rescanned the line). Compare with the same emblems on
// separate lines (`/1`).
void BM_LineColumnOfEmblems(benchmark::State& state) {
    const bool one_line = state.range(0) == 0;
    std::string text;
    for (int i = 0; i < 100000; ++i) {
        if (i > 0)
            text += one_line ? ' ' : '\n';
        text += "{smile} word";
    }
    const SourceFilePtr file = make_source("emblems.mien", std::move(text));
    const ScriptParse parse = parse_script(file);
    std::size_t columns = 0;
    for (auto _ : state) {
        columns = 0;
        for (const Emblem& e : parse.script.emblems)
            columns += static_cast<std::size_t>(file->line_column(e.span.begin).column);
        benchmark::DoNotOptimize(columns);
    }
    state.counters["emblems"] = static_cast<double>(parse.script.emblems.size());
}
BENCHMARK(BM_LineColumnOfEmblems)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mien

int main(int argc, char** argv) {
    // As in mien's own main(): keep freed memory in the process, so that each iteration reuses
    // warm pages instead of faulting fresh ones in (about 14 us a page on this project's VMs).
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
    mallopt(M_TOP_PAD, 64 * 1024 * 1024);
    mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

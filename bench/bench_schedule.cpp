// Scheduling and sampling cost (docs/performance.md, "Scheduling"):
//   BM_Sample10Minutes      sample a 10-minute performance at 60 fps (36,001 AuFrames, after
//                           tracks, mixer and blend rules): the target is well under a second
//   BM_ScheduleScript1MB    parse, check, time and schedule a generated 1 MB script
//   BM_Sample1MBAt60fps     sample that script's whole performance at 60 fps
//   BM_SampleOneFrame       one AuFrame at a random time of the 10-minute performance
#include <benchmark/benchmark.h>

#include <string>

#include "blend/blend_rules.h"
#include "blend/performance_sampler.h"
#include "schedule/random_sequence.h"
#include "schedule/script_performance.h"
#include "script/check_script.h"
#include "script/parse_script.h"

namespace {

using namespace mien;

const LexiconLoad& dictionary() {
    static const LexiconLoad load =
        load_lexicon_directory(std::string(MIEN_SOURCE_DIR) + "/lexicon");
    return load;
}

const BlendRules& rules() {
    static const BlendRulesLoad load =
        load_blend_rules(std::string(MIEN_SOURCE_DIR) + "/lexicon/rules/blend.rules");
    return load.rules;
}

// A script of about `words` words: sentences of 4-14 words, commas, paragraphs every ~60 words,
// and an emblem every ~7 words (a point, or a span over a few words; now and then a FACS code or
// a modifier), drawn from the dictionary's entries with a fixed seed.
std::string generate_script(std::size_t words) {
    static const char* vocabulary[] = {
        "the",       "a",         "face",     "speaks",  "and",       "shows",        "what",
        "it",        "means",     "today",    "we",      "walked",    "along",        "river",
        "beautiful", "morning",   "remember", "nothing", "about",     "conversation", "really",
        "happened",  "yesterday", "evening",  "with",    "friends",   "you",          "know",
        "that",      "is",        "not",      "true",    "animation", "expression",   "surprising",
        "story"};
    std::vector<std::string> names;
    for (const LexiconEntry& e : dictionary().lexicon.entries()) {
        if (!e.aus.empty())
            names.push_back(e.name);
    }
    RandomSequence random(2004);
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(random.uniform() * n); };
    std::string text = "@rate 160wpm\n";
    std::size_t sentence = 0, since_paragraph = 0, open_span_words = 0;
    std::string open_span;
    for (std::size_t w = 0; w < words; ++w) {
        if (open_span.empty() && random.uniform() < 1.0 / 7.0) {
            const std::string& name = names[pick(names.size())];
            const double kind = random.uniform();
            if (kind < 0.15) {
                text += "{1+2+5B} ";
            } else if (kind < 0.35) {
                text += "{" + name + "} ";
                open_span = name;
                open_span_words = 2 + pick(5);
            } else if (kind < 0.5) {
                text += "{" + name + " 70%} ";
            } else {
                text += "{" + name + "} ";
            }
        }
        text += vocabulary[pick(sizeof vocabulary / sizeof *vocabulary)];
        ++sentence;
        ++since_paragraph;
        if (!open_span.empty() && --open_span_words == 0) {
            text += " {/" + open_span + "}";
            open_span.clear();
        }
        if (sentence > 4 && random.uniform() < 0.15) {
            text += ". ";
            sentence = 0;
            if (since_paragraph > 60 && open_span.empty()) {
                text += "\n\n";
                since_paragraph = 0;
            }
        } else if (random.uniform() < 0.08) {
            text += ", ";
        } else {
            text += ' ';
        }
    }
    if (!open_span.empty())
        text += " {/" + open_span + "}";
    text += ".\n";
    return text;
}

struct Prepared {
    SourceFilePtr file;
    ScriptParse parse;
    CheckedScript checked;
    Performance performance;
};

std::unique_ptr<Prepared> prepare(std::size_t words) {
    auto p = std::make_unique<Prepared>();
    p->file = make_source("generated.mien", generate_script(words));
    p->parse = parse_script(p->file);
    p->checked = check_script(p->parse.script, dictionary().lexicon);
    p->performance = *perform_script(p->checked).performance;
    return p;
}

const Prepared& ten_minutes() {
    // At 160 words per minute, with the pauses of punctuation, about 1,200 words fill ten
    // minutes: grow the script until it does.
    static const auto prepared = [] {
        std::size_t words = 1100;
        auto p = prepare(words);
        while (p->performance.duration() < Seconds{600})
            p = prepare(words += 10);
        return p;
    }();
    return *prepared;
}

const Prepared& one_megabyte() {
    static const auto prepared = [] {
        std::size_t words = 100000;
        std::string text = generate_script(words);
        while (text.size() < 1'000'000)
            text = generate_script(words += 5000);
        return prepare(words);
    }();
    return *prepared;
}

void sample_all(benchmark::State& state, const Performance& performance) {
    const PerformanceSampler sampler(performance, rules());
    const double fps = 60.0;
    const auto frames = static_cast<std::size_t>(performance.duration().count() * fps) + 1;
    for (auto _ : state) {
        float checksum = 0.0f;
        for (std::size_t i = 0; i < frames; ++i) {
            const AuFrame frame = sampler.sample(Seconds{static_cast<double>(i) / fps});
            checksum += frame.left[10];
        }
        benchmark::DoNotOptimize(checksum);
    }
    state.counters["frames"] = static_cast<double>(frames);
    state.counters["instances"] = static_cast<double>(performance.instances().size());
    state.counters["seconds"] = performance.duration().count();
    state.counters["words"] = static_cast<double>(performance.timeline().words.size());
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frames));
}

void BM_Sample10Minutes(benchmark::State& state) {
    sample_all(state, ten_minutes().performance);
}
BENCHMARK(BM_Sample10Minutes)->Unit(benchmark::kMillisecond);

void BM_ScheduleScript1MB(benchmark::State& state) {
    const std::string text = generate_script(one_megabyte().parse.script.words.size());
    for (auto _ : state) {
        const SourceFilePtr file = make_source("generated.mien", text);
        const ScriptParse parse = parse_script(file);
        const CheckedScript checked = check_script(parse.script, dictionary().lexicon);
        const PerformanceBuild built = perform_script(checked);
        benchmark::DoNotOptimize(built.performance->duration());
    }
    state.counters["bytes"] = static_cast<double>(text.size());
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ScheduleScript1MB)->Unit(benchmark::kMillisecond);

void BM_Sample1MBAt60fps(benchmark::State& state) {
    sample_all(state, one_megabyte().performance);
}
BENCHMARK(BM_Sample1MBAt60fps)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SampleOneFrame(benchmark::State& state) {
    const Performance& performance = ten_minutes().performance;
    const PerformanceSampler sampler(performance, rules());
    RandomSequence random(1);
    for (auto _ : state) {
        const AuFrame frame =
            sampler.sample(Seconds{random.uniform(0, performance.duration().count())});
        benchmark::DoNotOptimize(frame);
    }
}
BENCHMARK(BM_SampleOneFrame);

}  // namespace

BENCHMARK_MAIN();

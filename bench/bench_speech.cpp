// Speech cost (docs/performance.md, "Speech"): per second of the speech it makes.
//   BM_SynthesiseAndSchedule/demo|long  espeak-ng speaks the checked script (in a child
//                           process, as mien always does), the words are timed by its events,
//                           the phonemes become the lip-sync track and the emblems are scheduled
//                           into a Performance: what a reload costs once the script is checked
//   BM_Synthesise/...       the synthesis and its timing alone
//   BM_SynthesiseInProcess  the same synthesis without the child process (not deterministic;
//                           only here to measure what the child process costs)
//   BM_LoadPerformanceFile  perform_file on scripts/demo.mien: all of the above plus
//                           reading the script, the dictionary, the rules and the viseme table
//   BM_Reload/0|1           perform_source on scripts/greeting.mien's text, the player's reload:
//                           its inputs read afresh (0), or kept from the last run (1)
// The counter `per_speech_s` is the time per second of speech produced.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "perform/perform.h"
#include "schedule/random_sequence.h"
#include "schedule/script_performance.h"
#include "script/check_script.h"
#include "script/parse_script.h"
#include "speech/viseme_table.h"
#include "timing/speech_timing.h"

namespace {

using namespace mien;

const std::string kDemo = std::string(MIEN_SOURCE_DIR) + "/scripts/demo.mien";

const LexiconLoad& dictionary() {
    static const LexiconLoad load =
        load_lexicon_directory(std::string(MIEN_SOURCE_DIR) + "/lexicon");
    return load;
}

const VisemeTable& visemes() {
    static const VisemeTableLoad load =
        load_viseme_table(std::string(MIEN_SOURCE_DIR) + "/lexicon/speech/visemes.txt");
    return load.table;
}

// About `words` words of running text: sentences of 5-15 words, commas, a paragraph every ~60
// words, and an emblem every ~8 words, with a fixed seed.
std::string generate_script(std::size_t words) {
    static const char* vocabulary[] = {
        "the",       "a",         "face",     "speaks",  "and",       "shows",        "what",
        "it",        "means",     "today",    "we",      "walked",    "along",        "river",
        "beautiful", "morning",   "remember", "nothing", "about",     "conversation", "really",
        "happened",  "yesterday", "evening",  "with",    "friends",   "you",          "know",
        "that",      "is",        "not",      "true",    "animation", "expression",   "surprising",
        "story",     "maybe",     "people",   "bring",   "simple",    "number",       "problem"};
    const char* emblems[] = {"{smile}", "{surprise 70%}", "{1+2+5B}", "{frown}", "{happy}"};
    RandomSequence random(2004);
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(random.uniform() * n); };
    std::string text = "@voice en 160wpm\n@idle off\n";
    std::size_t sentence = 0, since_paragraph = 0;
    for (std::size_t w = 0; w < words; ++w) {
        if (random.uniform() < 1.0 / 8.0)
            text += std::string(emblems[pick(std::size(emblems))]) + " ";
        text += vocabulary[pick(std::size(vocabulary))];
        ++sentence;
        ++since_paragraph;
        if (sentence > 4 && random.uniform() < 0.15) {
            text += ". ";
            sentence = 0;
            if (since_paragraph > 60) {
                text += "\n\n";
                since_paragraph = 0;
            }
        } else if (random.uniform() < 0.08) {
            text += ", ";
        } else {
            text += ' ';
        }
    }
    return text + ".\n";
}

struct Prepared {
    SourceFilePtr file;
    ScriptParse parse;
    CheckedScript checked;
    std::vector<SpeechToken> tokens;
    VoiceSettings voice;
};

std::unique_ptr<Prepared> prepare(SourceFilePtr file) {
    auto p = std::make_unique<Prepared>();
    p->file = std::move(file);
    p->parse = parse_script(p->file);
    p->checked = check_script(p->parse.script, dictionary().lexicon);
    p->tokens = script_speech_tokens(p->checked);
    p->voice = voice_settings(p->checked.settings);
    return p;
}

const Prepared& demo() {
    static const auto prepared = [] {
        std::string error;
        return prepare(read_source_file(kDemo, input_limits::kScript, error));
    }();
    return *prepared;
}

const Prepared& long_script() {
    // 300 words: about two minutes of speech.
    static const auto prepared = prepare(make_source("generated.mien", generate_script(300)));
    return *prepared;
}

const Prepared& script(benchmark::State& state) {
    return state.range(0) == 0 ? demo() : long_script();
}

void count_speech(benchmark::State& state, double speech_seconds) {
    state.counters["speech_s"] = speech_seconds;
    state.counters["per_speech_s"] =
        benchmark::Counter(speech_seconds, benchmark::Counter::kIsIterationInvariantRate |
                                               benchmark::Counter::kInvert);
}

void BM_SynthesiseAndSchedule(benchmark::State& state) {
    const Prepared& p = script(state);
    if (!EspeakSynthesizer::available()) {
        state.SkipWithError("espeak-ng data not installed");
        return;
    }
    double speech_seconds = 0;
    for (auto _ : state) {
        const SpeechTiming timing = time_by_speech(p.tokens, p.voice);
        LipSyncBuild lip = build_lip_sync(timing.phonemes, PhonemeAlphabet::ipa, visemes());
        PerformanceBuild performance =
            Performance::build(draft_from_script(p.checked, timing.timeline, {}));
        benchmark::DoNotOptimize(performance);
        benchmark::DoNotOptimize(lip);
        speech_seconds = timing.speech.length().count();
    }
    count_speech(state, speech_seconds);
}
BENCHMARK(BM_SynthesiseAndSchedule)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void synthesise(benchmark::State& state, bool isolated) {
    const Prepared& p = script(state);
    if (!EspeakSynthesizer::available()) {
        state.SkipWithError("espeak-ng data not installed");
        return;
    }
    // The request time_by_speech makes, with the same text.
    const SpeechTiming reference = time_by_speech(p.tokens, p.voice);
    SpeechRequest request;
    request.text = reference.text;
    request.voice = p.voice.voice;
    request.rate_wpm = p.voice.words_per_minute;
    request.pitch = p.voice.pitch;
    request.isolated = isolated;
    double speech_seconds = 0;
    for (auto _ : state) {
        const SynthesisResult result = EspeakSynthesizer::synthesize(request);
        benchmark::DoNotOptimize(result);
        speech_seconds = result.speech.length().count();
    }
    count_speech(state, speech_seconds);
}

void BM_Synthesise(benchmark::State& state) {
    synthesise(state, true);
}
BENCHMARK(BM_Synthesise)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SynthesiseInProcess(benchmark::State& state) {
    synthesise(state, false);
}
BENCHMARK(BM_SynthesiseInProcess)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadPerformanceFile(benchmark::State& state) {
    if (!EspeakSynthesizer::available()) {
        state.SkipWithError("espeak-ng data not installed");
        return;
    }
    double speech_seconds = 0;
    for (auto _ : state) {
        const PerformResult file = perform_file(kDemo);
        if (!file.ok() || !file.speech) {
            state.SkipWithError("scripts/demo.mien did not load");
            return;
        }
        speech_seconds = file.speech->speech.length().count();
    }
    count_speech(state, speech_seconds);
}
BENCHMARK(BM_LoadPerformanceFile)->Unit(benchmark::kMillisecond)->UseRealTime();

// The player's reload: scripts/greeting.mien performed again from its text, with the
// dictionary, rules and viseme table read afresh (0) or kept from the last run (1).
void BM_Reload(benchmark::State& state) {
    if (!EspeakSynthesizer::available()) {
        state.SkipWithError("espeak-ng data not installed");
        return;
    }
    const std::string path = std::string(MIEN_SOURCE_DIR) + "/scripts/greeting.mien";
    std::string error;
    const SourceFilePtr file = read_source_file(path, input_limits::kScript, error);
    PerformCache kept;
    for (auto _ : state) {
        PerformCache fresh;
        const PerformResult result = perform_source(file, {}, state.range(0) ? kept : fresh);
        if (!result.ok()) {
            state.SkipWithError("scripts/greeting.mien did not load");
            return;
        }
    }
}
BENCHMARK(BM_Reload)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

// What the player's ghost blocks cost after every load: suggestions for the script, then one
// checked edit a suggestion (src/edit/suggested_blocks.h), on plain text of growing length.
#include <benchmark/benchmark.h>

#include <string>

#include "blend/blend_rules.h"
#include "edit/suggested_blocks.h"
#include "schedule/script_performance.h"
#include "suggest/suggestion_files.h"

namespace mien {
namespace {

// A paragraph with a question, an exclamation, a negation and emotive words: four suggestions.
const char* const kParagraph =
    "Are you really there? I am so glad to see you again! No, I never said that to anyone. "
    "The weather was grey and the road was long, but we walked on and talked of home.\n";

void BM_SuggestedBlocks(benchmark::State& state) {
    static const LexiconLoad lexicon = load_lexicon_directory(MIEN_SOURCE_DIR "/lexicon");
    static const SuggestionFiles files =
        load_suggestion_files(MIEN_SOURCE_DIR "/lexicon", lexicon.lexicon);
    static const BlendRulesLoad blend =
        load_blend_rules(MIEN_SOURCE_DIR "/lexicon/rules/blend.rules");
    std::string text = "@idle off\n";
    for (int i = 0; i < state.range(0); ++i)
        text += std::string(kParagraph) + "\n";
    const SourceFilePtr file = make_source("bench.mien", text);
    const ScriptParse parse = parse_script(file);
    const CheckedScript checked = check_script(parse.script, lexicon.lexicon);
    const ScriptEditor editor(file, lexicon.lexicon, CheckOptions{}, script_timeline(checked, {}));
    std::size_t blocks = 0;
    for (auto _ : state) {
        const SuggestionResult result = suggest_emblems(editor.checked(), lexicon.lexicon,
                                                        files.rules, files.words, blend.rules);
        const SuggestedBlocks ghosts = suggested_blocks(editor, result);
        blocks = ghosts.blocks.size();
        benchmark::DoNotOptimize(ghosts);
    }
    state.counters["ghosts"] = static_cast<double>(blocks);
    state.counters["bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_SuggestedBlocks)->Arg(1)->Arg(10)->Arg(40)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mien

BENCHMARK_MAIN();

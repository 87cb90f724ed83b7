// `mien suggest --apply` on any script: a script that checks without errors is suggested for
// with mien's own rules, the suggestions applied, and the new text must check without errors
// too (else the target aborts: --apply would have refused to write, a bug either way).

#include <cstdlib>

#include "fuzz_input.h"
#include "fuzz_own_data.h"
#include "script/check_script.h"
#include "suggest/apply_suggestions.h"
#include "suggest/emotive_words.h"
#include "suggest/suggest_emblems.h"
#include "suggest/suggestion_rules.h"

namespace {

const mien::SuggestionRules& own_rules() {
    static const mien::SuggestionRulesLoad load =
        mien::fuzz::own_or_abort(mien::load_suggestion_rules(
            MIEN_SOURCE_DIR "/lexicon/rules/suggest.rules", mien::fuzz::own_lexicon()));
    return load.rules;
}

const mien::EmotiveWords& own_words() {
    static const mien::EmotiveWordsLoad load = mien::fuzz::own_or_abort(mien::load_emotive_words(
        MIEN_SOURCE_DIR "/lexicon/rules/emotive.words", mien::fuzz::own_lexicon()));
    return load.words;
}

mien::CheckOptions options() {
    mien::CheckOptions o;
    o.directives.check_files = false;
    return o;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    (void)own_rules();
    (void)own_words();
    (void)mien::fuzz::own_blend_rules();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::Lexicon& lexicon = mien::fuzz::own_lexicon();
    const mien::ScriptParse parse =
        mien::parse_script(mien::fuzz::source_of(data, size, "fuzz.mien"));
    const mien::CheckedScript checked = mien::check_script(parse.script, lexicon, options());
    if (mien::has_errors(mien::script_diagnostics(parse, checked)))
        return 0;
    const mien::SuggestionResult result = mien::suggest_emblems(
        checked, lexicon, own_rules(), own_words(), mien::fuzz::own_blend_rules());
    const mien::ScriptParse again = mien::parse_script(mien::make_source(
        "fuzz.mien", mien::apply_suggestions(parse.script.file->text(), result.suggestions)));
    const mien::CheckedScript again_checked = mien::check_script(again.script, lexicon, options());
    if (mien::has_errors(mien::script_diagnostics(again, again_checked)))
        std::abort();  // the suggestions broke a script that checked
    return 0;
}

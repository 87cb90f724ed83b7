// The two rule files of `mien suggest` (lexicon/rules/suggest.rules and emotive.words, or a
// dictionary's own), read against mien's own dictionary: both readers get the same bytes, as
// both are lines of words.

#include "fuzz_input.h"
#include "fuzz_own_data.h"
#include "suggest/emotive_words.h"
#include "suggest/suggestion_rules.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    (void)mien::fuzz::own_lexicon();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::SourceFilePtr file = mien::fuzz::source_of(data, size, "fuzz.rules");
    const mien::SuggestionRulesLoad rules =
        mien::parse_suggestion_rules(file, mien::fuzz::own_lexicon());
    mien::fuzz::format_all(rules.diagnostics);
    const mien::EmotiveWordsLoad words = mien::parse_emotive_words(file, mien::fuzz::own_lexicon());
    mien::fuzz::format_all(words.diagnostics);
    return 0;
}

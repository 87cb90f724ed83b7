#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "blend/blend_rules.h"
#include "lexicon/lexicon.h"
#include "script/check_script.h"
#include "script/parse_script.h"
#include "suggest/emotive_words.h"
#include "suggest/suggest_emblems.h"
#include "suggest/suggestion_rules.h"

namespace mien::test {

// mien's own dictionary, read once for all the suggestion tests.
inline const Lexicon& shipped_lexicon() {
    static const LexiconLoad load =
        load_lexicon_directory(std::string(MIEN_SOURCE_DIR) + "/lexicon");
    return load.lexicon;
}

inline const SuggestionRules& shipped_rules() {
    static const SuggestionRulesLoad load = load_suggestion_rules(
        std::string(MIEN_SOURCE_DIR) + "/lexicon/rules/suggest.rules", shipped_lexicon());
    return load.rules;
}

inline const EmotiveWords& shipped_words() {
    static const EmotiveWordsLoad load = load_emotive_words(
        std::string(MIEN_SOURCE_DIR) + "/lexicon/rules/emotive.words", shipped_lexicon());
    return load.words;
}

inline const BlendRules& shipped_blend() {
    static const BlendRulesLoad load =
        load_blend_rules(std::string(MIEN_SOURCE_DIR) + "/lexicon/rules/blend.rules");
    return load.rules;
}

// A script parsed and checked, kept alive with what refers into it.
struct CheckedText {
    ScriptParse parse;
    CheckedScript checked;
};

inline CheckedText check_text(std::string_view text) {
    CheckedText c{parse_script(make_source("test.mien", std::string(text))), {}};
    c.checked = check_script(c.parse.script, shipped_lexicon());
    return c;
}

// "{entry}@word" for each suggestion, in order: short to compare in a test.
inline std::vector<std::string> summary(const CheckedText& c, const SuggestionResult& result) {
    std::vector<std::string> out;
    for (const Suggestion& s : result.suggestions)
        out.push_back(s.emblem + "@" +
                      std::string(c.parse.script.bare_text(c.parse.script.words[s.word])));
    return out;
}

inline SuggestionResult suggest_text(const CheckedText& c, const SuggestionRules& rules,
                                     const BlendRules& blend = shipped_blend()) {
    return suggest_emblems(c.checked, shipped_lexicon(), rules, shipped_words(), blend);
}

}  // namespace mien::test

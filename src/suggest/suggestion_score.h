#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "facs/action_unit.h"
#include "lexicon/lexicon.h"
#include "script/check_script.h"
#include "suggest/suggest_emblems.h"

namespace mien {

// An expression emblem an author wrote, as the evaluation of suggestions compares with them
// (docs/suggest.md, "How good are they"): what it shows and the words it is on.
struct AuthoredEmblem {
    const LexiconEntry* entry = nullptr;  // null for a FACS code
    FaceRegion region = FaceRegion::upper_face;
    std::size_t first_word = 0;  // Script::words: the word it starts at
    std::size_t last_word = 0;   // a point: the same; a span: the last word it encloses
};

// Every expression emblem of a checked script (spans once, at their opening; bare symbols too:
// the caller leaves out those it keeps in the text), pauses left out.
std::vector<AuthoredEmblem> authored_emblems(const CheckedScript& checked, bool with_symbols);

enum class SuggestionMatch {
    same_entry,   // the suggestion's entry is the author's
    same_region,  // the suggestion's entry plays on the author's region (a smile for a grin)
};

struct SuggestionScore {
    std::size_t suggestions = 0;
    std::size_t authored = 0;
    std::size_t matched_suggestions = 0;  // suggestions paired with an author's emblem
    std::size_t matched_authored = 0;     // author's emblems paired with a suggestion
    double precision() const {
        return suggestions ? static_cast<double>(matched_suggestions) / suggestions : 0.0;
    }
    double recall() const {
        return authored ? static_cast<double>(matched_authored) / authored : 0.0;
    }
    SuggestionScore& operator+=(const SuggestionScore& other);
};

// Pairs suggestions with authored emblems one to one: a pair matches by `match` when the
// suggestion's word is at most `within_words` words from the emblem's words (0: on them). Pairs
// are taken nearest first, so the figures do not depend on the order of either list.
SuggestionScore score_suggestions(std::span<const Suggestion> suggestions,
                                  std::span<const AuthoredEmblem> authored, SuggestionMatch match,
                                  std::size_t within_words);

}  // namespace mien

#include "suggest/suggestion_score.h"

#include <algorithm>
#include <tuple>

#include "facs/facs_code.h"

namespace mien {

SuggestionScore& SuggestionScore::operator+=(const SuggestionScore& other) {
    suggestions += other.suggestions;
    authored += other.authored;
    matched_suggestions += other.matched_suggestions;
    matched_authored += other.matched_authored;
    return *this;
}

std::vector<AuthoredEmblem> authored_emblems(const CheckedScript& checked, bool with_symbols) {
    std::vector<AuthoredEmblem> out;
    const auto word_at_beat = [&](std::size_t beat) {
        for (std::size_t b = beat; b < checked.beats.size(); ++b) {
            if (checked.beats[b].kind == BeatKind::word)
                return static_cast<std::size_t>(checked.beats[b].index);
        }
        return checked.script->words.size();
    };
    const auto last_word_before = [&](std::size_t end_beat, std::size_t first) {
        for (std::size_t b = std::min(end_beat, checked.beats.size()); b-- > 0;) {
            if (checked.beats[b].kind == BeatKind::word)
                return std::max<std::size_t>(first, checked.beats[b].index);
        }
        return first;
    };
    for (const ResolvedEmblem& e : checked.emblems) {
        if (e.from_symbol && !with_symbols)
            continue;
        AuthoredEmblem a;
        a.entry = e.entry;
        a.region =
            e.entry
                ? e.entry->effective_region()
                : region_of_activations(std::vector<AuActivation>(e.aus().begin(), e.aus().end()));
        a.first_word = word_at_beat(e.anchor);
        a.last_word = e.shape == EmblemShape::span ? last_word_before(e.end_beat, a.first_word)
                                                   : a.first_word;
        out.push_back(a);
    }
    return out;
}

SuggestionScore score_suggestions(std::span<const Suggestion> suggestions,
                                  std::span<const AuthoredEmblem> authored, SuggestionMatch match,
                                  std::size_t within_words) {
    SuggestionScore score;
    score.suggestions = suggestions.size();
    score.authored = authored.size();
    // Every pair that may match, with its distance in words; then nearest first, one to one.
    std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> pairs;  // distance, s, a
    for (std::size_t s = 0; s < suggestions.size(); ++s) {
        const Suggestion& sug = suggestions[s];
        for (std::size_t a = 0; a < authored.size(); ++a) {
            const AuthoredEmblem& au = authored[a];
            const bool same = match == SuggestionMatch::same_entry
                                  ? au.entry != nullptr && au.entry == sug.entry
                                  : sug.entry->effective_region() == au.region;
            if (!same)
                continue;
            const std::size_t distance = sug.word < au.first_word  ? au.first_word - sug.word
                                         : sug.word > au.last_word ? sug.word - au.last_word
                                                                   : 0;
            if (distance <= within_words)
                pairs.emplace_back(distance, s, a);
        }
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<bool> used_s(suggestions.size()), used_a(authored.size());
    for (const auto& [distance, s, a] : pairs) {
        if (used_s[s] || used_a[a])
            continue;
        used_s[s] = used_a[a] = true;
        ++score.matched_suggestions;
        ++score.matched_authored;
    }
    return score;
}

}  // namespace mien

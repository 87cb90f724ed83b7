#include "source/closest_names.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <numeric>

namespace mien {
namespace {
char fold(char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}
}  // namespace

int edit_distance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    // Three rows suffice for the transposition rule.
    std::vector<int> before(m + 1), previous(m + 1), current(m + 1);
    std::iota(previous.begin(), previous.end(), 0);
    for (std::size_t i = 1; i <= n; ++i) {
        current[0] = static_cast<int>(i);
        for (std::size_t j = 1; j <= m; ++j) {
            const int cost = fold(a[i - 1]) == fold(b[j - 1]) ? 0 : 1;
            int best = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
            if (i > 1 && j > 1 && fold(a[i - 1]) == fold(b[j - 2]) &&
                fold(a[i - 2]) == fold(b[j - 1])) {
                best = std::min(best, before[j - 2] + 1);
            }
            current[j] = best;
        }
        before.swap(previous);
        previous.swap(current);
    }
    return previous[m];
}

int bounded_edit_distance(std::string_view a, std::string_view b, int bound) {
    const int n = static_cast<int>(a.size());
    const int m = static_cast<int>(b.size());
    const int over = bound + 1;
    if (bound < 0 || std::abs(n - m) > bound)
        return std::max(over, 0);
    // Only the cells within `bound` of the diagonal can stay within it (a cell's distance is at
    // least |i - j|); the rest count as `over`, and values are capped there.
    std::vector<int> before(m + 1, over), previous(m + 1, over), current(m + 1, over);
    for (int j = 0; j <= std::min(m, bound); ++j)
        previous[j] = j;
    int previous_min = 0;
    for (int i = 1; i <= n; ++i) {
        std::fill(current.begin(), current.end(), over);
        if (i <= bound)
            current[0] = i;
        int row_min = current[0];
        for (int j = std::max(1, i - bound); j <= std::min(m, i + bound); ++j) {
            const int cost = fold(a[i - 1]) == fold(b[j - 1]) ? 0 : 1;
            int best = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
            if (i > 1 && j > 1 && fold(a[i - 1]) == fold(b[j - 2]) &&
                fold(a[i - 2]) == fold(b[j - 1])) {
                best = std::min(best, before[j - 2] + 1);
            }
            current[j] = std::min(best, over);
            row_min = std::min(row_min, current[j]);
        }
        // The next row comes from this one and (by a transposition, one edit more) the one
        // before: past the bound in both, it stays past it.
        if (row_min > bound && previous_min + 1 > bound)
            return over;
        previous_min = row_min;
        before.swap(previous);
        previous.swap(current);
    }
    return std::min(previous[m], over);
}

std::vector<std::string> closest_names(std::string_view word,
                                       const std::vector<std::string>& candidates,
                                       std::size_t limit) {
    struct Scored {
        int distance;
        std::size_t order;
    };
    std::vector<Scored> scored;
    const int allowed = std::max(1, static_cast<int>(word.size()) / 3);
    const auto folded_equal = [](std::string_view a, std::string_view b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                          [](char x, char y) { return fold(x) == fold(y); });
    };
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const std::string_view candidate = candidates[i];
        const bool prefix = word.size() >= 3 && candidate.size() > word.size() &&
                            folded_equal(word, candidate.substr(0, word.size()));
        // The distance is at least the difference in length: most candidates of a long or
        // short word are out of reach before the quadratic count (a file of junk words asks
        // this of every dictionary name).
        const auto length_gap = static_cast<int>(std::max(word.size(), candidate.size()) -
                                                 std::min(word.size(), candidate.size()));
        if (!prefix && length_gap > allowed)
            continue;
        int distance = bounded_edit_distance(word, candidate, allowed);
        if (prefix)
            distance = std::min(distance, allowed);
        if (distance <= allowed && distance > 0)
            scored.push_back({distance, i});
    }
    std::stable_sort(scored.begin(), scored.end(),
                     [](const Scored& a, const Scored& b) { return a.distance < b.distance; });
    std::vector<std::string> result;
    for (const Scored& s : scored) {
        if (result.size() == limit)
            break;
        if (std::find(result.begin(), result.end(), candidates[s.order]) == result.end()) {
            result.push_back(candidates[s.order]);
        }
    }
    return result;
}

std::string did_you_mean(const std::vector<std::string>& suggestions) {
    if (suggestions.empty())
        return {};
    std::string text = "did you mean ";
    for (std::size_t i = 0; i < suggestions.size(); ++i) {
        if (i > 0)
            text += i + 1 == suggestions.size() ? " or " : ", ";
        text += "'" + suggestions[i] + "'";
    }
    return text + "?";
}

}  // namespace mien

#include "suggest/apply_suggestions.h"

#include <algorithm>
#include <vector>

namespace mien {

std::string apply_suggestions(std::string_view text, std::span<const Suggestion> suggestions) {
    std::vector<const Suggestion*> order;
    for (const Suggestion& s : suggestions)
        order.push_back(&s);
    std::stable_sort(order.begin(), order.end(), [](const Suggestion* a, const Suggestion* b) {
        return a->offset < b->offset;
    });
    std::string out;
    out.reserve(text.size() + 24 * suggestions.size());
    std::size_t copied = 0;
    for (const Suggestion* s : order) {
        const std::size_t at = std::min(s->offset, text.size());
        out.append(text.substr(copied, at - copied));
        out += s->emblem;
        out += ' ';
        copied = at;
    }
    out.append(text.substr(copied));
    return out;
}

}  // namespace mien

#include "lexicon/entry_search.h"

#include <algorithm>
#include <charconv>
#include <string>

#include "lexicon/name_key.h"
#include "source/ascii_case.h"

namespace mien {

std::optional<int> action_unit_query(std::string_view query) {
    if (query.size() > 2 && (query[0] == 'A' || query[0] == 'a') &&
        (query[1] == 'U' || query[1] == 'u')) {
        query.remove_prefix(2);
    }
    if (query.empty())
        return std::nullopt;
    int number = 0;
    const auto [end, error] = std::from_chars(query.data(), query.data() + query.size(), number);
    if (error != std::errc{} || end != query.data() + query.size())
        return std::nullopt;
    return number;
}

bool entry_matches(const LexiconEntry& entry, std::string_view query) {
    if (query.empty())
        return false;
    if (const auto au = action_unit_query(query)) {
        return std::any_of(entry.aus.begin(), entry.aus.end(),
                           [&](const AuActivation& a) { return a.au == *au; });
    }
    const std::string key = name_key(query);
    auto name_matches = [&](const std::string& name) {
        return !key.empty() && name_key(name).find(key) != std::string::npos;
    };
    if (name_matches(entry.name) ||
        std::any_of(entry.aliases.begin(), entry.aliases.end(), name_matches)) {
        return true;
    }
    if (std::any_of(entry.symbols.begin(), entry.symbols.end(), [&](const std::string& symbol) {
            return symbol.find(query) != std::string::npos;
        })) {
        return true;
    }
    const std::string text = lower_ascii(query);
    if (lower_ascii(entry.meaning).find(text) != std::string::npos)
        return true;
    return std::any_of(entry.tags.begin(), entry.tags.end(),
                       [&](const std::string& tag) { return tag.find(text) != std::string::npos; });
}

}  // namespace mien

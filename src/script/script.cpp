#include "script/script.h"

namespace mien {

std::string_view Script::bare_text(const Word& word) const {
    const std::string_view all = text(word.span);
    const std::size_t strip = std::min<std::size_t>(all.size(), word.leading + word.trailing);
    return all.substr(word.leading, all.size() - strip);
}

std::string_view Script::leading_punctuation(const Word& word) const {
    return text(word.span).substr(0, word.leading);
}

std::string_view Script::trailing_punctuation(const Word& word) const {
    const std::string_view all = text(word.span);
    return all.substr(all.size() - std::min<std::size_t>(all.size(), word.trailing));
}

std::string Script::spoken_text(const Word& word) const {
    const std::string_view bare = bare_text(word);
    return word.has_escapes ? unescape(bare) : std::string(bare);
}

std::string unescape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 1 < text.size())
            ++i;
        out += text[i];
    }
    return out;
}

std::vector<ItemRef> script_items(const Script& script) {
    std::vector<ItemRef> items;
    items.reserve(script.words.size() + script.emblems.size() + script.paragraph_breaks.size());
    for_each_item(script, [&](ItemRef item) { items.push_back(item); });
    return items;
}

const char* emblem_kind_name(EmblemKind kind) {
    switch (kind) {
        case EmblemKind::open:
            return "open";
        case EmblemKind::close:
            return "close";
        case EmblemKind::pause:
            return "pause";
    }
    return "open";
}

const char* head_kind_name(HeadKind kind) {
    switch (kind) {
        case HeadKind::name:
            return "name";
        case HeadKind::facs_code:
            return "facs";
        case HeadKind::keyword:
            return "keyword";
    }
    return "name";
}

const char* modifier_kind_name(ModifierKind kind) {
    switch (kind) {
        case ModifierKind::intensity_percent:
            return "intensity";
        case ModifierKind::intensity_letter:
            return "letter";
        case ModifierKind::duration:
            return "duration";
        case ModifierKind::shift:
            return "shift";
        case ModifierKind::bare_duration:
            return "length";
        case ModifierKind::side:
            return "side";
    }
    return "intensity";
}

}  // namespace mien

#include "edit/suggested_blocks.h"

namespace mien {
namespace {

PointInsertion insertion_of(const Suggestion& s) {
    return {s.offset, s.emblem};
}

}  // namespace

std::optional<SuggestedBlock> suggested_block(const ScriptEditor& editor,
                                              const Suggestion& suggestion) {
    const PointInsertion one[] = {insertion_of(suggestion)};
    EditOutcome accepted = editor.insert_points(one);
    if (!accepted.ok() || !suggestion.entry)
        return std::nullopt;
    return SuggestedBlock{suggestion, suggestion.entry->effective_region(), std::move(accepted)};
}

SuggestedBlocks suggested_blocks(const ScriptEditor& editor, const SuggestionResult& result) {
    SuggestedBlocks out;
    for (const Suggestion& s : result.suggestions) {
        if (auto block = suggested_block(editor, s))
            out.blocks.push_back(std::move(*block));
        else
            ++out.refused;
    }
    return out;
}

EditOutcome accept_suggestions(const ScriptEditor& editor,
                               std::span<const Suggestion> suggestions) {
    std::vector<PointInsertion> insertions;
    insertions.reserve(suggestions.size());
    for (const Suggestion& s : suggestions)
        insertions.push_back(insertion_of(s));
    return editor.insert_points(insertions);
}

}  // namespace mien

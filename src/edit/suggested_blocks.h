#pragma once

#include <optional>
#include <span>
#include <vector>

#include "edit/script_edit.h"
#include "suggest/suggest_emblems.h"

// Suggestions (src/suggest) as the timeline shows them before they are taken: ghost blocks. Each
// is placed by the very edit that accepts it, so that a ghost stands exactly where its block
// will, and one the editor would refuse is never offered.
namespace mien {

struct SuggestedBlock {
    Suggestion suggestion;
    FaceRegion region = FaceRegion::upper_face;  // the track it shows on
    EditOutcome accepted;  // the text with it inserted; the block's start and end there
};

struct SuggestedBlocks {
    std::vector<SuggestedBlock> blocks;  // in the suggestions' order
    int refused = 0;                     // suggestions the editor would not insert
};

// The block of one suggestion made from `editor.checked()`, or none when the editor would refuse
// to insert it. Each costs a check of the whole text: a long script's are made a few at a time.
std::optional<SuggestedBlock> suggested_block(const ScriptEditor& editor,
                                              const Suggestion& suggestion);
// Every suggestion's of `result`.
SuggestedBlocks suggested_blocks(const ScriptEditor& editor, const SuggestionResult& result);

// The suggestions inserted in one edit (the text `apply_suggestions` writes), checked as every
// edit is.
EditOutcome accept_suggestions(const ScriptEditor& editor, std::span<const Suggestion> suggestions);

}  // namespace mien

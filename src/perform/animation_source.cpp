// An animation (.anim, the seed's two formats): its items resolved in the dictionary.
#include "perform/source_kinds.h"
#include "schedule/animation_file.h"
#include "schedule/animation_performance.h"

namespace mien {

Staged draft_animation(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                       PerformCache& inputs) {
    if (!read_dictionary(staged, request.lexicon_directory.value_or(default_lexicon_directory()),
                         inputs))
        return staged;
    AnimationRead read = read_animation(file);
    staged.add(read.diagnostics);
    if (!read.animation)
        return staged;
    AnimationDraft draft = draft_from_animation(*read.animation, staged.result.lexicon->lexicon);
    staged.add(draft.diagnostics);
    staged.draft = std::move(draft.draft);
    return staged;
}

}  // namespace mien

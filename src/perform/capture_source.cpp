// A captured face (an OpenFace, py-feat or mien AU table, or a Live Link Face take): its AU
// columns, or its ARKit weights turned back into AUs, become key-frame curves on the expression
// channel (blend/au_capture.h, perform/arkit_capture.h).
#include "blend/au_capture.h"
#include "blend/live_link_csv.h"
#include "perform/arkit_capture.h"
#include "perform/arkit_mapping.h"
#include "perform/source_kinds.h"

namespace mien {

Staged draft_capture(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                     PerformCache& inputs) {
    // The capture names no expression, but every result carries a dictionary (the player's
    // panel shows it): the request's, else mien's.
    if (!read_dictionary(staged, request.lexicon_directory.value_or(default_lexicon_directory()),
                         inputs))
        return staged;
    CaptureRead read;
    if (is_arkit_take(*file)) {
        // The mapping is mien's own, compiled in: it parses, or mien's tests fail.
        const ShapeMappingResult mapping = default_arkit_mapping();
        staged.add(mapping.diagnostics);
        read = read_arkit_capture(file, mapping.mapping, request.capture);
    } else {
        read = read_au_capture(file, request.capture);
    }
    staged.add(read.diagnostics);
    if (!read.draft)
        return staged;
    staged.draft = std::move(read.draft);
    // A capture is a face already: its blinks are in it, and its AUs are what the face did, so
    // the co-occurrence rules (made to compose emblems) are not applied unless asked for.
    staged.idle = false;
    if (!request.rules_path)
        staged.result.rules = BlendRules{};
    return staged;
}

}  // namespace mien

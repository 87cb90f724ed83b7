// BML (docs/bml.md): realised as a script against the dictionary, then checked, timed and
// placed as a script is; the check's diagnostics are moved back to the BML elements.
#include "bml/realise_bml.h"
#include "perform/source_kinds.h"

namespace mien {

Staged draft_bml(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                 PerformCache& inputs) {
    // BML names no dictionary of its own: the request's, else mien's.
    const std::string directory = request.lexicon_directory.value_or(default_lexicon_directory());
    if (!read_dictionary(staged, directory, inputs))
        return staged;
    const BmlRealisation realised = realise_bml(file, staged.result.lexicon->lexicon);
    staged.add(realised.diagnostics);
    if (!realised.well_formed || staged.has_errors())
        return staged;
    return draft_checked_script(
        std::move(staged), realised.script_file, realised.parse, directory, request, inputs,
        [&](std::vector<Diagnostic> script) { return realised.located_in_bml(std::move(script)); });
}

}  // namespace mien

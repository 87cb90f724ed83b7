#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bml/realise_bml.h"
#include "perform/perform.h"
#include "perform/staged.h"
#include "script/parse_script.h"
#include "source/limits.h"

namespace mien {

// A kind of file the pipeline performs: how it is told apart (by its name's extension), the most
// that is read of it, and its passes to a draft. Adding a kind (BML, an OpenFace or ARKit table)
// is one draft function and one line in source_kinds().
struct SourceKind {
    std::string_view name;       // for messages: "script", "animation"
    std::string_view extension;  // ".anim"; empty: any name no other kind claims
    InputLimit limit;
    DraftPass draft;
};

// Every kind, the one that takes any other name last.
std::span<const SourceKind> source_kinds();

// The kind of the file at `path`, by its extension.
const SourceKind& source_kind_for(const std::string& path);

// The kinds' passes (script_source.cpp, animation_source.cpp, bml_source.cpp,
// capture_source.cpp).
Staged draft_script(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                    PerformCache& inputs);
Staged draft_animation(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                       PerformCache& inputs);
Staged draft_bml(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                 PerformCache& inputs);
Staged draft_capture(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                     PerformCache& inputs);

// What a front-end that realises its file as a script (BML) shares with the script's own pass:
// the check against the dictionary already read into `staged`, the timing and the placing.
// `locate`, when set, moves the check's diagnostics back into the front-end's file.
using LocateDiagnostics = std::function<std::vector<Diagnostic>(std::vector<Diagnostic>)>;
Staged draft_checked_script(Staged staged, const SourceFilePtr& file, const ScriptParse& parse,
                            const std::string& directory, const PerformRequest& request,
                            PerformCache& inputs, const LocateDiagnostics& locate);

// How `request` asks a BML file to be realised: --lips bml, and the recording beside the file
// (bml_recording_beside) unless the speech is off.
BmlOptions bml_options_for(const SourceFilePtr& file, const PerformRequest& request);

// BML realised against the dictionary read into `staged`, and when its placing needs the words'
// times (BmlRealisation::wants_beat_times), realised again with the times its first script is
// timed at (by espeak-ng, or the recording beside the file), so that what `draft_bml`
// performs and what `mien convert` writes agree. `staged` is a copy: timing it is discarded.
BmlRealisation realise_bml_by_its_speech(Staged staged, const SourceFilePtr& file,
                                         const std::string& directory,
                                         const PerformRequest& request, PerformCache& inputs,
                                         BmlOptions options);

}  // namespace mien

#pragma once

#include <span>
#include <string>
#include <string_view>

#include "perform/perform.h"
#include "perform/staged.h"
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

// The kinds' passes (script_source.cpp, animation_source.cpp).
Staged draft_script(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                    PerformCache& inputs);
Staged draft_animation(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                       PerformCache& inputs);

}  // namespace mien

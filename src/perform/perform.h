#pragma once

#include <string>

#include "bml/realise_bml.h"
#include "perform/perform_cache.h"
#include "perform/perform_request.h"
#include "perform/perform_result.h"
#include "source/source_file.h"

namespace mien {

// The pipeline from a source to a Performance and its speech: what `mien tracks`, `convert`,
// `render`, `speak`, `export` and the player do before they show or write anything. A source is
// a script (.mien), an animation (.anim), BML (.xml, .bml) or a captured AU table (.csv);
// perform/source_kinds.h lists them. BML and AU tables are recognised by their text too, so
// that neither is ever read as a script whatever its name. The passes, in
// order (perform.cpp):
//
//   read_rules     the blend rules (lexicon/rules/blend.rules, or the request's)
//   draft          the source's own passes, to a PerformanceDraft:
//                    script:    parse -> dictionary -> check -> time (espeak-ng, a recording or
//                               the rate model) -> place -> schedule
//                    animation: dictionary -> read -> draft
//                    BML:       dictionary -> realise as a script -> as a script
//                    capture:   read the AU table (OpenFace, py-feat, mien's CSV) -> curves;
//                               no idle life and no blend rules unless asked for
//   check_length   nothing longer than 24 hours (source/limits.h)
//   add_idle       blinks and drift (the request's idle, else the source's, else on)
//   build          the immutable Performance
//
// A pass that finds errors stops the chain after the passes that can still report theirs; the
// result then carries every diagnostic found and no performance.
PerformResult perform_file(const std::string& path, const PerformRequest& request = {});

// The same for text already in memory (an editor's buffer), read as if it were the file at
// file->path(): relative paths in it resolve against that file's folder.
PerformResult perform_source(const SourceFilePtr& file, const PerformRequest& request = {});

// The same, reading the dictionary, the rules and the viseme table through `inputs`, which keeps
// them for the next call while their files are unchanged (the player's reloads).
PerformResult perform_file(const std::string& path, const PerformRequest& request,
                           PerformCache& inputs);
PerformResult perform_source(const SourceFilePtr& file, const PerformRequest& request,
                             PerformCache& inputs);

// A BML file realised as the script the pipeline performs (docs/bml.md), against the request's
// dictionary (else mien's), placed by its words' times where the placing needs them; what
// `mien convert FILE.xml -o OUT.mien` writes. A dictionary that cannot be read is an error in
// the result's diagnostics.
BmlRealisation realise_bml_for(const SourceFilePtr& file, const PerformRequest& request);

// True for names ending in .anim (either variant); anything else is read as a script.
bool is_animation_path(const std::string& path);

}  // namespace mien

#pragma once

#include <vector>

#include "perform/perform_cache.h"
#include "perform/perform_request.h"
#include "script/check_script.h"
#include "source/diagnostic.h"
#include "source/source_file.h"

namespace mien {

// What `mien check` asks of the pipeline besides the script's own check: the passes that read
// what comes with a script, or stands in for one, run as `perform_file` runs them but without
// timing, speaking or building anything, so that check reports what tracks and render would.

// A captured AU table (blend/au_capture.h) or a Live Link Face take (perform/arkit_capture.h)
// read with the request's capture options: its notes (missing columns, faces, rows left out),
// warnings and located errors.
std::vector<Diagnostic> check_capture(const SourceFilePtr& file, const PerformRequest& request);

// A checked script's recording (`@audio`, `@timing`): the alignment read and its words matched
// with the script's (located mismatches at the script's words, notes at the alignment's labels),
// and its phone tier mapped through the viseme table (unmapped phones): the diagnostics the
// pipeline's timing pass gives `mien tracks`. Empty when the script has no recording.
std::vector<Diagnostic> check_recording(const CheckedScript& checked, const SourceFilePtr& script,
                                        PerformCache& inputs);

}  // namespace mien

#pragma once

#include <optional>
#include <string>

#include "perform/perform_cache.h"
#include "perform/perform_request.h"
#include "perform/perform_result.h"
#include "schedule/performance.h"
#include "source/source_file.h"

namespace mien {

// The value the pipeline's passes (perform.cpp) hand on: the result so far (its diagnostics,
// rules, dictionary and speech) and the draft on its way to a Performance.
struct Staged {
    PerformResult result;
    std::optional<PerformanceDraft> draft;  // none until a source made one, or when it failed
    bool idle = true;                       // the source's own say on idle life (@idle)

    bool has_errors() const { return !result.readable || mien::has_errors(result.diagnostics); }
    void add(const std::vector<Diagnostic>& diagnostics) {
        result.diagnostics.insert(result.diagnostics.end(), diagnostics.begin(), diagnostics.end());
    }
};

// A source's passes: from `staged` (with the rules read) to a draft, or to diagnostics that say
// why there is none; what it reads besides `file` it reads through `inputs`. One function per
// kind of source (perform/source_kinds.h).
using DraftPass = Staged (*)(Staged staged, const SourceFilePtr& file,
                             const PerformRequest& request, PerformCache& inputs);

// Reads the dictionary folder into staged.result.lexicon; false (not readable, with the reason)
// when it is no folder that can be read. The dictionary's own problems are `mien lexicon
// check`'s business: broken entries are simply not there, and names that need them are reported
// where they are used.
bool read_dictionary(Staged& staged, const std::string& directory, PerformCache& inputs);

// "cannot read the blend rules '...': why", unlocated.
Diagnostic unreadable(const std::string& what, const std::string& path, const std::string& why);

// Why `path` cannot be read as a file (or, with `folder`, as a folder); empty when it can.
std::string not_readable(const std::string& path, bool folder);

}  // namespace mien

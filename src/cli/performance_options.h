#pragma once

#include <iosfwd>
#include <string_view>

#include "cli/arguments.h"
#include "cli/verb.h"
#include "perform/perform_request.h"
#include "perform/perform_result.h"

namespace mien::cli {

// The options that say how to load a performance, as the verbs that load scripts accept them:
// --allow-path, --lexicon, --rules, --idle, --seed, --rate, --no-speech, and for captured AU
// tables --face-id, --min-confidence, --smooth and --capture-fps. A verb accepts only
// those in its option table; the others are absent from `args` and leave `options` as it was.
// False, with "--NAME ..." reported (VerbContext::report), when a value is not accepted.
bool read_performance_options(const Arguments& args, VerbContext& context, PerformRequest& options);

// How a verb tells what became of the performance it asked for: its diagnostics printed on
// standard error, then the verb's exit code when it cannot go on (kExitIo: a file could not be
// read; kExitInputErrors: the source has errors), else kExitOk and the performance may be used.
int report_performance(VerbContext& context, const PerformResult& result);

}  // namespace mien::cli

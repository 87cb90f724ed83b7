#pragma once

#include <string_view>

#include "cli/arguments.h"
#include "cli/verb.h"

#if MIEN_HAVE_GRAPHICS
#include "render/camera.h"
#endif

namespace mien::cli {

#if MIEN_HAVE_GRAPHICS
// Reads `--view` (front when absent) into `view`. False, with "unknown view ..." reported and a
// suggestion on context.err, when it names no view.
bool read_view_option(const Arguments& args, VerbContext& context, ViewPreset& view);
#endif

}  // namespace mien::cli

#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "cli/arguments.h"
#include "cli/verb.h"

namespace mien::cli {

// `--allow-path DIR`, which every verb that reads scripts accepts, as often as needed: a folder a
// script may read under besides its own, its dictionary and mien's data (the path policy of
// docs/limits.md).
inline constexpr OptionSpec kAllowPathOption{"--allow-path", true};

// The folders given with --allow-path, each checked to be a folder. False, with
// "--allow-path ..." reported (VerbContext::report), when one is not.
bool read_allowed_paths(const Arguments& args, VerbContext& context,
                        std::vector<std::string>& folders);

}  // namespace mien::cli

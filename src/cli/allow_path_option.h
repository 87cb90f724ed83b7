#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "cli/arguments.h"

namespace mien::cli {

// `--allow-path DIR`, which every verb that reads scripts accepts, as often as needed: a folder a
// script may read under besides its own, its dictionary and mien's data (the path policy of
// docs/limits.md).
inline constexpr OptionSpec kAllowPathOption{"--allow-path", true};

// The folders given with --allow-path, each checked to be a folder. False, with
// "mien VERB: --allow-path ..." on `err`, when one is not.
bool read_allowed_paths(const Arguments& args, std::ostream& err, std::string_view verb,
                        std::vector<std::string>& folders);

}  // namespace mien::cli

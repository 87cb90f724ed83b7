#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

#include "cli/arguments.h"
#include "cli/verb.h"
#include "files/output_file.h"

namespace mien::cli {

// `--no-clobber`, which every verb that writes files takes: refuse to replace an existing file.
inline constexpr OptionSpec kNoClobberOption{"--no-clobber"};
inline constexpr std::string_view kNoClobberHelp =
    "  --no-clobber       refuse to replace an existing output file (batch work)\n";

OutputOptions read_output_options(const Arguments& args);

// Writes through `write` into `path` as an output (files/output_file.h), or to context.out for
// "-" (checked after a flush, so a full disk behind standard output is reported too). False,
// with the reason reported (VerbContext::report), when the file may not or could not be written.
bool write_output(VerbContext& context, const std::string& path, const OutputOptions& options,
                  const std::function<void(std::ostream&)>& write);

}  // namespace mien::cli

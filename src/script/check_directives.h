#pragma once

#include <optional>
#include <string>
#include <vector>

#include "script/script.h"
#include "script/script_settings.h"
#include "source/diagnostic.h"
#include "source/path_policy.h"

namespace mien {

struct DirectiveCheckOptions {
    // Report files and folders that do not exist (relative to the script's folder). Off for
    // scripts that are not files, such as examples embedded in documentation.
    bool check_files = true;
    // The folder relative paths are resolved against; empty means the script's own folder.
    std::string base_directory;
    // The path policy (docs/limits.md): a directive may name files only under the script's
    // folder (base_directory when set), the dictionary the script is checked against, mien's own
    // data (default_lexicon_directory()) and these folders (`--allow-path DIR`). Symbolic links
    // are followed before the test, so a link cannot lead out.
    std::string dictionary_directory;
    std::vector<std::string> allowed_paths;
};

// Validates every directive (known name, argument count, units and ranges, files that exist,
// nothing given twice) and collects the settings. Problems are appended to `diagnostics`.
ScriptSettings check_directives(const Script& script, const DirectiveCheckOptions& options,
                                std::vector<Diagnostic>& diagnostics);

// The folder named by the script's first `@lexicon`, resolved against the script's folder, or
// nullopt. Lets a caller load the right dictionary before check_script runs.
std::optional<std::string> lexicon_directive(const Script& script);

// The folders the script's directives may name files under (see DirectiveCheckOptions). Folders
// that cannot be resolved are left out.
PathPolicy script_path_policy(const Script& script, const DirectiveCheckOptions& options);

// The folder of the script's `@lexicon` when the script may use it: it resolves, it is a folder
// and it lies under the script's folder, mien's data or `allowed_paths`. Otherwise nullopt, and
// check_directives says what is wrong with it.
std::optional<std::string> usable_lexicon_directive(const Script& script,
                                                    const std::vector<std::string>& allowed_paths);

// `dir/of/script.mien` + `faces/head.obj` -> `dir/of/faces/head.obj`; absolute paths stay.
std::string resolve_script_path(const Script& script, std::string_view path);

// The names of the directives the language knows, for suggestions and documentation.
const std::vector<std::string>& directive_names();

}  // namespace mien

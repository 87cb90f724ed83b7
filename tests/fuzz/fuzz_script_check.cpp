// The script parser and checker together, as `mien check` runs them: emblems resolved against
// mien's own dictionary, FACS literals, modifiers, spans and directives. Directives that name
// files are checked for form only (check_files off): the fuzzer's bytes must not make it touch
// arbitrary paths.

#include <cstdlib>

#include "fuzz_input.h"
#include "lexicon/lexicon.h"
#include "script/check_script.h"

namespace {
const mien::LexiconLoad* lexicon = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    lexicon = new mien::LexiconLoad(mien::load_lexicon_directory(mien::fuzz::lexicon_directory()));
    if (lexicon->lexicon.entries().empty())
        std::abort();  // the dictionary was not found: every name would be unknown
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::ScriptParse parse =
        mien::parse_script(mien::fuzz::source_of(data, size, "fuzz.mien"));
    mien::CheckOptions options;
    options.directives.check_files = false;
    const mien::CheckedScript checked = mien::check_script(parse.script, lexicon->lexicon, options);
    mien::fuzz::format_all(mien::script_diagnostics(parse, checked));
    return 0;
}

// A dictionary entry file (`.exp`), as `mien lexicon check` reads it: the lossless document, the
// entry's checks, and the diagnostics.

#include "fuzz_input.h"
#include "lexicon/entry_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::EntryRead read = mien::read_entry(mien::fuzz::source_of(data, size, "fuzz.exp"));
    mien::fuzz::format_all(read.diagnostics);
    return 0;
}

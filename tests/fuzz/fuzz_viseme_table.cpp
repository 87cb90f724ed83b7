// The viseme table (lexicon/speech/visemes.txt): visemes, their AUs and the IPA and ARPAbet
// phonemes that map to them.

#include "fuzz_input.h"
#include "speech/viseme_table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::VisemeTableLoad load =
        mien::parse_viseme_table(mien::fuzz::source_of(data, size, "fuzz_visemes.txt"));
    mien::fuzz::format_all(load.diagnostics);
    return 0;
}

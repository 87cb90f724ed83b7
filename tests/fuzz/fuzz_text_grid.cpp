// A Praat TextGrid (`@timing take.TextGrid`), long and short text formats, UTF-8 or UTF-16.

#include "fuzz_input.h"
#include "speech/text_grid.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::TextGridRead read =
        mien::parse_text_grid(mien::fuzz::source_of(data, size, "fuzz.TextGrid"));
    mien::fuzz::format_all(read.diagnostics);
    if (read.ok()) {
        (void)read.grid.word_tier();
        (void)read.grid.phone_tier();
    }
    return 0;
}

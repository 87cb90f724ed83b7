// Subtitle cues (`@timing take.srt` or `.vtt`): SubRip or WebVTT, told apart by the content.

#include "fuzz_input.h"
#include "speech/subtitles.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::SubtitleRead read =
        mien::parse_subtitles(mien::fuzz::source_of(data, size, "fuzz.srt"));
    mien::fuzz::format_all(read.diagnostics);
    return 0;
}

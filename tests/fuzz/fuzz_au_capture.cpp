// A captured AU table (OpenFace 2.0/2.2, py-feat, mien's own CSV) read as curves, with and
// without a face chosen and smoothing, and the curves built into a performance and sampled.

#include "blend/au_capture.h"
#include "fuzz_input.h"
#include "fuzz_own_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::SourceFilePtr file = mien::fuzz::source_of(data, size, "fuzz.csv");
    (void)mien::is_capture_table("fuzz.txt", file->text());
    mien::CaptureOptions options;
    for (int pass = 0; pass < 2; ++pass) {
        mien::CaptureRead read = mien::read_au_capture(file, options);
        mien::fuzz::format_all(read.diagnostics);
        if (read.draft)
            mien::fuzz::build_and_sample_channels(std::move(*read.draft));
        options.face_id = 1;
        options.smoothing = mien::Seconds{0.1};
        options.min_confidence = 0.9;
    }
    return 0;
}

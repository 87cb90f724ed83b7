// A Live Link Face take (blend/live_link_csv.h) read as its table at a given rate, and, at the
// rate found from its timecodes, as a performance through the ARKit mapping's inverse
// (perform/arkit_capture.h): the curves built and sampled.

#include "blend/live_link_csv.h"
#include "fuzz_input.h"
#include "fuzz_own_data.h"
#include "perform/arkit_capture.h"
#include "perform/arkit_mapping.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const mien::ShapeMapping mapping = mien::default_arkit_mapping().mapping;
    const mien::SourceFilePtr file = mien::fuzz::source_of(data, size, "take.csv");
    (void)mien::is_live_link_table(file->text());
    // The table at a given rate; the capture below reads it again at the rate found.
    const mien::LiveLinkRead read = mien::read_live_link_csv(file, 25.0);
    mien::fuzz::format_all(read.diagnostics);
    if (read.table &&
        (read.table->times.size() != read.table->frames.size() || read.table->times.empty()))
        __builtin_trap();
    mien::CaptureRead capture = mien::read_arkit_capture(file, mapping);
    mien::fuzz::format_all(capture.diagnostics);
    if (capture.draft)
        mien::fuzz::build_and_sample_channels(std::move(*capture.draft));
    return 0;
}

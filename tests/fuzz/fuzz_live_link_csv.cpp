// A Live Link Face take (blend/live_link_csv.h) read as its table at a given rate, and, at the
// rate found from its timecodes, as a performance through the ARKit mapping's inverse
// (perform/arkit_capture.h): the curves built and sampled.

#include <cstdio>
#include <cstdlib>

#include "blend/live_link_csv.h"
#include "fuzz_input.h"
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
    if (capture.draft && !mien::performance_length_error(*capture.draft)) {
        // The reader must only make drafts the builder takes (it refuses, never mends).
        mien::PerformanceBuild built = mien::Performance::build(std::move(*capture.draft));
        if (!built.ok()) {
            std::fputs(mien::format_diagnostics(built.diagnostics).c_str(), stderr);
            std::abort();
        }
        const mien::Performance& performance = *built.performance;
        mien::ChannelFrames frames;
        for (double t : {0.0, performance.duration().count() / 2, performance.duration().count()})
            performance.sample_channels(mien::Seconds{t}, mien::TrackRules{}, frames);
    }
    return 0;
}

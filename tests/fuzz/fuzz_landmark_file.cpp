// A model's sidecar landmarks file (`head.landmarks` beside `head.obj`), read in centimetres as
// for a model in those units, and laid over a set of fitted landmarks as `--face` does.

#include "face/landmark_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::LandmarkFile file =
        mien::parse_landmark_file(mien::fuzz::source_of(data, size, "fuzz.landmarks"), 0.01f);
    mien::fuzz::format_all(file.diagnostics);
    if (file.ok())
        (void)mien::apply_landmark_file(mien::FaceLandmarks{}, file);
    return 0;
}

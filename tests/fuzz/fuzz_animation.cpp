// The seed's `.anim` files, both variants: the reader, and for what it accepts the canonical
// writer (what `mien convert` writes back).

#include "fuzz_input.h"
#include "schedule/animation_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::AnimationRead read =
        mien::read_animation(mien::fuzz::source_of(data, size, "fuzz.anim"));
    mien::fuzz::format_all(read.diagnostics);
    if (read.animation)
        (void)mien::animation_text(*read.animation);
    return 0;
}

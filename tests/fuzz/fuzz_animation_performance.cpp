// An `.anim` file all the way to a sampled performance, as `mien tracks x.anim` makes it: read,
// resolved against mien's dictionary, idle life added, built, sampled and blended.

#include "fuzz_input.h"
#include "fuzz_own_data.h"
#include "schedule/animation_file.h"
#include "schedule/animation_performance.h"
#include "schedule/idle_life.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    (void)mien::fuzz::own_lexicon();  // read before the first input, or stop
    (void)mien::fuzz::own_blend_rules();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::AnimationRead read =
        mien::read_animation(mien::fuzz::source_of(data, size, "fuzz.anim"));
    if (!read.animation)
        return 0;
    mien::AnimationDraft draft =
        mien::draft_from_animation(*read.animation, mien::fuzz::own_lexicon());
    if (mien::has_errors(draft.diagnostics))
        return 0;
    mien::IdleOptions idle;
    idle.blink_suppressors = mien::fuzz::own_blend_rules().blink_suppressors();
    mien::add_idle_life(draft.draft, idle);
    mien::fuzz::build_and_sample(std::move(draft.draft));
    return 0;
}

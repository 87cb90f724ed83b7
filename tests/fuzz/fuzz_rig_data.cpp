// A rig file (assets/rig/default_rig.txt's format): linear terms with their masks and mirrors,
// and the jaw, lid, eye, head and tongue motions.

#include "face/rig_data.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::RigDataResult rig =
        mien::parse_rig_data(mien::fuzz::source_of(data, size, "fuzz_rig.txt"));
    mien::fuzz::format_all(rig.diagnostics);
    return 0;
}

#pragma once

#include <gtest/gtest.h>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/rig_data.h"

namespace mien::test {

// mien's default head bound to its default rig, built once per test program (a test that finds
// the rig's own file broken fails).
inline const FaceRig& default_head_rig() {
    static const FaceRig rig = [] {
        EXPECT_TRUE(default_rig_data().ok()) << format_diagnostics(default_rig_data().diagnostics);
        return FaceRig::build(default_head().model, default_head().landmarks,
                              default_rig_data().data);
    }();
    return rig;
}

}  // namespace mien::test

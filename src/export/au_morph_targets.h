#pragma once

#include <span>
#include <string>
#include <vector>

#include "export/morph_target.h"
#include "export/weight_track.h"
#include "face/face_rig.h"
#include "facs/au_frame.h"

namespace mien {

// mien's AU rig as morph targets: per AU, one target for each intensity of the AuFrame that
// drives it (face/rig_data.h's RigSide): "AU12_L" (the subject's left intensity), "AU12_R" (the
// right), and "AU12" (the larger of the two: midline terms, and every AU that cannot be scored on
// one side). A target holds the rig's displacement at full intensity of that AU alone, per part,
// found by deforming the rig: with D(l, r) the displacement at left intensity l and right r,
//   AU_L = D(1,1) − D(0,1),  AU_R = D(1,1) − D(1,0),  AU = D(1,0) + D(0,1) − D(1,1),
// so that the targets at their weights give back D exactly at one side full, at both sides full,
// and everywhere for the linear terms. The rig's non-linear motions (the jaw's, lids', eyes' and
// head's rotations, the lid closure's clamp) become their chord at full intensity: exact at 0 and
// 1, an approximation between and when several combine (docs/export.md has the figures).
// Targets that move nothing (below the rig's support threshold) are left out.
struct AuMorphTargets {
    struct Drive {
        int slot = 0;  // AU slot in the catalogue
        RigSide side = RigSide::both;
    };
    std::vector<MorphTarget> targets;
    std::vector<Drive> drives;  // one per target: the intensity that is its weight
};

AuMorphTargets build_au_morph_targets(const FaceRig& rig);

// The targets' weights for one frame (`weights` has one element per target).
void au_target_weights(const AuMorphTargets& targets, const AuFrame& frame,
                       std::span<float> weights);

// The weights of frames sampled at `fps` (frame i at i / fps seconds), one key per frame.
WeightTrack au_weight_track(const AuMorphTargets& targets, std::span<const AuFrame> frames,
                            double fps);

}  // namespace mien

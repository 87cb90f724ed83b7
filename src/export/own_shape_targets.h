#pragma once

#include <span>
#include <vector>

#include "export/au_morph_targets.h"
#include "export/morph_target.h"
#include "export/weight_track.h"
#include "face/face_rig.h"
#include "face/own_shapes.h"
#include "facs/au_frame.h"

namespace mien {

// A face with its own shapes (face/own_shapes.h) as morph targets: its shapes themselves, under
// their own names (the mapping's shapes that the face has, each once), then mien's per-AU targets
// (export/au_morph_targets.h) for what the shapes leave to the rig, each without the parts where
// the shapes take its AU (the gaze AUs keep their eyeball turn, the smile none of the rig's).
// A viewer that plays the weights shows what deform_with_own_shapes shows, the rig's rotations as
// their chords (docs/export.md). Re-imported, the shapes' names still match the mapping's preset.
struct OwnShapeMorphTargets {
    std::vector<MorphTarget> targets;
    std::size_t shape_count = 0;         // the first targets are the face's shapes
    std::vector<OwnShapes::Link> links;  // their weights from the frame (shape: target index)
    std::vector<AuMorphTargets::Drive> rig_drives;  // the rest's, one per target after them
};

OwnShapeMorphTargets build_own_shape_targets(const FaceRig& rig, const OwnShapes& shapes);

// The targets' weights for one frame (`weights` has one element per target).
void own_shape_target_weights(const OwnShapeMorphTargets& targets, const AuFrame& frame,
                              std::span<float> weights);

// The weights of frames sampled at `fps` (frame i at i / fps seconds), one key per frame.
WeightTrack own_shape_weight_track(const OwnShapeMorphTargets& targets,
                                   std::span<const AuFrame> frames, double fps);

}  // namespace mien

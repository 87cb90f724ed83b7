#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "export/morph_target.h"
#include "export/weight_track.h"
#include "face/face_model.h"

namespace mien {

// What a GLB says about where it came from, in its asset's `extras` (docs/export.md).
struct GlbProvenance {
    std::string generator;             // "mien 0.9.0"
    std::string script;                // the script or animation it was made from, as given
    std::vector<std::string> entries;  // the dictionary entries the performance uses
    std::string audio;                 // the speech's WAV beside it (a file name), or empty
    double frame_rate = 0;             // the rate the weights were sampled at (0: none)
};

// A face as one glTF 2.0 binary file: one node and one mesh, a primitive per part with its own
// material (the part's base colour; vertex colours as COLOR_0, the material's factor being their
// largest value per channel so that the product is the part's colour and a viewer that ignores
// COLOR_0 shows its brightest), the targets as morph targets of every primitive (sparse where a
// part moves, all zeros where it does not) named in the mesh's extras.targetNames, and, when
// `weights` is given, an animation `animation_name` whose one `weights` channel replays it with
// linear interpolation. Positions are in the face frame, which is glTF's (metres, +Y up, the face
// looking down +Z). Parts without vertices or triangles are left out.
struct GlbScene {
    explicit GlbScene(const FaceModel& face, std::span<const MorphTarget> morph_targets = {},
                      const WeightTrack* animation = nullptr)
        : model(face), targets(morph_targets), weights(animation) {}

    const FaceModel& model;
    std::span<const MorphTarget> targets;
    const WeightTrack* weights = nullptr;  // target_count == targets.size(); null: no animation
    std::string animation_name = "performance";
    GlbProvenance provenance;
};

// Writes the GLB; false with `error` (nothing useful written) when the scene cannot be one.
bool write_glb(std::ostream& out, const GlbScene& scene, std::string& error);

}  // namespace mien

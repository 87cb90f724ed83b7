#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "face/face_model.h"
#include "face/landmarks.h"
#include "face/rig_data.h"
#include "face/wrinkles.h"
#include "facs/au_frame.h"

namespace mien {

// The seed's AU rig bound to one head: built once from a FaceModel, its landmarks and RigData,
// immutable afterwards, and shared by any number of deform() calls (face/face_rig_deform.h),
// also from several threads.
//
// What is precomputed (FaceRig::build): the landmark-normalised face frame; for every linear
// term the vertices where φ ≥ kSupportThreshold with their displacement basis ψ(v)·φ(v) in model
// units; for the non-linear AUs the per-vertex jaw, lid and neck weights and lid closure angles.
// Per frame only active AUs are touched.
struct FaceRig {
    // φ below this (face units of displacement per unit intensity) is left out of the sparse
    // lists: 1e-5 face units is 0.63 µm on a 63 mm interocular distance.
    static constexpr float kSupportThreshold = 1e-5f;

    struct Entry {  // one vertex of one linear term: p += τ · basis
        std::uint32_t vertex;
        glm::vec3 basis;  // model units per unit intensity
    };
    struct SparseTerm {
        int slot = 0;  // AU slot in the catalogue
        RigSide side = RigSide::both;
        int part = 0;
        std::uint32_t first = 0, count = 0;  // range in `entries`
    };
    struct Weighted {  // a vertex with a weight (jaw, neck)
        std::uint32_t vertex;
        float weight;
    };
    struct LidVertex {
        std::uint32_t vertex;
        float angle;   // radians of rotation at closure 1 (sign included: + moves it down)
        float weight;  // 0..1, for the lift of a closing upper lid
    };
    // The lid margins as measured on the skin's eye opening (its boundary edges), tabulated by
    // the angle from the frame's X axis about the eye centre: the elevation (radians, in the
    // frame's YZ plane) of the upper and the lower margin. Lid AUs turn each lid point by the
    // gap between the two margins at its angle, so the lids meet everywhere, corners included.
    static constexpr int kMarginBins = 48;
    struct LidMargins {
        bool measured = false;  // false: the skin has no eye opening; landmarks are used instead
        std::array<float, kMarginBins> upper{}, lower{};
    };
    struct GuardedVertex {  // a skin vertex the eyeball guard watches (face/eyeball_guard.h)
        std::uint32_t vertex;
        float rest_radius;  // model units from the eye centre, at rest
    };
    struct Eye {
        int part = -1;           // eyeball part, -1 if the model has none
        glm::vec3 centre{0.0f};  // model units
        LidMargins margins;
        std::vector<LidVertex> upper, lower;  // skin vertices of the lids
        // The sphere the linear terms may not push skin into: the eyeball's outer radius (its
        // farthest vertex from `centre`, the cornea) plus kEyeballGuardClearance, model units;
        // 0 when the model has no eyeball. `guarded`: the skin within kEyeballGuardReach of
        // `centre` and nearer this eye than the other.
        float guard_radius = 0.0f;
        std::vector<GuardedVertex> guarded;
    };

    FaceFrame frame;
    FaceLandmarks landmarks;        // model units
    FaceLandmarks frame_landmarks;  // face units
    RigData data;

    // The model's parts at rest (positions, normals, triangles), so a rig stands alone.
    std::vector<std::vector<glm::vec3>> rest_positions;
    std::vector<std::vector<glm::vec3>> rest_normals;
    std::vector<std::vector<std::uint32_t>> indices;
    std::vector<PartKind> kinds;
    int skin_part = -1, tongue_part = -1;

    std::vector<SparseTerm> terms;
    std::vector<Entry> entries;
    std::vector<std::vector<Weighted>> jaw;  // per part
    std::vector<std::vector<float>> neck;    // per part: head-motion weight (empty = all 1)
    std::array<Eye, 2> eyes;                 // [0] subject's left, [1] right
    WrinkleRig wrinkles;                     // what the AUs crease (face/wrinkles.h)

    // With mien's own wrinkles (assets/face/wrinkles.txt), or the ones given.
    static FaceRig build(const FaceModel& model, const FaceLandmarks& landmarks,
                         const RigData& data);
    static FaceRig build(const FaceModel& model, const FaceLandmarks& landmarks,
                         const RigData& data, const WrinkleData& wrinkles);
};

// What the rig's non-linear stages and masks make of one point of the head (face units), as
// FaceRig::build computes them for its vertices: for evaluating the rig at points that are not
// vertices (markers) and for fitting it (face/rig_fit.h).
struct RigPointWeights {
    std::array<float, 5> mask{};  // by RigMask: all, above_mouth, below_mouth, upper/lower lids
    float jaw = 0.0f;             // the jaw's share
    float neck = 1.0f;            // the head's share for head AUs
    struct Lid {
        float angle = 0.0f;   // radians at closure 1 (+ moves the point down)
        float weight = 0.0f;  // 0: not on this lid
    };
    std::array<std::array<Lid, 2>, 2> lids{};  // [eye: 0 left, 1 right][0 upper, 1 lower]
};

// The weights at `frame_point` (face units) of a point of a part of `kind`. Lids move the skin
// only; linear terms use the masks.
RigPointWeights rig_point_weights(const FaceRig& rig, glm::vec3 frame_point, PartKind kind);

}  // namespace mien

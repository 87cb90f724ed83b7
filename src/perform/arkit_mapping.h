#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "blend/arkit_shapes.h"
#include "face/shape_mapping.h"
#include "facs/au_frame.h"
#include "perform/bounded_least_squares.h"

namespace mien {

// The AU–shape mapping of ARKit's 52 shapes (assets/mappings/arkit.txt, compiled into mien),
// both ways: a performance's AU frames as ARKit weights (`mien tracks --arkit`) and ARKit
// weights (a Live Link Face take) as AU frames. docs/arkit.md says what survives the round trip.

// assets/mappings/arkit.txt as built into mien.
std::string_view default_arkit_mapping_text();
ShapeMappingResult default_arkit_mapping();

// A frame's ARKit weights through the mapping: shape_weights, each of the mapping's shape names
// on its ARKit shape (arkit_shape_index: ICT's browInnerUp_L and browInnerUp_R are both ARKit's
// BrowInnerUp, which takes the larger), clamped to 0..1; the rotations from AUs 51-56 and 61-64
// (live_link_rotations). Shapes the mapping names that are not ARKit's are left out.
ArkitFrame arkit_frame(const ShapeMapping& mapping, const AuFrame& frame);

// The mapping read backwards: the AU intensities (0..1) whose weights through the mapping come
// nearest a frame's, in least squares (perform/bounded_least_squares.h). Where weights cannot
// tell AUs apart, two rules choose:
// - AUs whose shapes are the same up to scale (AU25 at 0.2, AU26 at 0.5 and AU27 at 1 on
//   jawOpen) are one unknown. Its amount goes first to the members weaker than the strongest,
//   all at one intensity, up to 1 (AU25 and AU26 rise together: mien's scripts move them
//   together, docs/arkit.md), then to the strongest one after the other (of equal weights the
//   higher AU first), each up to 1: AU27 beyond jawOpen 0.7; AU46 (a wink) before AU43.
// - Of AUs that explain the same weights otherwise, one that moves both sides (AU45, a blink, on
//   eyeBlinkLeft and eyeBlinkRight) is used before ones that move one side (AU43 L and AU43 R):
//   a tiny ridge on each unknown, 10,000 times dearer for a one-sided one.
class ArkitSolver {
  public:
    explicit ArkitSolver(const ShapeMapping& mapping);

    // The AUs of a frame's weights; with `eye_shapes` false the eyes' look shapes are not read
    // (a take's eye rotations give AUs 61-64 instead). `warm`, when given, carries the solve's
    // unknowns from one frame to the next (empty at the first): the answer is the same, found in
    // fewer steps.
    AuFrame solve(const ArkitFrame& frame, bool eye_shapes = true,
                  std::vector<double>* warm = nullptr) const;

    // The ARKit shapes some AU of the mapping drives, and the AUs the shapes can give.
    const std::array<bool, kArkitShapeCount>& read_shapes() const { return read_shapes_; }
    std::vector<int> aus() const;

  private:
    struct Member {
        int au = 0;
        Side side = Side::both;
        double scale = 1;  // its column is scale × the group's direction
    };
    struct Group {
        std::vector<Member> members;                       // gentlest first
        std::array<double, kArkitShapeCount> direction{};  // unit length
        bool eyes = false;                                 // every member an AU of 61-64
        bool one_sided = true;  // every shape it moves is a Left one, or every one a Right
    };
    std::vector<Group> groups_;
    BoundedLeastSquares with_eyes_, without_eyes_;  // one unknown per group
    std::array<bool, kArkitShapeCount> read_shapes_{};
};

}  // namespace mien

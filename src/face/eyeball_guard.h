#pragma once

// The eyeball guard: skin near an eye that the linear AU terms push toward the eye centre stops
// at a sphere just outside the eyeball instead of passing into it.
//
// Why: the terms are translations summed per vertex, blind to the eyeball behind the lids. AU6's
// cheek term lifts the skin below the lower lid by ~12 mm; where that skin lies over the lower
// half of the eyeball, "up" points into the ball, and at full intensity the iris showed through a
// hole in the skin below the lid. The lids' own motions (turns about the eye centre) keep each
// point's distance, so the guard runs once, after the terms are summed and before the jaw, lids,
// eyes and head move.
//
// What it does to one point: only its distance r from the eye centre changes, never its direction
// (the terms' sideways and upward motion is kept). A point may come no nearer than
//   floor = min(rest, guard)            (guard = the eyeball's outer radius plus a clearance),
// so skin that lies inside `guard` at rest (the lid margin's tucked-in underside) can move out but
// not further in, and no point is moved at rest. The stop is soft over `knee` (C¹: the distance
// follows the terms until `floor + knee`, then approaches `floor` exponentially), so the skin
// bunches against the eyeball smoothly rather than creasing along the sphere; where a point's
// room `rest − floor` is smaller than `knee`, the knee shrinks to the room.
//
// A template so that the rig (float, model units) and the rig fit (Ceres jets, face units) apply
// the same function; all three lengths must be in the units of r.

#include <cmath>

namespace mien {

template <typename T>
T guarded_radius(const T& r, double rest, double guard, double knee) {
    using std::exp;
    const double floor = rest < guard ? rest : guard;
    const double room = rest - floor;
    const double soft = room < knee ? room : knee;
    if (r >= T(floor + soft))
        return r;
    if (soft <= 0.0)
        return T(floor);
    return T(floor) + soft * exp((r - T(floor)) / soft - 1.0);
}

// The guard's sizes in face units (one unit = the interocular distance, 63 mm on mien's head):
// 0.6 mm of clearance beyond the eyeball (the default head's lids lie 0.8 mm outside its cornea),
// a 1 mm knee, and the reach: skin farther than this from an eye centre at rest is not guarded
// (the terms would have to move it over 15 mm toward the eye to reach the ball).
inline constexpr float kEyeballGuardClearance = 0.010f;
inline constexpr float kEyeballGuardKnee = 0.016f;
inline constexpr float kEyeballGuardReach = 0.50f;

}  // namespace mien

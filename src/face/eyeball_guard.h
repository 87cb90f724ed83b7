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
// (the terms' sideways and upward motion is kept). A point that lies outside the guard sphere at
// rest (guard = the eyeball's outer radius plus a clearance) may come no nearer than `guard`.
// Skin that lies inside it at rest, behind the lids (the lid margin's tucked-in underside, hidden
// whatever it does), may come in as far again as it lies inside, so the floor is continuous
// across the lid and no point is moved at rest:
//   floor = guard                      where rest >= guard,
//   floor = max(0, 2 * rest - guard)   where rest < guard.
// (A floor of `rest` there clamped the Gaussian tails, hundredths of a millimetre, that every term
// leaves on the lids.)
//
// The stop is hard, as a contact is: skin that would pass into the ball lies on the guard sphere,
// and skin that does not reach it moves exactly as the terms say, so the linear AUs stay linear
// wherever they leave the eyeball alone (the glTF export's morph targets rely on that). A soft
// stop (C1 over a millimetre) was tried first: it bent every inward motion of the lids, whose skin
// lies within a millimetre of the guard at rest, and made mixtures of linear AUs inexact by 0.3 mm.
//
// A template so that the rig (float, model units) and the rig fit (Ceres jets, face units) apply
// the same function; the lengths must be in the units of r.

namespace mien {

template <typename T>
T guarded_radius(const T& r, double rest, double guard) {
    const double inside = 2.0 * rest - guard;
    const double floor = rest >= guard ? guard : inside > 0.0 ? inside : 0.0;
    return r < T(floor) ? T(floor) : r;
}

// The guard's sizes in face units (one unit = the interocular distance, 63 mm on mien's head):
// 0.3 mm of clearance beyond the eyeball's outer radius (the default head's lids lie 0.8 mm
// outside its cornea), and the reach: skin farther than this from an eye centre at rest is not
// guarded (the terms would have to move it over 15 mm toward the eye to reach the ball).
inline constexpr float kEyeballGuardClearance = 0.005f;
inline constexpr float kEyeballGuardReach = 0.50f;

}  // namespace mien

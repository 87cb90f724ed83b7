#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "face/rig_data.h"

// A linear term's direction ψ at its centre, and back: the rig editor turns a term by a handle
// on its direction and writes the angles it then has.
namespace mien {

// The unit direction the term's angles α, β give at its centre (face frame: x to the subject's
// left, y up, z out of the face): (cos α cos β, sin β, sin α cos β).
glm::vec3 term_centre_direction(const LinearTerm& term);

// The angles α, β (radians) of a direction; its length does not matter. β lies in [-π/2, π/2],
// α in (-π, π]; a direction straight up or down keeps `keep_alpha`, which it does not decide.
glm::vec2 angles_of_direction(glm::vec3 direction, float keep_alpha = 0.0f);

}  // namespace mien

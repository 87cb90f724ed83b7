#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "face/face_model.h"

// Where the picture is taken from. All lengths in metres, in the face frame (+Y up, +X the
// subject's left, the face looks down +Z). No OpenGL here.
namespace mien {

// An axis-aligned box; empty when min > max.
struct Bounds {
    glm::vec3 min{1e30f};
    glm::vec3 max{-1e30f};

    void add(const glm::vec3& p);
    bool empty() const { return min.x > max.x; }
    glm::vec3 centre() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return empty() ? glm::vec3(0.0f) : max - min; }
    float radius() const;  // half the diagonal
    // Corner i of the eight (bit 0: max x, bit 1: max y, bit 2: max z).
    glm::vec3 corner(int i) const {
        return {(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
    }
};

// The camera presets, named after the side of the subject's face the camera sees:
// three_quarter_left shows the subject's left cheek (on the right of the picture).
enum class ViewPreset {
    front,
    three_quarter_left,
    three_quarter_right,
    profile_left,
    profile_right
};

// "front", "3q" (= 3q-left), "3q-left", "3q-right", "profile" (= profile-left), "profile-left",
// "profile-right"; nullopt for anything else.
std::optional<ViewPreset> parse_view_preset(std::string_view name);
std::string_view view_preset_name(ViewPreset view);
std::vector<std::string> view_preset_names();  // for usage text and "did you mean"

// The unit direction from the head toward the camera of `view` (model coordinates: the face looks
// down +Z), for turning the eyes to it (face/gaze.h).
glm::vec3 towards_camera(ViewPreset view);

// A perspective camera.
struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 1.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float vertical_fov = 0.38f;  // radians (about 22 degrees: a portrait lens)
    float near_plane = 0.01f;    // metres
    float far_plane = 10.0f;

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;  // aspect = width / height
    glm::vec3 forward() const;                 // unit, from eye to target

    friend bool operator==(const Camera&, const Camera&) = default;
};

// The box to frame for a head: every part's box; when the model has eyes it is cut to about a
// head's size around them (a whole-body model like MakeHuman's is framed at the head).
Bounds head_bounds(const FaceModel& model, const Pose& pose);

// A camera for `view` that fits `bounds` into a picture of the given aspect with a margin
// (fraction of the picture left free on each side).
Camera frame_view(const Bounds& bounds, ViewPreset view, float aspect, float margin = 0.08f);

}  // namespace mien

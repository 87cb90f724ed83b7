#include "render/camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace mien {
namespace {

struct PresetInfo {
    ViewPreset view;
    std::string_view name;
    float yaw_degrees;  // camera position around the head, towards +X (the subject's left)
};

constexpr std::array<PresetInfo, 5> kPresets = {{
    {ViewPreset::front, "front", 0.0f},
    {ViewPreset::three_quarter_left, "3q-left", 40.0f},
    {ViewPreset::three_quarter_right, "3q-right", -40.0f},
    {ViewPreset::profile_left, "profile-left", 90.0f},
    {ViewPreset::profile_right, "profile-right", -90.0f},
}};

// Portraits are taken from a little above eye level.
constexpr float kElevationDegrees = 4.0f;

}  // namespace

void Bounds::add(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}

float Bounds::radius() const {
    return empty() ? 0.0f : glm::length(max - min) * 0.5f;
}

std::optional<ViewPreset> parse_view_preset(std::string_view name) {
    if (name == "3q")
        return ViewPreset::three_quarter_left;
    if (name == "profile")
        return ViewPreset::profile_left;
    for (const PresetInfo& p : kPresets) {
        if (p.name == name)
            return p.view;
    }
    return std::nullopt;
}

std::string_view view_preset_name(ViewPreset view) {
    for (const PresetInfo& p : kPresets) {
        if (p.view == view)
            return p.name;
    }
    return "front";
}

std::vector<std::string> view_preset_names() {
    std::vector<std::string> names = {"front", "3q"};
    for (const PresetInfo& p : kPresets) {
        if (p.view != ViewPreset::front)
            names.emplace_back(p.name);
    }
    names.insert(names.begin() + 4, "profile");
    return names;
}

glm::mat4 Camera::view() const {
    return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(vertical_fov, aspect, near_plane, far_plane);
}

glm::vec3 Camera::forward() const {
    return glm::normalize(target - eye);
}

Bounds head_bounds(const FaceModel& model, const Pose& pose) {
    Bounds all, eyes[2];
    for (std::size_t i = 0; i < model.parts.size() && i < pose.positions.size(); ++i) {
        const PartKind kind = model.parts[i].kind;
        for (const glm::vec3& p : pose.positions[i]) {
            all.add(p);
            if (kind == PartKind::eye_left)
                eyes[0].add(p);
            if (kind == PartKind::eye_right)
                eyes[1].add(p);
        }
    }
    if (eyes[0].empty() || eyes[1].empty())
        return all;
    const glm::vec3 centre = (eyes[0].centre() + eyes[1].centre()) * 0.5f;
    const float d = glm::length(eyes[0].centre() - eyes[1].centre());
    if (d <= 0.0f)
        return all;
    // Head proportions in eye distances (about 63 mm): 2.4 wide without the ears, chin 1.9
    // below the eyes, crown 1.8 above, nose tip 0.6 in front of the eyeballs' centres, back of
    // the head 2.8 behind them. A little room is added on every side.
    Bounds head;
    head.min = centre + d * glm::vec3(-1.5f, -2.2f, -3.0f);
    head.max = centre + d * glm::vec3(1.5f, 2.0f, 1.0f);
    Bounds cut;
    cut.min = glm::max(all.min, head.min);
    cut.max = glm::min(all.max, head.max);
    return cut.empty() ? all : cut;
}

glm::vec3 towards_camera(ViewPreset view) {
    float yaw = 0.0f;
    for (const PresetInfo& p : kPresets) {
        if (p.view == view)
            yaw = glm::radians(p.yaw_degrees);
    }
    const float elevation = glm::radians(kElevationDegrees);
    return {std::sin(yaw) * std::cos(elevation), std::sin(elevation),
            std::cos(yaw) * std::cos(elevation)};
}

Camera frame_view(const Bounds& bounds, ViewPreset view, float aspect, float margin) {
    Camera camera;
    const glm::vec3 towards_camera = mien::towards_camera(view);
    const glm::vec3 target = bounds.empty() ? glm::vec3(0.0f) : bounds.centre();
    const glm::vec3 forward = -towards_camera;
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 up = glm::cross(right, forward);

    const float tan_v = std::tan(camera.vertical_fov * 0.5f) * (1.0f - 2.0f * margin);
    const float tan_h = tan_v * aspect;
    float distance = 0.0f;
    if (!bounds.empty()) {
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 r = bounds.corner(corner) - target;
            const float z = glm::dot(r, towards_camera);
            distance = std::max({distance, z + std::abs(glm::dot(r, right)) / tan_h,
                                 z + std::abs(glm::dot(r, up)) / tan_v});
        }
    }
    if (distance <= 0.0f)
        distance = 1.0f;
    camera.target = target;
    camera.eye = target + towards_camera * distance;
    camera.up = up;
    const float reach = std::max(bounds.radius(), 1e-3f);
    camera.near_plane = std::max(distance - reach * 1.5f, distance * 0.02f);
    camera.far_plane = distance + reach * 1.5f;
    return camera;
}

}  // namespace mien

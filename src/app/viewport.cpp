#include "app/viewport.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace mien {

Camera viewport_camera(const PlayerState& state, const Bounds& framing, float aspect) {
    Camera camera = frame_view(framing, state.preset, aspect);
    // Orbit the preset's eye about the target, then dolly and pan.
    const glm::vec3 target = camera.target;
    glm::vec3 offset = camera.eye - target;
    const glm::mat4 yaw = glm::rotate(glm::mat4(1.0f), state.orbit.yaw, glm::vec3(0, 1, 0));
    offset = glm::vec3(yaw * glm::vec4(offset, 0.0f));
    const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), offset));
    const glm::mat4 pitch = glm::rotate(glm::mat4(1.0f), -state.orbit.pitch, right);
    offset = glm::vec3(pitch * glm::vec4(offset, 0.0f)) * state.orbit.distance;
    const glm::vec3 up = glm::normalize(glm::cross(offset, right));
    const glm::vec3 pan = right * state.orbit.pan.x + up * state.orbit.pan.y;
    camera.target = target + pan;
    camera.eye = target + offset + pan;
    camera.up = up;
    return camera;
}

void handle_viewport_input(PlayerState& state) {
    ImGuiIO& io = ImGui::GetIO();
    // Over a panel, ImGui owns the mouse; elsewhere the pointer is over the face.
    if (io.WantCaptureMouse || state.viewport_mouse_taken)
        return;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        state.orbit.yaw -= io.MouseDelta.x * 0.01f;
        state.orbit.pitch = std::clamp(state.orbit.pitch + io.MouseDelta.y * 0.01f, -1.3f, 1.3f);
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
        ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
        const float scale = 0.0006f * state.orbit.distance;
        state.orbit.pan.x -= io.MouseDelta.x * scale;
        state.orbit.pan.y += io.MouseDelta.y * scale;
    }
    if (io.MouseWheel != 0.0f) {
        state.orbit.distance =
            std::clamp(state.orbit.distance * std::pow(0.9f, io.MouseWheel), 0.25f, 4.0f);
    }
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left))
        state.orbit.reset();
}

}  // namespace mien

#pragma once

#include <glm/vec3.hpp>

#include "render/camera.h"

// The studio: three directional lights and a soft sky. No OpenGL here.
namespace mien {

struct DirectionalLight {
    glm::vec3 towards_light{0.0f, 0.0f, 1.0f};  // unit vector from the subject to the light
    glm::vec3 colour{1.0f};                     // linear RGB
    float intensity = 1.0f;                     // radiance scale; the key is about 3

    friend bool operator==(const DirectionalLight&, const DirectionalLight&) = default;
};

struct Lights {
    DirectionalLight key;                // the main light; the only one that casts shadows
    DirectionalLight fill;               // softens the key's shadows from the other side
    DirectionalLight rim;                // from behind, outlines the head against the background
    glm::vec3 sky{0.10f, 0.11f, 0.13f};  // ambient light from above (linear RGB)
    glm::vec3 ground{0.05f, 0.04f, 0.035f};  // ambient light from below
    float exposure = 1.0f;

    friend bool operator==(const Lights&, const Lights&) = default;
};

// A portrait setup placed relative to the camera, so every view is lit the same way: the key
// high on the camera's left (warm), the fill low on its right (cool), the rim behind on the right.
Lights studio_lights(const Camera& camera);

// A background: a vertical gradient, sRGB 0..1.
struct Background {
    glm::vec3 top{0.34f, 0.37f, 0.42f};
    glm::vec3 bottom{0.13f, 0.14f, 0.16f};

    friend bool operator==(const Background&, const Background&) = default;
};

}  // namespace mien

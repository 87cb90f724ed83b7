#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "facs/au_frame.h"

namespace mien {

// Apple's 52 ARKit face blend shapes (ARFaceAnchor.BlendShapeLocation) as Live Link Face names
// its CSV columns: Unreal's EARFaceBlendShape order and spelling ("EyeBlinkLeft", ..., "JawOpen",
// ..., "TongueOut"). ICT FaceKit and mien's mapping files write the same shapes with _L/_R
// ("eyeBlink_L"), Apple's Swift API as "eyeBlinkLeft"; arkit_shape_index reads all three, so
// names are translated in this one place.
inline constexpr std::size_t kArkitShapeCount = 52;
std::span<const std::string_view, kArkitShapeCount> arkit_shape_names();

// Live Link Face's nine rotation columns after the shapes, in its order (BlendShapeCount 61):
// HeadYaw, HeadPitch, HeadRoll, LeftEyeYaw, LeftEyePitch, LeftEyeRoll, RightEyeYaw,
// RightEyePitch, RightEyeRoll.
inline constexpr std::size_t kLiveLinkRotationCount = 9;
std::span<const std::string_view, kLiveLinkRotationCount> live_link_rotation_names();

// The index of a shape in arkit_shape_names(): "EyeBlinkLeft", "eyeBlinkLeft", "eyeBlink_L" and
// "eyeblinkleft" are the same shape (case and the _L/_R spelling do not matter); nullopt for
// names that are no ARKit shape.
std::optional<std::size_t> arkit_shape_index(std::string_view name);
// The index of a rotation column by name (any case), or nullopt.
std::optional<std::size_t> live_link_rotation_index(std::string_view name);

// One frame in ARKit's terms: each shape's weight (0..1) and the nine rotations (radians).
// The rotations' signs are mien's (Live Link Face documents none; docs/arkit.md):
//   HeadYaw > 0 the head turned toward the subject's left (AU51), HeadPitch > 0 down (AU54),
//   HeadRoll > 0 tilted toward the left shoulder (AU55); an eye's Yaw > 0 toward the subject's
//   left (AU61), its Pitch > 0 down (AU64); the eyes' Roll is always 0.
struct ArkitFrame {
    std::array<float, kArkitShapeCount> shapes{};
    std::array<float, kLiveLinkRotationCount> rotations{};
};

// The rotations of a frame's head and eye AUs (51-56, 61-64) at the angles of
// blend/au_capture.h (the default rig's), and the AUs of such rotations (each AU 0..1, beyond
// the angle of intensity 1 held at 1). The eyes' AUs are the mean of the two eyes.
std::array<float, kLiveLinkRotationCount> live_link_rotations(const AuFrame& frame);
void set_rotation_aus(const std::array<float, kLiveLinkRotationCount>& rotations, bool head,
                      bool eyes, AuFrame& frame);

}  // namespace mien

#include "blend/arkit_shapes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "blend/au_capture.h"

namespace mien {
namespace {

constexpr double kPi = 3.14159265358979323846;

double radians(double degrees) {
    return degrees * kPi / 180.0;
}

// Live Link Face's header, shapes (github.com/JimWest/PyLiveLinkFace and the Blender add-ons
// reading its takes agree on it).
constexpr std::array<std::string_view, kArkitShapeCount> kShapes = {
    "EyeBlinkLeft",
    "EyeLookDownLeft",
    "EyeLookInLeft",
    "EyeLookOutLeft",
    "EyeLookUpLeft",
    "EyeSquintLeft",
    "EyeWideLeft",
    "EyeBlinkRight",
    "EyeLookDownRight",
    "EyeLookInRight",
    "EyeLookOutRight",
    "EyeLookUpRight",
    "EyeSquintRight",
    "EyeWideRight",
    "JawForward",
    "JawRight",
    "JawLeft",
    "JawOpen",
    "MouthClose",
    "MouthFunnel",
    "MouthPucker",
    "MouthRight",
    "MouthLeft",
    "MouthSmileLeft",
    "MouthSmileRight",
    "MouthFrownLeft",
    "MouthFrownRight",
    "MouthDimpleLeft",
    "MouthDimpleRight",
    "MouthStretchLeft",
    "MouthStretchRight",
    "MouthRollLower",
    "MouthRollUpper",
    "MouthShrugLower",
    "MouthShrugUpper",
    "MouthPressLeft",
    "MouthPressRight",
    "MouthLowerDownLeft",
    "MouthLowerDownRight",
    "MouthUpperUpLeft",
    "MouthUpperUpRight",
    "BrowDownLeft",
    "BrowDownRight",
    "BrowInnerUp",
    "BrowOuterUpLeft",
    "BrowOuterUpRight",
    "CheekPuff",
    "CheekSquintLeft",
    "CheekSquintRight",
    "NoseSneerLeft",
    "NoseSneerRight",
    "TongueOut",
};

constexpr std::array<std::string_view, kLiveLinkRotationCount> kRotations = {
    "HeadYaw",     "HeadPitch",   "HeadRoll",      "LeftEyeYaw",   "LeftEyePitch",
    "LeftEyeRoll", "RightEyeYaw", "RightEyePitch", "RightEyeRoll",
};

std::string lower(std::string_view text) {
    std::string out(text);
    for (char& c : out)
        c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c;
    return out;
}

// "eyeBlink_L" -> "eyeblinkleft": the spelling every name is compared in.
std::string canonical(std::string_view name) {
    std::string out = lower(name);
    if (out.size() > 2 && out[out.size() - 2] == '_') {
        const char side = out.back();
        if (side == 'l' || side == 'r') {
            out.resize(out.size() - 2);
            out += side == 'l' ? "left" : "right";
        }
    }
    return out;
}

bool ends_with(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

float clamped(double value) {
    return static_cast<float>(std::clamp(value, 0.0, 1.0));
}

}  // namespace

std::span<const std::string_view, kArkitShapeCount> arkit_shape_names() {
    return kShapes;
}

std::span<const std::string_view, kLiveLinkRotationCount> live_link_rotation_names() {
    return kRotations;
}

std::optional<std::size_t> arkit_shape_index(std::string_view name) {
    const std::string wanted = canonical(name);
    for (std::size_t i = 0; i < kShapes.size(); ++i) {
        if (lower(kShapes[i]) == wanted)
            return i;
    }
    // ICT FaceKit sculpts some of ARKit's midline shapes per side (browInnerUp_L, cheekPuff_R):
    // both sides are ARKit's one shape.
    for (std::string_view side : {std::string_view("left"), std::string_view("right")}) {
        if (!ends_with(wanted, side))
            continue;
        const std::string midline = wanted.substr(0, wanted.size() - side.size());
        for (std::size_t i = 0; i < kShapes.size(); ++i) {
            if (lower(kShapes[i]) == midline)
                return i;
        }
    }
    return std::nullopt;
}

std::optional<std::size_t> live_link_rotation_index(std::string_view name) {
    const std::string wanted = lower(name);
    for (std::size_t i = 0; i < kRotations.size(); ++i) {
        if (lower(kRotations[i]) == wanted)
            return i;
    }
    return std::nullopt;
}

std::array<float, kLiveLinkRotationCount> live_link_rotations(const AuFrame& frame) {
    const auto angle = [&](int positive, int negative, double degrees) {
        return static_cast<float>(
            (frame.get(positive, Side::both) - frame.get(negative, Side::both)) * radians(degrees));
    };
    std::array<float, kLiveLinkRotationCount> out{};
    out[0] = angle(51, 52, kHeadYawDegrees);
    out[1] = angle(54, 53, kHeadPitchDegrees);
    out[2] = angle(55, 56, kHeadRollDegrees);
    const float eye_yaw = angle(61, 62, kEyeYawDegrees);
    const float eye_pitch = angle(64, 63, kEyePitchDegrees);
    out[3] = out[6] = eye_yaw;
    out[4] = out[7] = eye_pitch;
    return out;
}

void set_rotation_aus(const std::array<float, kLiveLinkRotationCount>& rotations, bool head,
                      bool eyes, AuFrame& frame) {
    const auto split = [&](double angle, double degrees, int positive, int negative) {
        const double unit = angle / radians(degrees);
        frame.set(positive, Side::both, clamped(unit));
        frame.set(negative, Side::both, clamped(-unit));
    };
    if (head) {
        split(rotations[0], kHeadYawDegrees, 51, 52);
        split(rotations[1], kHeadPitchDegrees, 54, 53);
        split(rotations[2], kHeadRollDegrees, 55, 56);
    }
    if (eyes) {
        split((rotations[3] + rotations[6]) / 2.0, kEyeYawDegrees, 61, 62);
        split((rotations[4] + rotations[7]) / 2.0, kEyePitchDegrees, 64, 63);
    }
}

}  // namespace mien

#include "face/rig_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <vector>

namespace mien {
namespace {

constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;

// Enough digits to keep a fit's numbers (face units are about 63 mm: 1e-4 is 6 µm), no more.
std::string number(float v, int significant = 4) {
    if (std::fabs(v) < 5e-7f)
        v = 0.0f;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*g", significant, static_cast<double>(v));
    return buffer;
}
std::string degrees(float radians) {
    char buffer[32];
    float d = radians / kDegree;
    if (std::fabs(d) < 0.005f)
        d = 0.0f;
    std::snprintf(buffer, sizeof buffer, "%.2f", static_cast<double>(d));
    std::string s = buffer;
    // 82.00 → 82, 82.50 → 82.5
    while (s.find('.') != std::string::npos && (s.back() == '0' || s.back() == '.')) {
        const bool dot = s.back() == '.';
        s.pop_back();
        if (dot)
            break;
    }
    return s == "-0" ? "0" : s;
}
std::string vec(glm::vec3 v, int significant = 4) {
    return number(v.x, significant) + " " + number(v.y, significant) + " " +
           number(v.z, significant);
}
bool diagonal(const glm::mat3& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (r != c && m[c][r] != 0.0f)
                return false;
    return true;
}

}  // namespace

const char* rig_side_word(const LinearTerm& t) {
    if (t.mirrored)
        return "mirror";
    switch (t.side) {
        case RigSide::left:
            return "left";
        case RigSide::right:
            return "right";
        case RigSide::both:
            return "both";
    }
    return "both";
}

glm::vec3 term_radii(const LinearTerm& t) {
    return {1.0f / std::sqrt(std::max(1e-12f, t.precision[0][0])),
            1.0f / std::sqrt(std::max(1e-12f, t.precision[1][1])),
            1.0f / std::sqrt(std::max(1e-12f, t.precision[2][2]))};
}

std::string rig_statement(const LinearTerm& t) {
    if (t.mirror_copy)
        return {};
    std::string s =
        "term " + std::to_string(t.au) + " " + rig_side_word(t) + " centre " + vec(t.centre) + "  ";
    if (diagonal(t.precision)) {
        s += "radii " + vec(term_radii(t));
    } else {
        s += "precision";
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                s += " " + number(t.precision[c][r], 5);
    }
    s += "  scale " + number(t.scale) + "  angles " + degrees(t.angles.x) + " " +
         degrees(t.angles.y);
    if (t.gradient != glm::mat2x3(0.0f)) {
        s += "  gradient";
        for (int k = 0; k < 2; ++k)
            for (int a = 0; a < 3; ++a)
                s += " " + degrees(t.gradient[k][a]);
    }
    static constexpr const char* kMasks[] = {"all", "above_mouth", "below_mouth", "upper_lids",
                                             "lower_lids"};
    if (t.mask != RigMask::all)
        s += std::string("  mask ") + kMasks[static_cast<int>(t.mask)];
    if (t.part == PartKind::tongue)
        s += "  part tongue";
    return s;
}

std::string rig_statement(const JawMotion& m) {
    std::string s = "jaw " + std::to_string(m.au);
    if (m.rotation != 0.0f)
        s += " rotate " + degrees(m.rotation);
    if (m.translation != glm::vec3(0.0f) || m.rotation == 0.0f)
        s += " translate " + vec(m.translation, 3);
    return s;
}

std::string rig_statement(const LidMotion& m) {
    std::string s = "lid " + std::to_string(m.au);
    if (m.upper != 0.0f || m.lower == 0.0f)
        s += " upper " + number(m.upper, 3);
    if (m.lower != 0.0f)
        s += " lower " + number(m.lower, 3);
    return s;
}

std::string rig_statement(const EyeMotion& m) {
    std::string s = "eye " + std::to_string(m.au);
    if (m.yaw != 0.0f || m.pitch == 0.0f)
        s += " yaw " + degrees(m.yaw);
    if (m.pitch != 0.0f)
        s += " pitch " + degrees(m.pitch);
    return s;
}

std::string rig_statement(const HeadMotion& m) {
    std::string s = "head " + std::to_string(m.au);
    if (m.yaw != 0.0f)
        s += " yaw " + degrees(m.yaw);
    if (m.pitch != 0.0f)
        s += " pitch " + degrees(m.pitch);
    if (m.roll != 0.0f)
        s += " roll " + degrees(m.roll);
    if (m.translation != glm::vec3(0.0f) || (m.yaw == 0.0f && m.pitch == 0.0f && m.roll == 0.0f))
        s += " translate " + vec(m.translation, 3);
    return s;
}

std::string rig_statement(const TongueMotion& m) {
    std::string s = "tongue " + std::to_string(m.au);
    if (m.translation != glm::vec3(0.0f) || m.jaw_opening == 0.0f)
        s += " translate " + vec(m.translation, 3);
    if (m.jaw_opening != 0.0f)
        s += " jaw " + degrees(m.jaw_opening);
    return s;
}

namespace {

// The statements of one AU in file order: (line, text) for `data`'s statements of that AU.
std::vector<std::pair<int, std::string>> au_statements(const RigData& data, int au) {
    std::vector<std::pair<int, std::string>> out;
    for (const LinearTerm& t : data.terms)
        if (t.au == au && !t.mirror_copy)
            out.emplace_back(t.line, rig_statement(t));
    for (const JawMotion& m : data.jaw)
        if (m.au == au)
            out.emplace_back(m.line, rig_statement(m));
    for (const LidMotion& m : data.lids)
        if (m.au == au)
            out.emplace_back(m.line, rig_statement(m));
    for (const EyeMotion& m : data.eyes)
        if (m.au == au)
            out.emplace_back(m.line, rig_statement(m));
    // Head and tongue motions are not fitted; they keep their lines (see replace_au_statements).
    std::stable_sort(out.begin(), out.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    return out;
}

}  // namespace

std::string replace_au_statements(std::string_view text, const RigData& original,
                                  const RigData& fitted, std::span<const int> aus) {
    std::map<int, std::string> replacement;  // line number → new statement
    for (int au : aus) {
        auto before = au_statements(original, au);
        auto after = au_statements(fitted, au);
        if (before.size() != after.size())
            continue;
        // `fitted` may be a copy of `original` whose lines are kept; match by order either way.
        std::stable_sort(after.begin(), after.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        for (std::size_t k = 0; k < before.size(); ++k)
            if (before[k].first > 0)
                replacement[before[k].first] = after[k].second;
    }
    std::string out;
    std::size_t offset = 0;
    int line = 0;
    while (offset <= text.size()) {
        std::size_t end = text.find('\n', offset);
        const bool last = end == std::string_view::npos;
        if (last)
            end = text.size();
        ++line;
        const auto it = replacement.find(line);
        out +=
            it != replacement.end() ? it->second : std::string(text.substr(offset, end - offset));
        if (last)
            break;
        out += '\n';
        offset = end + 1;
    }
    return out;
}

}  // namespace mien

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "app/panels.h"
#include "facs/action_unit.h"

namespace mien {
namespace {

constexpr std::array<FaceRegion, 4> kTimelineRegions{FaceRegion::upper_face, FaceRegion::lower_face,
                                                     FaceRegion::eyes, FaceRegion::head};
constexpr std::array<ImU32, 4> kTimelineColours{
    IM_COL32(90, 140, 220, 255), IM_COL32(220, 120, 90, 255), IM_COL32(110, 190, 120, 255),
    IM_COL32(180, 130, 210, 255)};

// Text cut at `clip` (x0, y0, x1, y1) by ImGui on the CPU: a clip rectangle pushed per label
// would make a draw call of every word and block.
void clipped_text(ImDrawList& draw, ImVec2 at, ImU32 colour, const std::string& text,
                  const ImVec4& clip) {
    draw.AddText(ImGui::GetFont(), ImGui::GetFontSize(), at, colour, text.data(),
                 text.data() + text.size(), 0.0f, &clip);
}

}  // namespace

// Words along the top, then one lane per region with the expression instances as labelled
// blocks (their envelope drawn inside), then the curves of the chosen AUs; the playhead over all.
void TimelinePanel::draw(PlayerState& state) {
    const PerformResult* file = state.session.performance();
    ImGui::BeginChild("timeline scroll", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const double duration = state.session.duration().count();
    const float label_width = 80.0f;
    const float width = label_width + static_cast<float>(duration) * pixels_per_second + 40.0f;
    const float word_lane = 22.0f, lane = 20.0f, curve_height = 44.0f;
    const float height = word_lane + lane * kTimelineRegions.size() + curve_height + 8.0f;
    ImGui::InvisibleButton("timeline",
                           ImVec2(std::max(width, ImGui::GetContentRegionAvail().x), height));
    const bool hovered = ImGui::IsItemHovered();
    auto x_of = [&](double t) {
        return origin.x + label_width + static_cast<float>(t) * pixels_per_second;
    };
    // Only what is in view is drawn: a long script has thousands of words, and every vertex ImGui
    // emits costs llvmpipe time even when the scissor throws its pixels away.
    const float clip_left = ImGui::GetWindowPos().x,
                clip_right = clip_left + ImGui::GetWindowWidth();
    auto in_view = [&](float a, float b) { return b >= clip_left && a <= clip_right; };

    if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        const double t = (ImGui::GetIO().MousePos.x - origin.x - label_width) / pixels_per_second;
        state.seek(Seconds(std::clamp(t, 0.0, duration)));
    }
    if (hovered && ImGui::GetIO().KeyCtrl && ImGui::GetIO().MouseWheel != 0.0f) {
        pixels_per_second = std::clamp(
            pixels_per_second * (ImGui::GetIO().MouseWheel > 0 ? 1.25f : 0.8f), 20.0f, 800.0f);
    }

    // Seconds ruler and words.
    for (int s = 0; s <= static_cast<int>(duration); ++s) {
        if (!in_view(x_of(s), x_of(s) + 30.0f))
            continue;
        draw->AddLine(ImVec2(x_of(s), origin.y), ImVec2(x_of(s), origin.y + height),
                      IM_COL32(255, 255, 255, 25));
        char label[16];
        std::snprintf(label, sizeof label, "%ds", s);
        draw->AddText(ImVec2(x_of(s) + 2, origin.y + height - 14), IM_COL32(160, 160, 160, 255),
                      label);
    }
    draw->AddText(ImVec2(origin.x + 4, origin.y + 3), IM_COL32(200, 200, 200, 255), "words");
    if (file) {
        for (const TimedWord& word : file->performance.timeline().words) {
            const float a = x_of(word.start.count()), b = x_of(word.end.count());
            if (!in_view(a, b))
                continue;
            draw->AddRectFilled(ImVec2(a, origin.y + 2), ImVec2(b - 1, origin.y + word_lane - 2),
                                IM_COL32(60, 60, 70, 255), 3.0f);
            clipped_text(*draw, ImVec2(a + 3, origin.y + 4), IM_COL32(235, 235, 235, 255),
                         word.text, ImVec4(a, origin.y, b - 2, origin.y + word_lane));
        }
        for (std::size_t r = 0; r < kTimelineRegions.size(); ++r) {
            const float y = origin.y + word_lane + lane * static_cast<float>(r);
            draw->AddText(ImVec2(origin.x + 4, y + 3), IM_COL32(200, 200, 200, 255),
                          std::string(region_name(kTimelineRegions[r])).c_str());
            for (const ExpressionInstance& instance : file->performance.instances()) {
                if (instance.region != kTimelineRegions[r] ||
                    instance.channel != Channel::expression)
                    continue;
                const Envelope& e = instance.envelope;
                const float a = x_of(e.start.count()), b = x_of(e.end.count());
                if (!in_view(a, b))
                    continue;
                const ImU32 colour = kTimelineColours[r];
                draw->AddRectFilled(ImVec2(a, y + 2), ImVec2(b, y + lane - 2),
                                    (colour & 0x00FFFFFF) | 0x66000000, 3.0f);
                draw->AddRectFilled(ImVec2(x_of(e.apex_start.count()), y + 2),
                                    ImVec2(x_of(e.apex_end.count()), y + lane - 2), colour, 3.0f);
                clipped_text(*draw, ImVec2(a + 3, y + 3), IM_COL32(255, 255, 255, 255),
                             instance.name, ImVec4(a, y, b - 2, y + lane));
                const ImVec2 mouse = ImGui::GetIO().MousePos;
                if (hovered && mouse.x >= a && mouse.x <= b && mouse.y >= y &&
                    mouse.y <= y + lane) {
                    ImGui::SetTooltip(
                        "%s\n%.2f s - %.2f s (apex %.2f - %.2f)\nclick: seek; double-click: show "
                        "in the script",
                        instance.name.c_str(), e.start.count(), e.end.count(), e.apex_start.count(),
                        e.apex_end.count());
                    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left))
                        state.jump_to = instance.source.begin;
                }
            }
        }
        // The chosen AUs' curves, sampled at the panel's resolution.
        const float top = origin.y + word_lane + lane * kTimelineRegions.size();
        draw->AddText(ImVec2(origin.x + 4, top + 3), IM_COL32(200, 200, 200, 255), "AU curves");
        const std::array<ImU32, 4> curve_colours{
            IM_COL32(255, 200, 80, 255), IM_COL32(120, 220, 255, 255), IM_COL32(255, 120, 160, 255),
            IM_COL32(160, 255, 140, 255)};
        if (curve_generation != state.session.sampler_generation() ||
            curve_pixels_per_second != pixels_per_second) {
            curve_generation = state.session.sampler_generation();
            curve_pixels_per_second = pixels_per_second;
            const double step = kCurveStep / pixels_per_second;
            curve_frames.clear();
            for (double t = 0.0; t <= duration + step; t += step)
                curve_frames.push_back(state.session.sample(Seconds(std::min(t, duration))));
        }
        const float first_x = x_of(0);
        for (std::size_t c = 0; c < state.plotted_aus.size() && c < curve_colours.size(); ++c) {
            curve_points.clear();
            const auto from = static_cast<std::size_t>(
                std::max(0.0f, std::floor((clip_left - first_x) / kCurveStep)));
            for (std::size_t i = from; i < curve_frames.size(); ++i) {
                const float x = first_x + kCurveStep * static_cast<float>(i);
                const float v = curve_frames[i].get(state.plotted_aus[c], Side::both);
                curve_points.emplace_back(x, top + curve_height - 2 - v * (curve_height - 6));
                if (x > clip_right)
                    break;
            }
            // One polyline per curve: ImGui joins its segments with far fewer vertices than
            // separate lines.
            if (curve_points.size() >= 2) {
                draw->AddPolyline(curve_points.data(), static_cast<int>(curve_points.size()),
                                  curve_colours[c], ImDrawFlags_None, 2.0f);
            }
            char label[16];
            std::snprintf(label, sizeof label, "AU%d", state.plotted_aus[c]);
            draw->AddText(ImVec2(origin.x + 4 + 18.0f * static_cast<float>(c) * 2.0f, top + 18),
                          curve_colours[c], label);
        }
    }
    const float playhead = x_of(state.time.count());
    draw->AddLine(ImVec2(playhead, origin.y), ImVec2(playhead, origin.y + height),
                  IM_COL32(255, 80, 60, 255), 2.0f);
    // Keep the playhead in view while playing.
    if (state.playing) {
        const float visible = ImGui::GetWindowWidth();
        const float scroll = ImGui::GetScrollX();
        const float local = playhead - origin.x;
        if (local < scroll || local > scroll + visible - 40.0f)
            ImGui::SetScrollX(std::max(0.0f, local - 100.0f));
    }
    ImGui::EndChild();
}

}  // namespace mien

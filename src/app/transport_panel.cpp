#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "app/panels.h"

namespace mien {

void TransportPanel::draw(PlayerState& state) {
    const double duration = state.session.duration().count();
    if (ImGui::Button(state.playing ? "Pause" : "Play", ImVec2(60, 0)))
        state.playing = !state.playing;
    ImGui::SameLine();
    if (ImGui::Button("|<"))
        state.seek(Seconds(0));
    ImGui::SameLine();
    if (ImGui::Button("<")) {
        state.playing = false;
        state.seek(state.time - Seconds(1.0 / 30.0));
    }
    ImGui::SameLine();
    if (ImGui::Button(">")) {
        state.playing = false;
        state.seek(state.time + Seconds(1.0 / 30.0));
    }
    ImGui::SameLine();
    if (ImGui::Button(">|"))
        state.seek(state.session.duration());
    ImGui::SameLine();
    ImGui::Checkbox("Loop", &state.loop);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    ImGui::SliderFloat("Speed", &state.speed, 0.25f, 2.0f, "%.2fx", ImGuiSliderFlags_Logarithmic);
    ImGui::SameLine();
    char clock[64];
    const double t = state.time.count();
    std::snprintf(clock, sizeof clock, "%02d:%06.3f / %02d:%06.3f", static_cast<int>(t / 60),
                  std::fmod(t, 60.0), static_cast<int>(duration / 60), std::fmod(duration, 60.0));
    ImGui::TextUnformatted(clock);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", state.sound.c_str());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-80);
    float scrub = static_cast<float>(t);
    if (ImGui::SliderFloat("##scrub", &scrub, 0.0f, static_cast<float>(duration), "")) {
        state.seek(Seconds(scrub));
    }
    ImGui::SameLine();
    if (ImGui::Button("Help (H)"))
        state.show_help = !state.show_help;
    if (state.source != PlayerState::FaceSource::performance) {
        ImGui::TextColored(
            ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "Showing %s - press Esc to return to the performance",
            state.source == PlayerState::FaceSource::preview ? state.preview_name.c_str()
                                                             : "the AU sliders");
    }
}

}  // namespace mien

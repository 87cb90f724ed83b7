#include <imgui.h>
#include <imgui_stdlib.h>

#include <array>
#include <string>

#include "app/panels.h"
#include "app/script_edits.h"
#include "facs/action_unit.h"

namespace mien {
namespace {

constexpr std::array<SliderGroup, 5> kGroups{
    SliderGroup::upper_face, SliderGroup::lower_face_linear, SliderGroup::lower_face_orbital,
    SliderGroup::eyes, SliderGroup::head};

bool slider(const char* label, float& value) {
    float percent = value * 100.0f;
    ImGui::SetNextItemWidth(-1);
    const bool changed = ImGui::SliderFloat(label, &percent, 0.0f, 100.0f, "%.0f%%");
    if (changed)
        value = percent / 100.0f;
    return changed;
}

}  // namespace

// The seed's Facial Expression Modeler: a slider per AU in its five groups (left and right for
// one-sided AUs), and "save as dictionary entry".
void AuPanel::draw(PlayerState& state) {
    AuFrame& frame = state.sliders;
    if (ImGui::Button("Clear"))
        frame = AuFrame{};
    ImGui::SameLine();
    if (ImGui::Button("From face"))
        frame = state.face_frame();
    ImGui::SameLine();
    if (state.source == PlayerState::FaceSource::sliders) {
        if (ImGui::Button("Back to performance"))
            state.source = PlayerState::FaceSource::performance;
    } else if (ImGui::Button("Show sliders")) {
        state.source = PlayerState::FaceSource::sliders;
    }

    ImGui::BeginChild("sliders", ImVec2(0, -110));
    for (SliderGroup group : kGroups) {
        if (!ImGui::CollapsingHeader(
                std::string(slider_group_title(group)).c_str(),
                group == SliderGroup::upper_face ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
            continue;
        }
        for (const ActionUnit& au : au_catalogue()) {
            if (au.group != group)
                continue;
            const auto slot = static_cast<std::size_t>(au_slot(au.number));
            ImGui::PushID(au.number);
            ImGui::Text("AU%d %s", au.number, std::string(au.name).c_str());
            bool changed = false;
            if (au.can_be_unilateral) {
                ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f - 4);
                float left = frame.left[slot], right = frame.right[slot];
                ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f - 4);
                float l = left * 100.0f, r = right * 100.0f;
                changed |= ImGui::SliderFloat("##L", &l, 0.0f, 100.0f, "L %.0f%%");
                ImGui::SameLine();
                ImGui::SetNextItemWidth(-1);
                changed |= ImGui::SliderFloat("##R", &r, 0.0f, 100.0f, "R %.0f%%");
                ImGui::PopItemWidth();
                if (changed) {
                    frame.left[slot] = l / 100.0f;
                    frame.right[slot] = r / 100.0f;
                }
            } else {
                float value = frame.left[slot];
                if (slider("##both", value)) {
                    frame.left[slot] = frame.right[slot] = value;
                    changed = true;
                }
            }
            if (changed)
                state.source = PlayerState::FaceSource::sliders;
            ImGui::PopID();
        }
    }
    ImGui::EndChild();

    ImGui::Separator();
    ImGui::SetNextItemWidth(-60);
    ImGui::InputText("name", &entry_name);
    ImGui::SetNextItemWidth(-60);
    ImGui::InputText("meaning", &entry_meaning);
    if (ImGui::Button("Save as dictionary entry")) {
        const PlayerSession::SavedEntry saved =
            state.session.save_entry_from_frame(frame, entry_name, entry_meaning);
        message = saved.error.empty() ? "saved " + saved.path : saved.error;
    }
    ImGui::SameLine();
    // The pose as a FACS code in the script, its apex at the playhead.
    if (ImGui::Button("Key at playhead"))
        message = key_pose(state, frame);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "writes these AUs as a FACS code emblem (6B+12@60) into the script, "
            "reaching its apex at the playhead; Ctrl+Z undoes");
    if (!message.empty())
        ImGui::TextWrapped("%s", message.c_str());
}

}  // namespace mien

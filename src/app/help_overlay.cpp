#include <imgui.h>

#include "app/panels.h"

namespace mien {

void HelpOverlay::draw(PlayerState& state) {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y * 0.5f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.92f);
    if (ImGui::Begin("Keyboard and mouse", &state.show_help,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        const char* rows[][2] = {
            {"Space", "play / pause"},
            {"Left / Right", "step one frame (Shift: one second)"},
            {"Home / End", "go to the start / the end"},
            {"Up / Down", "double / halve the speed (0.25x - 2x)"},
            {"L", "loop on / off"},
            {"1 2 3 4", "front, three-quarter left, three-quarter right, profile"},
            {"R, double-click", "reset the camera"},
            {"left drag", "orbit"},
            {"right / middle drag", "pan"},
            {"wheel", "zoom (Ctrl+wheel over the timeline: zoom time)"},
            {"click the timeline", "seek; double-click a block: show its emblem"},
            {"drag a block", "move it (snaps to word starts; Alt: freely)"},
            {"drag its edges", "its start / its end (snap to words; Alt: freely)"},
            {"drag it up / down", "stronger / weaker (1 % a pixel)"},
            {"click a block, Tab", "select it / the next (Shift+Tab: the one before)"},
            {", .  (Alt: a frame)", "move the selected block a word earlier / later"},
            {"[ ]  Shift+[ ]", "its start / its end a word earlier / later"},
            {"+ -", "its intensity 10 % up / down"},
            {"Del, D, S", "delete it; duplicate it / split it at the playhead"},
            {"I, Place", "place the box's entry or FACS code at the playhead's word"},
            {"drag an entry", "from the dictionary onto the timeline: place it there"},
            {"click / right-click +name", "accept / reject a suggested (outlined) block"},
            {"Ctrl+Z, Ctrl+Shift+Z", "undo, redo (edits and typing alike)"},
            {"Esc", "back to the performance after a preview"},
            {"Ctrl+S", "save the script (atomically)"},
            {"H, F1", "this help"},
        };
        if (ImGui::BeginTable("keys", 2)) {
            for (const auto& row : rows) {
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(row[0]);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(row[1]);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace mien

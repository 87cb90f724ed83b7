#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <string>

#include "app/panels.h"
#include "app/script_edits.h"

namespace mien {
namespace {

// Carries a pending jump or insertion into ImGui's text editor, which only lets a callback move
// its cursor.
struct EditorRequest {
    PlayerState* state;
    std::size_t cursor = 0;  // where the cursor was, for inserting at it
};

int editor_callback(ImGuiInputTextCallbackData* data) {
    auto* request = static_cast<EditorRequest*>(data->UserData);
    PlayerState& state = *request->state;
    if (state.jump_to) {
        const int at = static_cast<int>(std::min<std::size_t>(*state.jump_to, data->BufTextLen));
        int end = at;
        while (end < data->BufTextLen && data->Buf[end] != '\n' && data->Buf[end] != ' ')
            ++end;
        data->CursorPos = end;
        data->SelectionStart = at;
        data->SelectionEnd = end;
        state.jump_to.reset();
    }
    if (!state.insert_text.empty()) {
        data->DeleteChars(
            data->SelectionStart < data->SelectionEnd ? data->SelectionStart : data->CursorPos,
            std::abs(data->SelectionEnd - data->SelectionStart));
        data->InsertChars(data->CursorPos, state.insert_text.c_str());
        state.insert_text.clear();
    }
    request->cursor = static_cast<std::size_t>(data->CursorPos);
    return 0;
}

}  // namespace

// The script, editable in place. Edits reload the face a moment after typing stops; Save writes
// the file atomically. Below, every diagnostic of the last load, clickable.
void ScriptPanel::draw(PlayerState& state) {
    PlayerSession& session = state.session;
    ImGui::TextUnformatted(session.script_path().c_str());
    ImGui::SameLine();
    // Ctrl+S anywhere in the window (the timeline's edits are saved with it), but for the Rig
    // tab, where it saves the rig.
    const bool save = ImGui::Button("Save") || (!state.rig_editor_shown && ImGui::GetIO().KeyCtrl &&
                                                ImGui::IsKeyPressed('S', false));
    if (save)
        save_script(state);
    ImGui::SameLine();
    ImGui::BeginDisabled(!state.history.can_undo());
    if (ImGui::Button("Undo"))
        undo_edit(state);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!state.history.can_redo());
    if (ImGui::Button("Redo"))
        redo_edit(state);
    ImGui::EndDisabled();
    if (session.loading()) {
        ImGui::SameLine();
        ImGui::TextDisabled("(loading)");
    }

    const float diagnostics_height =
        std::clamp(18.0f * static_cast<float>(session.diagnostics().size()) + 30.0f, 50.0f, 170.0f);
    EditorRequest request{&state};
    // A pending jump or insertion needs the editor focused for its callback to run.
    if (state.jump_to || !state.insert_text.empty())
        ImGui::SetKeyboardFocusHere();
    // The editor's field is a large translucent rectangle; the player fills it with the same
    // colour by glClear instead (PlayerState::backdrops).
    const ImVec4 field = ImGui::GetStyleColorVec4(ImGuiCol_FrameBg);
    const ImVec4 panel = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
    ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0, 0, 0, 0));
    const bool edited = ImGui::InputTextMultiline(
        "##script", &state.editor_text, ImVec2(-1, -diagnostics_height),
        ImGuiInputTextFlags_AllowTabInput | ImGuiInputTextFlags_CallbackAlways, editor_callback,
        &request);
    ImGui::PopStyleColor();
    const ImVec2 field_min = ImGui::GetItemRectMin(), field_max = ImGui::GetItemRectMax();
    auto over_panel = [&](float f, float p) { return f * field.w + p * (1.0f - field.w); };
    state.backdrops.push_back({field_min.x, field_min.y, field_max.x, field_max.y,
                               over_panel(field.x, panel.x), over_panel(field.y, panel.y),
                               over_panel(field.z, panel.z)});
    if (edited) {
        state.editor_dirty = true;
        last_edit_time = ImGui::GetTime();
    }
    // Reload a quarter of a second after the last keystroke: quick enough to feel live, rare
    // enough not to parse on every key.
    if (last_edit_time >= 0.0 && ImGui::GetTime() - last_edit_time > 0.25) {
        session.reload(state.editor_text);
        last_edit_time = -1.0;
    }

    const auto& diagnostics = session.diagnostics();
    ImGui::BeginChild("diagnostics", ImVec2(0, 0), true);
    if (diagnostics.empty()) {
        ImGui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1.0f), "no problems");
    }
    for (std::size_t i = 0; i < diagnostics.size(); ++i) {
        const Diagnostic& d = diagnostics[i];
        const LineColumn at = d.start();
        const ImVec4 colour = d.severity == Severity::error     ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
                              : d.severity == Severity::warning ? ImVec4(1.0f, 0.8f, 0.3f, 1.0f)
                                                                : ImVec4(0.6f, 0.8f, 1.0f, 1.0f);
        ImGui::PushStyleColor(ImGuiCol_Text, colour);
        const std::string label = std::to_string(at.line) + ":" + std::to_string(at.column) + " " +
                                  severity_name(d.severity) + ": " + d.message + "##" +
                                  std::to_string(i);
        if (ImGui::Selectable(label.c_str()) && d.file)
            state.jump_to = d.span.begin;
        ImGui::PopStyleColor();
        if (ImGui::IsItemHovered() && !d.hint.empty())
            ImGui::SetTooltip("%s", d.hint.c_str());
    }
    if (!state.status.empty())
        ImGui::TextDisabled("%s", state.status.c_str());
    ImGui::EndChild();
}

}  // namespace mien

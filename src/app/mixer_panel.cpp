#include <imgui.h>

#include <string>
#include <string_view>
#include <utility>

#include "app/panels.h"
#include "facs/action_unit.h"

namespace mien {
namespace {

const ImVec4 kMoved(1.0f, 0.8f, 0.4f, 1.0f);

// The statement as the file writes it, less the keyword its list's heading already says.
std::string_view statement_text(const BlendRules& rules, Span span, std::string_view keyword) {
    std::string_view text = rules.file()->text().substr(span.begin, span.size());
    if (!keyword.empty() && text.starts_with(keyword))
        text.remove_prefix(keyword.size());
    while (text.starts_with(' ') || text.starts_with('\t'))
        text.remove_prefix(1);
    return text;
}

// One reorderable list: arrows move a row by one, dragging a row moves it under the mouse. Rows
// wrap, as statements are longer than the panel is wide, so they differ in height: a dragged row
// moves past a neighbour once the mouse passes that neighbour's middle (and so never back and
// forth, nor ahead of the mouse). True when `order` changed.
template <typename Statements>
bool reorder_rows(const char* id, std::string_view keyword, const BlendRules& rules,
                  const Statements& statements, std::vector<std::size_t>& order) {
    // One move per frame at most (one click, one drag step), applied after the rows are drawn so
    // that every row this frame shows the order the frame began with.
    std::size_t move_from = order.size(), move_to = order.size();
    auto move = [&](std::size_t from, std::size_t to) {
        move_from = from;
        move_to = to;
    };
    std::size_t dragged = order.size();
    float middles[2] = {0.0f, 0.0f};  // of the rows above and below the dragged one
    float last_middle = 0.0f;
    ImGui::PushID(id);
    for (std::size_t k = 0; k < order.size(); ++k) {
        // The ID follows the statement, not the row, so that a dragged row stays the active one
        // as it moves.
        const std::size_t statement = order[k];
        ImGui::PushID(static_cast<int>(statement));
        ImGui::BeginDisabled(k == 0);
        if (ImGui::ArrowButton("up", ImGuiDir_Up))
            move(k, k - 1);
        ImGui::EndDisabled();
        ImGui::SameLine(0.0f, 2.0f);
        ImGui::BeginDisabled(k + 1 == order.size());
        if (ImGui::ArrowButton("down", ImGuiDir_Down))
            move(k, k + 1);
        ImGui::EndDisabled();
        ImGui::SameLine();

        const std::string_view text = statement_text(rules, statements[statement].span, keyword);
        const float wrap = ImGui::GetContentRegionAvail().x;
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const ImVec2 size =
            ImGui::CalcTextSize(text.data(), text.data() + text.size(), false, wrap);
        ImGui::Selectable("##row", false, 0, ImVec2(0.0f, size.y));
        const float middle = 0.5f * (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y);
        if (dragged + 1 == k)
            middles[1] = middle;
        if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
            dragged = k;
            middles[0] = last_middle;
        }
        last_middle = middle;
        const bool moved = statement != k;
        if (ImGui::IsItemHovered() && moved)
            ImGui::SetTooltip("statement %zu of the file", statement + 1);
        ImGui::GetWindowDrawList()->AddText(
            ImGui::GetFont(), ImGui::GetFontSize(), at,
            ImGui::GetColorU32(moved ? kMoved : ImGui::GetStyleColorVec4(ImGuiCol_Text)),
            text.data(), text.data() + text.size(), wrap);
        ImGui::PopID();
    }
    ImGui::PopID();
    if (dragged < order.size() && move_from == order.size()) {
        const float mouse = ImGui::GetIO().MousePos.y;
        if (dragged + 1 < order.size() && mouse > middles[1])
            move(dragged, dragged + 1);
        else if (dragged > 0 && mouse < middles[0])
            move(dragged, dragged - 1);
    }
    if (move_from == order.size())
        return false;
    std::swap(order[move_from], order[move_to]);
    return true;
}

}  // namespace

// The seed's MixerOptionWindow. Of the mixer's steps, the channel overrides and the AU rules are
// the ones whose order changes the face, so those are what the user reorders; the AU treatment
// order is shown for reference only, because deform() adds the linear AUs (order-free) and always
// applies the rigid motions in the same order. Edits are live and per session: the player never
// writes the rules file, whose comments and layout belong to the user; "Copy as rules" gives the
// reordered file to paste.
void MixerPanel::draw(PlayerState& state) {
    const PerformResult* file = state.session.performance();
    if (!file) {
        ImGui::TextDisabled("nothing loaded yet");
        return;
    }
    const BlendRules& rules = file->rules;
    const std::string_view path = rules.file() ? rules.file()->path() : std::string_view();
    ImGui::TextWrapped(
        "The mixer applies the channel overrides in this order, adds the channels, then applies "
        "the AU rules in this order. Reorder with the arrows or by dragging a row: the face "
        "follows at once.");
    const bool edited = state.session.mixer_order_edited();
    if (edited)
        ImGui::TextColored(kMoved, "Edited; not saved: for this session only.");
    else
        ImGui::TextDisabled("The file's order. Edits are not saved.");
    if (!path.empty() && ImGui::IsItemHovered()) {
        ImGui::SetTooltip(
            "The player never writes %.*s.\nTo keep an order, Copy as rules and "
            "paste over that file.",
            static_cast<int>(path.size()), path.data());
    }
    ImGui::BeginDisabled(!edited);
    if (ImGui::Button("Reset to the file's order"))
        state.session.reset_mixer_order();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!rules.file());
    if (ImGui::Button("Copy as rules")) {
        ImGui::SetClipboardText(state.session.mixer_rules_text().c_str());
        state.status = "copied the reordered rules: paste them over " + std::string(path);
    }
    ImGui::EndDisabled();

    ImGui::BeginChild("order");
    // Copy-assigned, so that after the first frame the vectors reuse their storage.
    working = state.session.mixer_order();
    bool changed = false;
    if (ImGui::CollapsingHeader("Channel overrides", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (rules.overrides().empty())
            ImGui::TextDisabled("none in the rules file");
        changed |=
            reorder_rows("overrides", "override", rules, rules.overrides(), working.overrides);
    }
    if (ImGui::CollapsingHeader("AU rules", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (rules.rules().empty())
            ImGui::TextDisabled("none in the rules file");
        changed |= reorder_rows("rules", {}, rules, rules.rules(), working.rules);
    }
    if (changed)
        state.session.set_mixer_order(working);
    if (ImGui::CollapsingHeader("AU treatment order (read-only)")) {
        ImGui::TextWrapped(
            "The rules file's `order` line. The face does not depend on it: linear AUs add up, and "
            "the jaw, lids, eyes and head always move in that order.");
        int position = 1;
        for (int au : rules.treatment_order()) {
            const ActionUnit* unit = find_au(au);
            ImGui::Text("%2d. AU%-3d %.*s", position++, au,
                        unit ? static_cast<int>(unit->name.size()) : 1,
                        unit ? unit->name.data() : "?");
        }
    }
    ImGui::EndChild();
}

}  // namespace mien

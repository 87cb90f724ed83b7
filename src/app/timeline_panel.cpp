#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include <GLFW/glfw3.h>
#include <imgui_stdlib.h>

#include <cmath>

#include "app/panels.h"
#include "app/script_edits.h"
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

// Edges of a block this near the pointer (pixels) take its start or end instead of the whole.
constexpr float kEdgeGrip = 5.0f;
// Pixels of vertical drag a percent of intensity.
constexpr float kPixelsPerPercent = 1.0f;
constexpr double kFrameStep = 1.0 / 30.0;

// The time `step` words from the word whose start (less the anticipation) or end is nearest
// `time`: the keyboard's moves.
Seconds word_step(const ScriptEditor& editor, Seconds time, int step, bool ends) {
    const auto& words = editor.words();
    if (words.empty())
        return time;
    const Seconds lead = ScheduleOptions{}.anticipation;
    auto at = [&](std::size_t w) { return ends ? words[w].end : words[w].start - lead; };
    std::size_t nearest = 0;
    for (std::size_t w = 0; w < words.size(); ++w)
        if (std::abs((at(w) - time).count()) < std::abs((at(nearest) - time).count()))
            nearest = w;
    const long target =
        std::clamp<long>(static_cast<long>(nearest) + step, 0, static_cast<long>(words.size()) - 1);
    return at(static_cast<std::size_t>(target));
}

std::string seconds_text(Seconds t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f s", t.count());
    return text;
}

// The editor and the selected emblem's index in it, or null (with the status saying why).
const ScriptEditor* selected(PlayerState& state, std::size_t& index) {
    if (!state.selected_emblem)
        return nullptr;
    std::string why;
    const ScriptEditor* editor = timeline_editor(state, why);
    if (!editor) {
        state.status = "cannot edit now: " + why;
        return nullptr;
    }
    const auto i = editor->emblem_at(*state.selected_emblem);
    if (!i) {
        state.selected_emblem.reset();
        return nullptr;
    }
    index = *i;
    return editor;
}

// What the release of a drag does (docs/manual.md, "Editing in the timeline").
void finish_drag(PlayerState& state, const TimelinePanel::BlockDrag& drag, ImVec2 mouse,
                 float pixels_per_second, bool alt) {
    std::string why;
    const ScriptEditor* editor = timeline_editor(state, why);
    if (!editor) {
        state.status = "cannot edit now: " + why;
        return;
    }
    const auto i = editor->emblem_at(drag.emblem);
    if (!i)
        return;
    const EditableEmblem& e = editor->emblems()[*i];
    const float dx = mouse.x - drag.from.x, dy = mouse.y - drag.from.y;
    const Seconds dt(dx / pixels_per_second);
    const Snap snap = alt ? Snap::free : Snap::to_words;
    switch (drag.part) {
        case TimelinePanel::BlockDrag::Part::body:
            if (std::abs(dy) > 6.0f && std::abs(dy) > std::abs(dx)) {
                const double percent = std::round(e.intensity * 100.0 - dy / kPixelsPerPercent);
                apply_edit(state, editor->set_intensity(*i, percent),
                           e.name + " at " + std::to_string(static_cast<int>(percent)) + "%");
            } else if (std::abs(dx) >= 3.0f) {
                const EditOutcome out = editor->move(*i, e.start + dt, snap);
                apply_edit(state, out, "moved " + e.name + " to " + seconds_text(out.start));
            }
            break;
        case TimelinePanel::BlockDrag::Part::start:
            if (std::abs(dx) >= 2.0f) {
                const EditOutcome out = editor->set_start(*i, e.start + dt, snap);
                apply_edit(state, out, e.name + " starts at " + seconds_text(out.start));
            }
            break;
        case TimelinePanel::BlockDrag::Part::end:
            if (std::abs(dx) >= 2.0f) {
                const EditOutcome out = editor->set_end(*i, e.end + dt, snap);
                apply_edit(state, out, e.name + " ends at " + seconds_text(out.end));
            }
            break;
    }
}

void place_new_emblem(PlayerState& state, const std::string& head, Seconds at, bool alt) {
    std::string why;
    const ScriptEditor* editor = timeline_editor(state, why);
    if (!editor) {
        state.status = "cannot edit now: " + why;
        return;
    }
    const EditOutcome out = editor->insert(head, at, alt ? Snap::free : Snap::to_words);
    apply_edit(state, out, "placed " + head + " at " + seconds_text(out.start));
}

// The suggestions as ghost blocks in their regions' lanes (from `lanes_top`, `lane` pixels
// each): an outline where the block would be, "+name" in it; a click accepts, a right-click
// rejects. `pointer` is whether the timeline has the pointer to itself.
template <typename XOf, typename InView>
void draw_ghosts(PlayerState& state, ImDrawList& draw, float lanes_top, float lane, bool pointer,
                 const XOf& x_of, const InView& in_view) {
    std::string why;
    const SuggestedBlocks* ghosts = suggestion_ghosts(state, why);
    if (!ghosts)
        return;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const SuggestedBlock* accepted = nullptr;
    const SuggestedBlock* rejected = nullptr;
    for (const SuggestedBlock& ghost : ghosts->blocks) {
        if (ghost_rejected(state, ghost))
            continue;
        const auto r = static_cast<std::size_t>(
            std::find(kTimelineRegions.begin(), kTimelineRegions.end(), ghost.region) -
            kTimelineRegions.begin());
        if (r == kTimelineRegions.size())
            continue;
        const float a = x_of(ghost.accepted.start.count()), b = x_of(ghost.accepted.end.count());
        if (!in_view(a, b))
            continue;
        const float y = lanes_top + lane * static_cast<float>(r);
        const ImU32 colour = kTimelineColours[r];
        const bool over =
            pointer && mouse.x >= a && mouse.x <= b && mouse.y >= y && mouse.y <= y + lane;
        draw.AddRectFilled(ImVec2(a, y + 3), ImVec2(b, y + lane - 3),
                           (colour & 0x00FFFFFF) | (over ? 0x55000000 : 0x22000000), 3.0f);
        draw.AddRect(ImVec2(a, y + 2), ImVec2(b, y + lane - 2), (colour & 0x00FFFFFF) | 0xDD000000,
                     3.0f, 0, over ? 2.0f : 1.0f);
        const std::string label =
            "+" + (ghost.suggestion.entry ? ghost.suggestion.entry->name : ghost.suggestion.emblem);
        clipped_text(draw, ImVec2(a + 3, y + 3), (colour & 0x00FFFFFF) | 0xFF000000, label,
                     ImVec4(a, y, b - 2, y + lane));
        if (!over)
            continue;
        ImGui::SetTooltip("suggested %s, %.2f s - %.2f s\n%s\nclick: accept; right-click: reject",
                          ghost.suggestion.emblem.c_str(), ghost.accepted.start.count(),
                          ghost.accepted.end.count(), ghost.suggestion.reason.c_str());
        if (ImGui::IsMouseClicked(ImGuiMouseButton_Left))
            accepted = &ghost;
        else if (ImGui::IsMouseClicked(ImGuiMouseButton_Right))
            rejected = &ghost;
    }
    // After the loop: accepting reloads the script, and the ghosts are made again.
    if (accepted)
        accept_ghost(state, *accepted);
    else if (rejected)
        reject_ghost(state, *rejected);
}

// The suggestions' switch, and accepting or rejecting them all.
void draw_suggestion_controls(PlayerState& state) {
    ImGui::Checkbox("suggestions", &state.ghosts.shown);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "emblems proposed from the words (mien suggest), shown as outlined blocks:\n"
            "click one to accept it, right-click to reject it");
    if (!state.ghosts.shown)
        return;
    std::string why;
    const SuggestedBlocks* ghosts = suggestion_ghosts(state, why);
    if (!ghosts)
        return;
    const auto open = static_cast<int>(
        std::count_if(ghosts->blocks.begin(), ghosts->blocks.end(),
                      [&](const SuggestedBlock& g) { return !ghost_rejected(state, g); }));
    if (open == 0)
        return;
    ImGui::SameLine();
    if (ImGui::SmallButton(("accept all " + std::to_string(open)).c_str()))
        accept_all_ghosts(state);
    ImGui::SameLine();
    if (ImGui::SmallButton("reject all"))
        reject_all_ghosts(state);
}

}  // namespace

// One row above the lanes: the box for a new emblem, and what the selected block is.
void TimelinePanel::draw_edit_bar(PlayerState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextItemWidth(150);
    const bool entered = ImGui::InputTextWithHint("##new emblem", "entry or FACS code", &new_emblem,
                                                  ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "a dictionary entry (smile, :-)) or a FACS code (1+2+5B); Enter or "
            "Place puts it at the playhead's word (Alt: at the playhead)");
    ImGui::SameLine();
    if ((ImGui::Button("Place") || entered) && !new_emblem.empty())
        place_new_emblem(state, new_emblem, state.time, io.KeyAlt);
    ImGui::SameLine();
    std::size_t index = 0;
    std::string why;
    const ScriptEditor* editor = state.selected_emblem ? timeline_editor(state, why) : nullptr;
    const auto i = editor ? editor->emblem_at(*state.selected_emblem) : std::nullopt;
    if (i) {
        index = *i;
        const EditableEmblem& e = editor->emblems()[index];
        ImGui::Text("%s %d%%  %.2f - %.2f s  Del delete, D duplicate, S split", e.name.c_str(),
                    static_cast<int>(std::lround(e.intensity * 100.0)), e.start.count(),
                    e.end.count());
    } else {
        ImGui::TextDisabled(
            "drag a block to move it, its edges to retime it, up/down for "
            "intensity; click to select");
    }
    ImGui::SameLine();
    draw_suggestion_controls(state);
    if (!state.status.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("| %s", state.status.c_str());
    }
}

// The keyboard's edits, when no text field has the keys.
void TimelinePanel::handle_edit_keys(PlayerState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput)
        return;
    // Steps repeat while their key is held; undo, redo and the edits that make or take a block
    // happen once a press.
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key); };
    auto pressed_once = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (io.KeyCtrl && state.rig_editor_shown)
        return;  // the rig editor's undo and redo
    if (io.KeyCtrl && pressed_once(GLFW_KEY_Z)) {
        if (io.KeyShift)
            redo_edit(state);
        else
            undo_edit(state);
        return;
    }
    if (io.KeyCtrl && pressed_once(GLFW_KEY_Y)) {
        redo_edit(state);
        return;
    }
    if (io.KeyCtrl)
        return;
    if (pressed_once(GLFW_KEY_I) || pressed_once(GLFW_KEY_INSERT)) {
        if (!new_emblem.empty())
            place_new_emblem(state, new_emblem, state.time, io.KeyAlt);
        return;
    }
    if (pressed_once(GLFW_KEY_TAB)) {
        std::string why;
        if (const ScriptEditor* editor = timeline_editor(state, why)) {
            const auto& emblems = editor->emblems();
            if (!emblems.empty()) {
                std::size_t next = 0;
                if (state.selected_emblem) {
                    if (const auto at = editor->emblem_at(*state.selected_emblem))
                        next = (*at + (io.KeyShift ? emblems.size() - 1 : 1)) % emblems.size();
                }
                state.selected_emblem = emblems[next].span.begin;
            }
        }
        return;
    }
    const bool any = pressed_once(GLFW_KEY_DELETE) || pressed_once(GLFW_KEY_BACKSPACE) ||
                     pressed_once(GLFW_KEY_D) || pressed_once(GLFW_KEY_S) ||
                     pressed(GLFW_KEY_COMMA) || pressed(GLFW_KEY_PERIOD) ||
                     pressed(GLFW_KEY_LEFT_BRACKET) || pressed(GLFW_KEY_RIGHT_BRACKET) ||
                     pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_MINUS) ||
                     pressed(GLFW_KEY_KP_ADD) || pressed(GLFW_KEY_KP_SUBTRACT);
    if (!any || !state.selected_emblem)
        return;
    std::size_t i = 0;
    const ScriptEditor* editor = selected(state, i);
    if (!editor)
        return;
    const EditableEmblem& e = editor->emblems()[i];
    const Snap snap = io.KeyAlt ? Snap::free : Snap::to_words;
    auto step = [&](Seconds t, int direction, bool ends) {
        return io.KeyAlt ? t + Seconds(direction * kFrameStep)
                         : word_step(*editor, t, direction, ends);
    };
    if (pressed_once(GLFW_KEY_DELETE) || pressed_once(GLFW_KEY_BACKSPACE)) {
        apply_edit(state, editor->remove(i), "deleted " + e.name);
        state.selected_emblem.reset();
    } else if (pressed_once(GLFW_KEY_D)) {
        const EditOutcome out = editor->duplicate(i, state.time, snap);
        apply_edit(state, out, "copied " + e.name + " to " + seconds_text(out.start));
    } else if (pressed_once(GLFW_KEY_S)) {
        apply_edit(state, editor->split(i, state.time), "split " + e.name);
    } else if (pressed(GLFW_KEY_COMMA) || pressed(GLFW_KEY_PERIOD)) {
        const int direction = pressed(GLFW_KEY_COMMA) ? -1 : 1;
        const EditOutcome out = editor->move(i, step(e.start, direction, false), snap);
        apply_edit(state, out, "moved " + e.name + " to " + seconds_text(out.start));
    } else if (pressed(GLFW_KEY_LEFT_BRACKET) || pressed(GLFW_KEY_RIGHT_BRACKET)) {
        const int direction = pressed(GLFW_KEY_LEFT_BRACKET) ? -1 : 1;
        if (io.KeyShift) {
            const EditOutcome out = editor->set_end(i, step(e.end, direction, true), snap);
            apply_edit(state, out, e.name + " ends at " + seconds_text(out.end));
        } else {
            const EditOutcome out = editor->set_start(i, step(e.start, direction, false), snap);
            apply_edit(state, out, e.name + " starts at " + seconds_text(out.start));
        }
    } else {
        const bool up = pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD);
        const double percent = std::round(e.intensity * 100.0) + (up ? 10.0 : -10.0);
        apply_edit(state, editor->set_intensity(i, percent),
                   e.name + " at " + std::to_string(static_cast<int>(percent)) + "%");
    }
}

// Words along the top, then one lane per region with the expression instances as labelled
// blocks (their envelope drawn inside), then the curves of the chosen AUs; the playhead over all.
void TimelinePanel::draw(PlayerState& state) {
    const PerformResult* file = state.session.performance();
    handle_edit_keys(state);
    draw_edit_bar(state);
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
    auto time_at = [&](float x) {
        return Seconds(std::clamp((x - origin.x - label_width) / pixels_per_second, 0.0f,
                                  static_cast<float>(duration)));
    };
    const ImGuiIO& io = ImGui::GetIO();
    // A dictionary entry dragged from the library and dropped here starts at the drop's word (or
    // time, with Alt).
    if (ImGui::BeginDragDropTarget()) {
        if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload(kEntryPayload)) {
            const std::string head(static_cast<const char*>(payload->Data),
                                   static_cast<std::size_t>(payload->DataSize));
            place_new_emblem(state, head, time_at(io.MousePos.x), io.KeyAlt);
        }
        ImGui::EndDragDropTarget();
    }
    // A drag let go: the edit it makes.
    if (drag && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        finish_drag(state, *drag, io.MousePos, pixels_per_second, io.KeyAlt);
        drag.reset();
    }
    // Only what is in view is drawn: a long script has thousands of words, and every vertex ImGui
    // emits costs llvmpipe time even when the scissor throws its pixels away.
    const float clip_left = ImGui::GetWindowPos().x,
                clip_right = clip_left + ImGui::GetWindowWidth();
    auto in_view = [&](float a, float b) { return b >= clip_left && a <= clip_right; };

    if (!drag && ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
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
                const bool chosen = state.selected_emblem == instance.source.begin;
                if (chosen) {
                    draw->AddRect(ImVec2(a, y + 1), ImVec2(b, y + lane - 1),
                                  IM_COL32(255, 255, 255, 230), 3.0f, 0, 2.0f);
                }
                const ImVec2 mouse = io.MousePos;
                if (hovered && !drag && mouse.x >= a - 2 && mouse.x <= b + 2 && mouse.y >= y &&
                    mouse.y <= y + lane) {
                    // Edges take the start or the end when the block is wide enough to keep
                    // a body between them.
                    const bool grips = b - a > 3 * kEdgeGrip;
                    using Part = BlockDrag::Part;
                    const Part part = grips && mouse.x <= a + kEdgeGrip   ? Part::start
                                      : grips && mouse.x >= b - kEdgeGrip ? Part::end
                                                                          : Part::body;
                    if (part != Part::body)
                        ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
                    ImGui::SetTooltip(
                        "%s, %.0f%%\n%.2f s - %.2f s (apex %.2f - %.2f)\ndrag: move (snaps to "
                        "words; Alt: freely); edges: start, end; up/down: intensity\n"
                        "click: select; double-click: show in the script",
                        instance.name.c_str(), instance.intensity * 100.0, e.start.count(),
                        e.end.count(), e.apex_start.count(), e.apex_end.count());
                    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
                        state.jump_to = instance.source.begin;
                    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
                        state.selected_emblem = instance.source.begin;
                        std::string why;
                        if (const ScriptEditor* editor = timeline_editor(state, why)) {
                            if (const auto i = editor->emblem_at(instance.source.begin)) {
                                const EditableEmblem& edited = editor->emblems()[*i];
                                drag = BlockDrag{instance.source.begin,
                                                 part,
                                                 mouse,
                                                 a,
                                                 b,
                                                 y,
                                                 edited.start.count(),
                                                 edited.end.count(),
                                                 edited.intensity};
                            }
                        } else {
                            state.status = "cannot edit now: " + why;
                        }
                    }
                }
            }
        }
        draw_ghosts(state, *draw, origin.y + word_lane, lane, hovered && !drag, x_of, in_view);
        // Where the dragged block goes: its outline moved with the pointer.
        if (drag) {
            const ImVec2 mouse = io.MousePos;
            const float dx = mouse.x - drag->from.x, dy = mouse.y - drag->from.y;
            float a = drag->a, b = drag->b;
            const bool intensity = drag->part == BlockDrag::Part::body && std::abs(dy) > 6.0f &&
                                   std::abs(dy) > std::abs(dx);
            if (!intensity) {
                if (drag->part != BlockDrag::Part::end)
                    a += dx;
                if (drag->part != BlockDrag::Part::start)
                    b += dx;
            }
            draw->AddRect(ImVec2(a, drag->y + 1), ImVec2(std::max(a + 2, b), drag->y + lane - 1),
                          IM_COL32(255, 230, 120, 255), 3.0f, 0, 2.0f);
            if (intensity) {
                ImGui::SetTooltip("intensity %.0f%%",
                                  std::round(drag->intensity * 100.0 - dy / kPixelsPerPercent));
            } else if (std::abs(dx) >= 2.0f) {
                const Seconds dt(dx / pixels_per_second);
                const double start =
                    drag->start + (drag->part == BlockDrag::Part::end ? 0 : dt.count());
                const double end =
                    drag->end + (drag->part == BlockDrag::Part::start ? 0 : dt.count());
                ImGui::SetTooltip("%.2f s - %.2f s%s", start, end,
                                  io.KeyAlt ? "" : "\nlet go: to the nearest word (Alt: here)");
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

#pragma once

#include <imgui.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/player_state.h"

// The player's panels: each holds only its own UI state and draws from PlayerState.
namespace mien {

// The drag-and-drop payload of a dictionary entry (its name) from the library to the timeline.
inline constexpr const char* kEntryPayload = "MIEN_ENTRY";

struct TransportPanel {
    void draw(PlayerState& state);
};

struct TimelinePanel {
    float pixels_per_second = 120.0f;
    void draw(PlayerState& state);

    // A block being dragged (docs/manual.md, "Editing in the timeline"): which emblem, which part
    // of the block was taken, where the pointer was pressed, and the emblem's times then.
    struct BlockDrag {
        enum class Part { body, start, end };
        std::size_t emblem = 0;  // where the emblem begins in the text
        Part part = Part::body;
        ImVec2 from;
        float a = 0, b = 0, y = 0;  // the block's rectangle at the press (left, right, top)
        double start = 0, end = 0, intensity = 1;
    };
    std::optional<BlockDrag> drag;
    std::string new_emblem;  // the box: an entry's name or a FACS code to place
    void draw_edit_bar(PlayerState& state);
    void handle_edit_keys(PlayerState& state);

    // The performance sampled every kCurveStep pixels, made once per load (or zoom), so that
    // drawing the curves does not sample the performance thousands of times a frame.
    static constexpr float kCurveStep = 2.0f;
    std::vector<AuFrame> curve_frames;
    std::vector<ImVec2> curve_points;  // one curve's points in view, kept to spare allocations
    int curve_generation = -1;
    float curve_pixels_per_second = 0.0f;
};

struct ScriptPanel {
    double last_edit_time = -1.0;  // ImGui time of the last keystroke, for the reload debounce
    void draw(PlayerState& state);
};

class PictureShelf;  // dictionary_panel.cpp: the entries' pictures as textures

// Holds GL textures: destroy it while the window's context is current.
struct DictionaryPanel {
    DictionaryPanel();
    ~DictionaryPanel();
    std::string query;
    std::unique_ptr<PictureShelf> pictures;  // made at the first draw
    // True while pictures are still being read or uploaded (a screenshot may wait for them).
    bool pictures_pending() const;
    void draw(PlayerState& state);
};

struct AuPanel {
    std::string entry_name = "my_expression";
    std::string entry_meaning;
    std::string message;
    void draw(PlayerState& state);
};

struct LightPanel {
    void draw(PlayerState& state);
};

struct MixerPanel {
    PlayerSession::MixerOrder working;  // this frame's order, as the rows rearrange it
    void draw(PlayerState& state);
};

class RigEditor;  // rig_editor_panel.cpp: the rig file open, and the editor's state

// The rig editor (the Rig tab): an AU's muscle shown on the face and edited by hand.
struct RigEditorPanel {
    RigEditorPanel();
    ~RigEditorPanel();
    std::unique_ptr<RigEditor> editor;
    void open(const std::string& rig_path);
    // Every frame, whether the tab shows or not: the file watched, the session's rig rebuilt.
    void update(PlayerState& state);
    void draw(PlayerState& state);
};

struct HelpOverlay {
    void draw(PlayerState& state);
};

}  // namespace mien

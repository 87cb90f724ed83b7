#pragma once

#include <array>
#include <chrono>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <memory>

#include "app/player_session.h"
#include "edit/edit_history.h"
#include "edit/script_edit.h"
#include "edit/suggested_blocks.h"
#include "facs/au_frame.h"
#include "render/camera.h"
#include "render/lights.h"
#include "suggest/suggestion_files.h"

namespace mien {

using Seconds = std::chrono::duration<double>;

// Where the viewport camera is: an orbit about the head's centre.
struct OrbitCamera {
    float yaw = 0.0f;       // radians, 0 = front; positive turns towards the subject's left
    float pitch = 0.0f;     // radians, positive looks from above
    float distance = 1.0f;  // multiple of the framing distance
    glm::vec2 pan{0.0f};    // metres, in the camera's right/up plane

    void reset() { *this = OrbitCamera{}; }
};

// Everything the panels share: the session (model side) and UI state only. Panels read and
// write it; nothing in here draws.
struct PlayerState {
    explicit PlayerState(PlayerSession& s) : session(s) {}

    PlayerSession& session;

    // Transport.
    Seconds time{0};
    bool playing = true;
    bool loop = true;
    float speed = 1.0f;  // 0.25 .. 2

    // What the face shows: the performance at `time`, or a preview (an entry clicked in the
    // dictionary, the AU sliders) that holds until dismissed.
    enum class FaceSource { performance, preview, sliders };
    FaceSource source = FaceSource::performance;
    AuFrame preview;
    std::string preview_name;
    AuFrame sliders;  // the AU panel's values

    // Viewport.
    OrbitCamera orbit;
    ViewPreset preset = ViewPreset::front;
    Lights lights;
    bool lights_custom = false;  // false: studio lights follow the camera
    Background background;

    // Script editor.
    std::string editor_text;
    bool editor_dirty = false;           // edited since the last load from disk
    std::optional<std::size_t> jump_to;  // a byte offset the editor should show
    std::string insert_text;             // text the editor should insert at its cursor

    // Timeline.
    std::vector<int> plotted_aus{12, 6, 1, 4};
    // The block chosen for the keyboard's edits: where its emblem begins in the text.
    std::optional<std::size_t> selected_emblem;

    // Editing in the timeline (app/script_edits.h). One history of the script's texts, made by
    // timeline edits, typing and saves by other programs alike; and the editor of the text the
    // playing performance was made from, made again after every load.
    EditHistory history;
    bool history_started = false;  // set by the first load
    int history_loads = 0;         // session.load_count() the history has seen
    std::unique_ptr<ScriptEditor> script_editor;
    std::shared_ptr<const LexiconLoad> script_editor_lexicon;  // what script_editor refers to
    int script_editor_loads = -1;
    bool show_help = false;

    // Suggestions shown as ghost blocks (app/script_edits.h), made again after every load from
    // the editor's text. A rejected one stays hidden (by its word and emblem) for the session.
    struct Ghosts {
        bool shown = true;
        int loads = -1;                              // session.load_count() they were made at
        std::shared_ptr<const LexiconLoad> lexicon;  // what `files` were read against
        std::optional<SuggestionFiles> files;        // the dictionary's suggestion rules
        SuggestionResult result;  // what was suggested; blocks are made of it a few a frame
        std::size_t made = 0;     // how many of result.suggestions have been looked at
        SuggestedBlocks blocks;
        std::string problem;                                     // why there are none to show
        std::set<std::pair<std::size_t, std::string>> rejected;  // word, emblem
    } ghosts;

    // Large flat areas the panels leave to the player to fill with glClear before the UI is drawn
    // (window coordinates, top-left origin; RGB): llvmpipe blends big ImGui rectangles slowly.
    // Filled in while the panels draw, emptied at the start of every frame.
    struct Backdrop {
        float x0, y0, x1, y1;
        float r, g, b;
    };
    std::vector<Backdrop> backdrops;

    // The rig editor (rig_editor_panel.cpp). `tinted_model`: the head with its skin coloured
    // by a heat map, drawn instead of the session's model while set. `face_camera` and
    // `face_view` (window pixels, top-left origin: x0, y0, x1, y1): how the last frame showed
    // the face, for a panel to put marks on it and to pick points of it. A panel that takes the
    // pointer over the face sets `viewport_mouse_taken`, so that the view does not orbit.
    std::shared_ptr<const FaceModel> tinted_model;
    Camera face_camera;
    std::array<float, 4> face_view{0, 0, 1, 1};
    bool viewport_mouse_taken = false;
    // The Rig tab is showing this frame: Ctrl+Z, Ctrl+Y and Ctrl+S are then the rig editor's
    // (undo, redo and save of the rig), not the script's.
    bool rig_editor_shown = false;

    // Messages for the status bar ("saved lexicon/x.exp").
    std::string status;
    // Where the sound goes: "sound: default" or why it is silent.
    std::string sound;

    AuFrame face_frame() const;  // what the face shows now
    void seek(Seconds t);
};

}  // namespace mien

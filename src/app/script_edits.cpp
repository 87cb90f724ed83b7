#include "app/script_edits.h"

#include <algorithm>

#include "facs/facs_code.h"
#include "files/output_file.h"
#include "perform/perform.h"
#include "schedule/emblem_placement.h"
#include "script/check_directives.h"

namespace mien {
namespace {

// The check the pipeline makes of the script (perform/script_source.cpp): the same dictionary
// folder and allowed paths, so that an edit is refused exactly when a load would fail.
CheckOptions check_options(const PerformRequest& request, const SourceFilePtr& file) {
    CheckOptions options;
    options.directives.allowed_paths = request.allowed_paths;
    if (request.lexicon_directory) {
        options.directives.dictionary_directory = *request.lexicon_directory;
    } else {
        const ScriptParse parse = parse_script(file);
        options.directives.dictionary_directory =
            usable_lexicon_directive(parse.script, request.allowed_paths)
                .value_or(default_lexicon_directory());
    }
    return options;
}

void load_text(PlayerState& state, const std::string& text) {
    state.editor_text = text;
    state.editor_dirty = true;
    state.session.reload(text);
    state.script_editor.reset();
}

}  // namespace

const ScriptEditor* timeline_editor(PlayerState& state, std::string& why) {
    PlayerSession& session = state.session;
    const PerformResult* result = session.performance();
    if (!result || !result->lexicon) {
        why = "nothing is loaded yet";
        return nullptr;
    }
    if (is_animation_path(session.script_path())) {
        why = "an animation is not edited in the timeline yet";
        return nullptr;
    }
    if (session.loading()) {
        why = "the script is still loading";
        return nullptr;
    }
    if (state.editor_text != session.script_text()) {
        why = "the text typed in the editor is not loaded yet";
        return nullptr;
    }
    if (has_errors(session.diagnostics())) {
        why = "the script has errors: correct them in the text first";
        return nullptr;
    }
    if (!state.script_editor || state.script_editor_loads != session.load_count()) {
        const SourceFilePtr file = make_source(session.script_path(), session.script_text());
        state.script_editor_lexicon = result->lexicon;
        state.script_editor = std::make_unique<ScriptEditor>(
            file, state.script_editor_lexicon->lexicon, check_options(session.request(), file),
            result->performance.timeline());
        state.script_editor_loads = session.load_count();
    }
    if (!state.script_editor->ok()) {
        why = state.script_editor->problem();
        return nullptr;
    }
    return state.script_editor.get();
}

void apply_edit(PlayerState& state, const EditOutcome& outcome, const std::string& what) {
    if (!outcome.ok()) {
        state.status = what + ": not done: " + outcome.error;
        return;
    }
    state.history.record(outcome.text);
    state.selected_emblem = outcome.emblem;
    load_text(state, outcome.text);
    state.status = what + " (Ctrl+Z undoes, Ctrl+S saves)";
}

void undo_edit(PlayerState& state) {
    if (const auto text = state.history.undo()) {
        load_text(state, *text);
        state.status = "undone (Ctrl+Shift+Z redoes)";
    } else {
        state.status = "nothing to undo";
    }
}

void redo_edit(PlayerState& state) {
    if (const auto text = state.history.redo()) {
        load_text(state, *text);
        state.status = "redone";
    } else {
        state.status = "nothing to redo";
    }
}

void follow_loads_in_history(PlayerState& state) {
    PlayerSession& session = state.session;
    if (session.load_count() == state.history_loads)
        return;
    // While a newer load is under way, this one is already out of date (an undo just asked for
    // another text): the newer one is recorded when it comes.
    if (session.loading())
        return;
    state.history_loads = session.load_count();
    if (!state.history_started) {
        state.history = EditHistory(session.script_text());
        state.history_started = true;
        return;
    }
    state.history.record(session.script_text());
}

std::string key_pose(PlayerState& state, const AuFrame& frame) {
    const std::vector<AuActivation> activations = PlayerSession::frame_activations(frame);
    if (activations.empty())
        return "the face is neutral: move some sliders first";
    std::string why;
    const ScriptEditor* editor = timeline_editor(state, why);
    if (!editor)
        return "cannot key now: " + why;
    const std::string code = format_facs_code(activations);
    // A code rises for kFacsCodeOnsetPercent of kFacsCodeDuration before its apex.
    const Seconds rise =
        std::chrono::duration_cast<Seconds>(kFacsCodeDuration) * (kFacsCodeOnsetPercent / 100.0);
    const Seconds at = std::max(Seconds(0), state.time - rise);
    apply_edit(state, editor->insert(code, at, Snap::free), "keyed " + code);
    return state.status;
}

void save_script(PlayerState& state) {
    PlayerSession& session = state.session;
    // The script is this run's input, and replacing it is the point of saving.
    OutputOptions output;
    output.replaces_its_input = true;
    if (auto error = write_file_atomically(session.script_path(), state.editor_text, output)) {
        state.status = *error;
    } else {
        state.editor_dirty = false;
        state.status = "saved " + session.script_path();
    }
}

}  // namespace mien

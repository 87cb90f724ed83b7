#include "app/script_edits.h"

#include <algorithm>
#include <chrono>

#include "facs/facs_code.h"
#include "files/output_file.h"
#include "perform/perform.h"
#include "schedule/emblem_placement.h"
#include "script/check_directives.h"
#include "suggest/suggest_emblems.h"
#include "suggest/suggestion_files.h"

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

// What making ghost blocks may take of one frame.
constexpr std::chrono::milliseconds kGhostTimePerFrame{6};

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

const SuggestedBlocks* suggestion_ghosts(PlayerState& state, std::string& why) {
    PlayerState::Ghosts& ghosts = state.ghosts;
    if (!ghosts.shown) {
        why = "suggestions are switched off";
        return nullptr;
    }
    const ScriptEditor* editor = timeline_editor(state, why);
    if (!editor)
        return nullptr;
    PlayerSession& session = state.session;
    if (ghosts.loads != session.load_count()) {
        ghosts.loads = session.load_count();
        ghosts.blocks = {};
        ghosts.problem.clear();
        if (ghosts.lexicon != state.script_editor_lexicon || !ghosts.files) {
            ghosts.lexicon = state.script_editor_lexicon;
            const std::string dictionary =
                check_options(session.request(),
                              make_source(session.script_path(), session.script_text()))
                    .directives.dictionary_directory;
            ghosts.files = load_suggestion_files(dictionary, ghosts.lexicon->lexicon);
        }
        ghosts.result = {};
        ghosts.made = 0;
        if (!ghosts.files->ok()) {
            ghosts.problem = "the suggestion rules have errors ('mien suggest' shows them)";
        } else {
            ghosts.result =
                suggest_emblems(editor->checked(), ghosts.lexicon->lexicon, ghosts.files->rules,
                                ghosts.files->words, session.performance()->rules);
        }
    }
    // Each block checks the whole text once (bench_suggested_blocks: 160 in a 6.7 kB script take
    // 44 ms), so a long script's appear over a few frames rather than stall one.
    const auto began = std::chrono::steady_clock::now();
    while (ghosts.made < ghosts.result.suggestions.size() &&
           std::chrono::steady_clock::now() - began < kGhostTimePerFrame) {
        if (auto block = suggested_block(*editor, ghosts.result.suggestions[ghosts.made]))
            ghosts.blocks.blocks.push_back(std::move(*block));
        else
            ++ghosts.blocks.refused;
        ++ghosts.made;
    }
    if (!ghosts.problem.empty()) {
        why = ghosts.problem;
        return nullptr;
    }
    return &ghosts.blocks;
}

bool ghosts_pending(const PlayerState& state) {
    return state.ghosts.made < state.ghosts.result.suggestions.size();
}

bool ghost_rejected(const PlayerState& state, const SuggestedBlock& ghost) {
    return state.ghosts.rejected.count({ghost.suggestion.word, ghost.suggestion.emblem}) > 0;
}

void accept_ghost(PlayerState& state, const SuggestedBlock& ghost) {
    apply_edit(state, ghost.accepted, "accepted " + ghost.suggestion.emblem);
}

void reject_ghost(PlayerState& state, const SuggestedBlock& ghost) {
    state.ghosts.rejected.insert({ghost.suggestion.word, ghost.suggestion.emblem});
    state.status = "rejected " + ghost.suggestion.emblem;
}

void accept_all_ghosts(PlayerState& state) {
    std::string why;
    const SuggestedBlocks* ghosts = suggestion_ghosts(state, why);
    while (ghosts && ghosts_pending(state))  // all of them: the user asked for it
        ghosts = suggestion_ghosts(state, why);
    const ScriptEditor* editor = timeline_editor(state, why);
    if (!ghosts || !editor) {
        state.status = "cannot accept now: " + why;
        return;
    }
    std::vector<Suggestion> taken;
    for (const SuggestedBlock& ghost : ghosts->blocks)
        if (!ghost_rejected(state, ghost))
            taken.push_back(ghost.suggestion);
    if (taken.empty()) {
        state.status = "no suggestion to accept";
        return;
    }
    apply_edit(state, accept_suggestions(*editor, taken),
               "accepted " + std::to_string(taken.size()) +
                   (taken.size() == 1 ? " suggestion" : " suggestions"));
}

void reject_all_ghosts(PlayerState& state) {
    std::string why;
    if (const SuggestedBlocks* ghosts = suggestion_ghosts(state, why)) {
        for (const SuggestedBlock& ghost : ghosts->blocks)
            reject_ghost(state, ghost);
        state.status = "rejected every suggestion";
    }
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

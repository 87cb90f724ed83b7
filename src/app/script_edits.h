#pragma once

#include <string>

#include "app/player_state.h"

// The player's side of timeline editing: every gesture becomes one of ScriptEditor's edits of the
// script's text (src/edit), which then goes where typed text goes (the editor's buffer, the
// history, a reload). UI state only; the edits themselves are headless.
namespace mien {

// The editor of the text the playing performance was made from, or null when the timeline
// cannot edit now, with the reason in `why` (a load under way, text typed and not yet loaded,
// errors in the script, a source that is not a script).
const ScriptEditor* timeline_editor(PlayerState& state, std::string& why);

// Makes an edit's text the script's (the editor shows it, unsaved; the history keeps it; the
// performance reloads), or puts why it was refused in the status line. `what` names the edit
// for the status line ("moved smile").
void apply_edit(PlayerState& state, const EditOutcome& outcome, const std::string& what);

// Steps through the history; the text goes to the editor and reloads like an edit's.
void undo_edit(PlayerState& state);
void redo_edit(PlayerState& state);

// Once a frame: a load that installed a text new to the history (typing, a save by another
// program, the first load) becomes its newest state.
void follow_loads_in_history(PlayerState& state);

// Writes `frame` into the script as a FACS code emblem (`6B+12@60`) that reaches its apex at
// the playhead: the AU panel's "Key at playhead". Returns what the status line says.
std::string key_pose(PlayerState& state, const AuFrame& frame);

// The suggestions for the loaded script (src/suggest) as the timeline's ghost blocks, made again
// after a load; null with the reason in `why` when there are none to show (the timeline cannot
// edit now, the rules have errors, they are switched off).
const SuggestedBlocks* suggestion_ghosts(PlayerState& state, std::string& why);
bool ghost_rejected(const PlayerState& state, const SuggestedBlock& ghost);
// True while the loaded script's ghosts are still being made (a few each frame).
bool ghosts_pending(const PlayerState& state);
// Accepting makes the ghost's edit (one undo undoes it); rejecting hides it.
void accept_ghost(PlayerState& state, const SuggestedBlock& ghost);
void reject_ghost(PlayerState& state, const SuggestedBlock& ghost);
// Every ghost not rejected, in one edit; and all of them hidden.
void accept_all_ghosts(PlayerState& state);
void reject_all_ghosts(PlayerState& state);

// Writes the editor's text to the script's file atomically (files/output_file.h).
void save_script(PlayerState& state);

}  // namespace mien

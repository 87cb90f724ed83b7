#pragma once

#include "cli/option_table.h"
#include "cli/verb.h"

// What each verb's own file, verb_NAME.cpp, defines. verbs.cpp lists them, in the order of
// `mien help`, each with its line there.
namespace mien::cli {

// A verb of one command line: the command line (its options, usage and --help, from the option
// table) and what runs it.
const VerbCommandLine& aus_command_line();
int run_aus(VerbContext& context);
const VerbCommandLine& batch_command_line();
int run_batch(VerbContext& context);
const VerbCommandLine& check_command_line();
int run_check(VerbContext& context);
const VerbCommandLine& convert_command_line();
int run_convert(VerbContext& context);
const VerbCommandLine& export_command_line();
int run_export(VerbContext& context);
const VerbCommandLine& play_command_line();
int run_play(VerbContext& context);
const VerbCommandLine& pose_command_line();
int run_pose(VerbContext& context);
const VerbCommandLine& render_command_line();
int run_render(VerbContext& context);
const VerbCommandLine& speak_command_line();
int run_speak(VerbContext& context);
const VerbCommandLine& suggest_command_line();
int run_suggest(VerbContext& context);
const VerbCommandLine& tracks_command_line();
int run_tracks(VerbContext& context);

// A verb with sub-commands, or none of its own options: the whole verb.
const Verb& face_verb();
const Verb& help_verb();
const Verb& lexicon_verb();
const Verb& rig_verb();
const Verb& version_verb();

}  // namespace mien::cli

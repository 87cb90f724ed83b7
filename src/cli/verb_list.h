#pragma once

#include "cli/verb.h"

// One function per verb, each defined in its own verb_NAME.cpp.
namespace mien::cli {

const Verb& aus_verb();
const Verb& batch_verb();
const Verb& check_verb();
const Verb& convert_verb();
const Verb& export_verb();
const Verb& face_verb();
const Verb& help_verb();
const Verb& lexicon_verb();
const Verb& play_verb();
const Verb& pose_verb();
const Verb& render_verb();
const Verb& rig_verb();
const Verb& speak_verb();
const Verb& suggest_verb();
const Verb& tracks_verb();
const Verb& version_verb();

}  // namespace mien::cli

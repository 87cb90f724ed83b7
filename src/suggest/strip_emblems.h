#pragma once

#include <string>

#include "script/script.h"

namespace mien {

// The script's text with its expression emblems taken out (`{smile}`, `{/smile}`, `{4C}`), as
// the suggestions' evaluation needs it: the words an author annotated, without the annotation.
// Kept: pauses (they are timing, not faces), bare symbols (`:-)` is text the author typed, as in
// a chat message), comments and directives. The blanks around a removed emblem are tidied so
// that no word is glued to another (`Hi{nod}there` -> `Hi there`) and no line ends in blanks
// the emblem left: the words of the result are the words of the script, one for one.
std::string strip_emblems(const Script& script);

}  // namespace mien

#pragma once

#include <optional>
#include <string>

#include "lexicon/entry_document.h"
#include "lexicon/lexicon.h"
#include "source/diagnostic.h"

namespace mien {

// The text of a new entry file in the canonical layout: the header, then one key per line in the
// order NAME, ALIAS, SYMBOL, MEANING, REGION, PICTURE, TAGS, DURATION, ONSET, OFFSET and the AUs
// in the entry's order. Keys without a value (no aliases, no region...) are left out; the seed's
// timing keys are always written.
std::string format_entry(const LexiconEntry& entry);

// `document`'s text changed as little as possible so that it reads back as `entry`: every value
// that already reads as the entry's is kept byte for byte (so an unchanged entry gives back the
// original file exactly), a changed value is replaced in place, a key the entry no longer has is
// removed with its line when it stood alone on it, and new keys are added after the last key, one
// per line in the canonical layout. Comments, blank lines, spacing, braces and unknown keys are
// kept.
std::string update_entry_text(const EntryDocument& document, const LexiconEntry& entry);

// update_entry_text() on the file the entry was loaded from, or format_entry() for an entry built
// in code (entry.file == nullptr).
std::string entry_text(const LexiconEntry& entry);

// Writes entry_text(entry) to `path` atomically (files/output_file.h), after checking that the
// text reads back as this entry without errors. nullopt on success; otherwise what went wrong,
// and the file at `path` is unchanged. `entry.file` still holds the text it was loaded from:
// saving the entry again is correct (the whole entry is compared with that text each time), but
// re-read the file (read_entry_file) for spans into the new text. Keys of the original file that
// the entry does not hold, including ones that were in error, are not written back.
std::optional<Diagnostic> save_entry(const LexiconEntry& entry, const std::string& path);

}  // namespace mien

#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "facs/action_unit.h"
#include "facs/facs_code.h"
#include "source/diagnostic.h"

namespace mien {

// One entry of the non-verbal dictionary: an expression with its symbols, meaning, FACS syntax and
// timing. Loaded from one file in lexicon/ (a superset of the seed's `.exp` format; see
// docs/lexicon-format.md).
struct LexiconEntry {
    std::string name;                  // NAME; unique, matched case-insensitively
    std::vector<std::string> aliases;  // further names (the seed's "Scared" for "fear", ...)
    std::vector<std::string> symbols;  // emoticon-like symbols scripts may use: ":-)"
    std::string meaning;               // what the expression communicates, in words
    std::optional<FaceRegion> region;  // the track it plays on; derived from its AUs when absent
    std::string picture;               // path of its picture, relative to the entry file
    std::vector<std::string> tags;

    // The seed's timing: DURATION in milliseconds; ONSET and OFFSET are percentages of the
    // duration at which the apex is reached and left (the seed's Expression had onset() and
    // onsetTime(), the time being derived from the percentage).
    std::chrono::milliseconds duration{1000};
    int onset_percent = 0;
    int offset_percent = 100;

    // Intensities 0..1; sides from `AUnL` / `AUnR` keys; in the file's order. For entries read
    // from a file, `begin`/`end` are the byte range of the key and its value in that file.
    std::vector<AuActivation> aus;

    SourceFilePtr file;  // where it was loaded from (null for entries built in code)
    Span name_span;      // location of the NAME value, for diagnostics that point at the entry

    std::chrono::milliseconds onset_time() const { return duration * onset_percent / 100; }
    std::chrono::milliseconds offset_time() const { return duration * offset_percent / 100; }
    // The declared region, or the region of the AU that the entry moves most.
    FaceRegion effective_region() const;
};

// The dictionary: entries looked up by name, alias or symbol. Names and aliases compare
// case-insensitively; symbols compare exactly.
class Lexicon {
  public:
    // Adds an entry; returns false (and leaves the lexicon unchanged) when its name, an alias or a
    // symbol is already taken.
    bool add(LexiconEntry entry);

    // By name or alias first (ignoring case, '-', '_' and spaces: "HeadTurnRight" finds
    // head_turn_right), then by symbol (exactly). nullptr when nothing matches. Pointers stay
    // valid until the next add().
    const LexiconEntry* find(std::string_view name_or_symbol) const;
    const LexiconEntry* find_name(std::string_view name_or_alias) const;
    const LexiconEntry* find_symbol(std::string_view symbol) const;
    std::span<const LexiconEntry> entries() const { return entries_; }
    std::size_t size() const { return entries_.size(); }
    // Every name and alias, for "did you mean" suggestions.
    std::vector<std::string> names() const;
    // Every symbol, longest first, so a scanner can match greedily.
    std::vector<std::string> symbols() const;

  private:
    std::vector<LexiconEntry> entries_;
    std::unordered_map<std::string, std::size_t> by_name_;    // name_key() -> index
    std::unordered_map<std::string, std::size_t> by_symbol_;  // symbol -> index
};

struct LexiconLoad {
    Lexicon lexicon;
    std::vector<Diagnostic> diagnostics;
    std::size_t files_read = 0;  // entry files found, with or without errors
    // The errors (also in `diagnostics`) of entries left out because their PICTURE leads out of
    // the dictionary folder: `mien lexicon render` shows them when it refuses to write there.
    std::vector<Diagnostic> refused_pictures;
};

// Loads every entry file (`*.exp`) in `directory`, in file-name order, validating each one and
// the whole (duplicate names or symbols). Entries with errors are left out; their diagnostics
// say why. Entry files that are symbolic links out of the folder are not read, and a PICTURE
// must stay inside the folder (docs/limits.md, "The path policy"). Never throws. Entry files that
// are symbolic links out of the folder are not read, and a PICTURE must stay inside the folder
// (docs/limits.md, "The path policy"). Never throws.
LexiconLoad load_lexicon_directory(const std::string& directory);

// The lexicon/ folder shipped with mien: $MIEN_LEXICON if set, else the folder next to the
// installed binary (<dir of exe>/lexicon, <dir of exe>/../lexicon, <dir of exe>/../share/mien/
// lexicon), else the source tree's (fixed at build time).
std::string default_lexicon_directory();

}  // namespace mien

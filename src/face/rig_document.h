#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "face/rig_data.h"
#include "files/output_file.h"
#include "source/diagnostic.h"

namespace mien {

// A rig file open for editing (the player's rig editor, docs/manual.md): its text, the rig
// parsed from it, and the history of its texts for undo and redo.
//
// The text is the truth: every edit rewrites exactly one statement's line (rig_statement, with
// the line's trailing comment and line ending kept) or inserts or removes one line, and the rig
// is then parsed again from the new text, so what is shown is always what the file says. Every
// other byte is kept. Undo and redo move between whole texts, so undoing gives back the text
// byte for byte.
//
// A text with errors (typed on disk, say) is kept with its diagnostics, but data() stays the
// last rig that parsed: an editor goes on showing the last good rig, and edits are refused until
// a good text comes back (by undo, or a fix on disk).
class RigDocument {
  public:
    // `path` names the file in diagnostics and is where save() writes; `text` is its contents.
    RigDocument(std::string path, std::string text);

    const std::string& path() const { return path_; }
    const std::string& text() const { return history_[at_]; }
    // The last rig that parsed (empty before any text has).
    const RigData& data() const { return data_; }
    bool has_rig() const { return has_rig_; }
    // Whether text() itself parses (false: data() is from an earlier text).
    bool text_ok() const { return text_ok_; }
    // Of text(): parser errors or, when it parses, lint_rig_data's warnings and notes.
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
    // Changes whenever text() does (an edit, undo, redo, a new text from disk).
    int generation() const { return generation_; }

    // Edits of one linear term, by index into data().terms (a `mirror` line's right half, the
    // mirror_copy, is edited through its left half: the one line changes). Each is one undo
    // step; false, with nothing changed, when the index is out of range, the text has errors or
    // the edit would change nothing.
    bool move_centre(std::size_t term, glm::vec3 centre);  // face units
    bool scale_radii(std::size_t term, glm::vec3 factor);  // each > 0, per frame axis
    bool set_angles(std::size_t term, glm::vec2 angles);   // α, β in radians
    bool set_scale(std::size_t term, float scale);         // face units at the centre
    bool replace_term(std::size_t term, const LinearTerm& edited);
    // A new line after the last statement of the term's AU (at the end when it has none).
    bool add_term(const LinearTerm& term);
    bool duplicate_term(std::size_t term);  // the same line again, below it
    // A new line with the term's mirror image (left ↔ right, x and α reflected). A `mirror`
    // term already moves both sides: refused.
    bool mirror_term(std::size_t term);
    bool remove_term(std::size_t term);  // its line (both halves of a `mirror` line)

    // The non-linear amounts, by index into their list in data().
    bool set_jaw(std::size_t index, const JawMotion& motion);
    bool set_lid(std::size_t index, const LidMotion& motion);
    bool set_eye(std::size_t index, const EyeMotion& motion);
    bool set_head(std::size_t index, const HeadMotion& motion);
    bool set_tongue(std::size_t index, const TongueMotion& motion);

    // A whole new text (the file changed on disk, a fit accepted): one undo step. False when it
    // equals text().
    bool replace_text(std::string text);

    bool can_undo() const { return at_ > 0; }
    bool can_redo() const { return at_ + 1 < history_.size(); }
    bool undo();
    bool redo();

    // Whether text() differs from what was last saved (or opened).
    bool modified() const { return text() != saved_; }
    // Writes text() to path() atomically (files/output_file.h: a temporary file renamed over
    // it). nullopt on success, else why not (the file is then untouched).
    std::optional<std::string> save();
    // Takes note that the file on disk now holds `text` (it was read from there), for modified().
    void set_saved_text(std::string text) { saved_ = std::move(text); }

  private:
    void parse();
    bool push(std::string text);
    // text() with line `line` (1-based) replaced by `statement`, its trailing comment and line
    // ending kept.
    std::string with_line(int line, const std::string& statement) const;
    std::string with_line_inserted_after(int line, const std::string& statement) const;
    std::string without_line(int line) const;
    bool edit_term(std::size_t term, LinearTerm edited);
    int last_line_of_au(int au) const;

    std::string path_;
    std::vector<std::string> history_;
    std::size_t at_ = 0;
    std::string saved_;
    SourceFilePtr source_;  // text() as parsed
    RigData data_;
    bool has_rig_ = false, text_ok_ = false;
    std::vector<Diagnostic> diagnostics_;
    int generation_ = 0;
};

}  // namespace mien

#include "face/rig_document.h"

#include <cmath>
#include <utility>

#include <glm/mat3x3.hpp>

#include "face/rig_lint.h"
#include "face/rig_writer.h"
#include "facs/action_unit.h"

namespace mien {

RigDocument::RigDocument(std::string path, std::string text) : path_(std::move(path)) {
    saved_ = text;
    history_.push_back(std::move(text));
    parse();
}

void RigDocument::parse() {
    source_ = make_source(path_, text());
    RigDataResult parsed = parse_rig_data(source_);
    text_ok_ = parsed.ok();
    if (text_ok_) {
        data_ = std::move(parsed.data);
        has_rig_ = true;
        diagnostics_ = lint_rig_data(data_, source_);
    } else {
        diagnostics_ = std::move(parsed.diagnostics);
    }
    ++generation_;
}

bool RigDocument::push(std::string text) {
    if (text == this->text())
        return false;
    history_.resize(at_ + 1);  // a new edit drops what could have been redone
    history_.push_back(std::move(text));
    ++at_;
    parse();
    return true;
}

bool RigDocument::undo() {
    if (!can_undo())
        return false;
    --at_;
    parse();
    return true;
}

bool RigDocument::redo() {
    if (!can_redo())
        return false;
    ++at_;
    parse();
    return true;
}

bool RigDocument::replace_text(std::string text) {
    return push(std::move(text));
}

std::optional<std::string> RigDocument::save() {
    std::string error;
    std::unique_ptr<OutputFile> file = OutputFile::create(path_, OutputOptions{false, true}, error);
    if (!file)
        return error;
    file->write(text());
    if (auto failure = file->commit())
        return failure;
    saved_ = text();
    return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Lines. SourceFile says where each line starts and ends (LF, CRLF or a lone CR), so an edit
// keeps every other line's bytes and this line's ending.

std::string RigDocument::with_line(int line, const std::string& statement) const {
    const std::string_view all = source_->text();
    const std::size_t start = source_->line_start(line);
    const std::string_view old = source_->line(line);
    // A comment after the statement stays, with the blanks before it.
    std::size_t keep = old.find('#');
    if (keep != std::string_view::npos) {
        while (keep > 0 && (old[keep - 1] == ' ' || old[keep - 1] == '\t'))
            --keep;
    } else {
        keep = old.size();
    }
    std::string out(all.substr(0, start));
    out += statement;
    out += old.substr(keep);
    out += all.substr(start + old.size());
    return out;
}

std::string RigDocument::with_line_inserted_after(int line, const std::string& statement) const {
    const std::string_view all = source_->text();
    const std::size_t end = source_->line_start(line) + source_->line(line).size();
    if (line >= source_->line_count() || end == all.size()) {
        // The last line: give it an ending (the file's first, or LF) and add the new one after.
        std::string ending = "\n";
        if (source_->line_count() > 1) {
            const std::size_t first_end = source_->line(1).size();
            ending = std::string(all.substr(first_end, source_->line_start(2) - first_end));
        }
        return std::string(all) + ending + statement;
    }
    const std::size_t next = source_->line_start(line + 1);
    std::string out(all.substr(0, next));
    out += statement;
    out += all.substr(end, next - end);  // this line's own ending
    out += all.substr(next);
    return out;
}

std::string RigDocument::without_line(int line) const {
    const std::string_view all = source_->text();
    const std::size_t start = source_->line_start(line);
    if (line < source_->line_count()) {
        const std::size_t next = source_->line_start(line + 1);
        return std::string(all.substr(0, start)) + std::string(all.substr(next));
    }
    // The last line goes with the ending before it.
    const std::size_t previous_end =
        line > 1 ? source_->line_start(line - 1) + source_->line(line - 1).size() : 0;
    return std::string(all.substr(0, previous_end));
}

int RigDocument::last_line_of_au(int au) const {
    int last = 0;
    auto consider = [&](int a, int line) {
        if (a == au && line > last)
            last = line;
    };
    for (const LinearTerm& t : data_.terms)
        consider(t.au, t.line);
    for (const JawMotion& m : data_.jaw)
        consider(m.au, m.line);
    for (const LidMotion& m : data_.lids)
        consider(m.au, m.line);
    for (const EyeMotion& m : data_.eyes)
        consider(m.au, m.line);
    for (const HeadMotion& m : data_.head)
        consider(m.au, m.line);
    for (const TongueMotion& m : data_.tongue)
        consider(m.au, m.line);
    return last;
}

// ---------------------------------------------------------------------------------------------
// Linear terms.

bool RigDocument::edit_term(std::size_t term, LinearTerm edited) {
    if (!text_ok_ || term >= data_.terms.size())
        return false;
    const LinearTerm& old = data_.terms[term];
    if (old.mirror_copy) {
        // The right half of a `mirror` line: its left half, reflected back, is what is written.
        const LinearTerm& left = data_.terms[term - 1];
        LinearTerm back = ::mien::mirror_term(edited);
        back.side = left.side;
        back.mirrored = true;
        back.mirror_copy = false;
        edited = back;
    }
    edited.line = old.line;
    edited.au = old.au;
    edited.mirrored = old.mirror_copy || old.mirrored;
    edited.mirror_copy = false;
    return push(with_line(old.line, rig_statement(edited)));
}

bool RigDocument::replace_term(std::size_t term, const LinearTerm& edited) {
    return edit_term(term, edited);
}

bool RigDocument::move_centre(std::size_t term, glm::vec3 centre) {
    if (term >= data_.terms.size())
        return false;
    LinearTerm t = data_.terms[term];
    t.centre = centre;
    return edit_term(term, t);
}

bool RigDocument::scale_radii(std::size_t term, glm::vec3 factor) {
    if (term >= data_.terms.size() || !(factor.x > 0.0f && factor.y > 0.0f && factor.z > 0.0f))
        return false;
    LinearTerm t = data_.terms[term];
    // Radii r' = f r: B' = D B D with D = diag(1/f) (also for a whole precision matrix).
    const glm::mat3 d(glm::vec3(1.0f / factor.x, 0, 0), glm::vec3(0, 1.0f / factor.y, 0),
                      glm::vec3(0, 0, 1.0f / factor.z));
    t.precision = d * t.precision * d;
    return edit_term(term, t);
}

bool RigDocument::set_angles(std::size_t term, glm::vec2 angles) {
    if (term >= data_.terms.size())
        return false;
    LinearTerm t = data_.terms[term];
    t.angles = angles;
    return edit_term(term, t);
}

bool RigDocument::set_scale(std::size_t term, float scale) {
    if (term >= data_.terms.size() || !std::isfinite(scale))
        return false;
    LinearTerm t = data_.terms[term];
    t.scale = scale;
    return edit_term(term, t);
}

bool RigDocument::add_term(const LinearTerm& term) {
    if (!text_ok_ || !find_au(term.au))
        return false;
    LinearTerm t = term;
    t.mirror_copy = false;
    const std::string statement = rig_statement(t);
    const int after = last_line_of_au(t.au);
    return push(with_line_inserted_after(after > 0 ? after : source_->line_count(), statement));
}

bool RigDocument::duplicate_term(std::size_t term) {
    if (!text_ok_ || term >= data_.terms.size())
        return false;
    const std::size_t own = data_.terms[term].mirror_copy ? term - 1 : term;
    const LinearTerm& t = data_.terms[own];
    return push(with_line_inserted_after(t.line, rig_statement(t)));
}

bool RigDocument::mirror_term(std::size_t term) {
    if (!text_ok_ || term >= data_.terms.size())
        return false;
    const LinearTerm& t = data_.terms[term];
    if (t.mirrored || t.mirror_copy)
        return false;
    LinearTerm m = ::mien::mirror_term(t);
    if (t.side == RigSide::left)
        m.side = RigSide::right;
    else if (t.side == RigSide::right)
        m.side = RigSide::left;
    return push(with_line_inserted_after(t.line, rig_statement(m)));
}

bool RigDocument::remove_term(std::size_t term) {
    if (!text_ok_ || term >= data_.terms.size())
        return false;
    return push(without_line(data_.terms[term].line));
}

// ---------------------------------------------------------------------------------------------
// Non-linear motions.

namespace {

template <class Motion>
bool replaceable(const std::vector<Motion>& list, std::size_t index, bool text_ok) {
    return text_ok && index < list.size() && list[index].line > 0;
}

}  // namespace

bool RigDocument::set_jaw(std::size_t index, const JawMotion& motion) {
    if (!replaceable(data_.jaw, index, text_ok_))
        return false;
    JawMotion m = motion;
    m.au = data_.jaw[index].au;
    return push(with_line(data_.jaw[index].line, rig_statement(m)));
}

bool RigDocument::set_lid(std::size_t index, const LidMotion& motion) {
    if (!replaceable(data_.lids, index, text_ok_))
        return false;
    LidMotion m = motion;
    m.au = data_.lids[index].au;
    return push(with_line(data_.lids[index].line, rig_statement(m)));
}

bool RigDocument::set_eye(std::size_t index, const EyeMotion& motion) {
    if (!replaceable(data_.eyes, index, text_ok_))
        return false;
    EyeMotion m = motion;
    m.au = data_.eyes[index].au;
    return push(with_line(data_.eyes[index].line, rig_statement(m)));
}

bool RigDocument::set_head(std::size_t index, const HeadMotion& motion) {
    if (!replaceable(data_.head, index, text_ok_))
        return false;
    HeadMotion m = motion;
    m.au = data_.head[index].au;
    return push(with_line(data_.head[index].line, rig_statement(m)));
}

bool RigDocument::set_tongue(std::size_t index, const TongueMotion& motion) {
    if (!replaceable(data_.tongue, index, text_ok_))
        return false;
    TongueMotion m = motion;
    m.au = data_.tongue[index].au;
    return push(with_line(data_.tongue[index].line, rig_statement(m)));
}

}  // namespace mien

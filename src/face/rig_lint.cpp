#include "face/rig_lint.h"

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "facs/action_unit.h"

namespace mien {
namespace {

// The landmark-normalised frame (one unit = the interocular distance, origin between the eyes):
// a head reaches about 1.3 units to each side, 2 below the eyes to the chin and 1.6 above them
// to the crown. A centre well past that moves no skin, or only the back of the head.
constexpr float kFaceHalfWidth = 2.0f;
constexpr float kFaceBottom = -3.2f, kFaceTop = 2.6f;
constexpr float kFaceBack = -2.5f, kFaceFront = 1.5f;
// A one-sided term this far over the midline is on the other side of the face.
constexpr float kMidlineTolerance = 0.05f;

class RigLinter {
  public:
    RigLinter(const RigData& data, const SourceFilePtr& source) : data_(data), source_(source) {}

    std::vector<Diagnostic> run() {
        for (const LinearTerm& term : data_.terms) {
            if (!term.mirror_copy)
                check_term(term);
        }
        check_repeated("jaw", data_.jaw);
        check_repeated("lid", data_.lids);
        check_repeated("eye", data_.eyes);
        check_repeated("head", data_.head);
        check_repeated("tongue", data_.tongue);
        check_unmoved();
        return std::move(diagnostics_);
    }

  private:
    // The line's text without its indentation, so the caret starts at the statement.
    Span line_span(int line) const {
        if (!source_ || line < 1 || line > source_->line_count())
            return {};
        const std::string_view text = source_->line(line);
        const std::size_t start = source_->line_start(line);
        std::size_t skip = 0;
        while (skip < text.size() && (text[skip] == ' ' || text[skip] == '\t'))
            ++skip;
        return {start + skip, start + text.size()};
    }

    void warn(int line, std::string message, std::string hint) {
        diagnostics_.push_back(
            make_warning(source_, line_span(line), std::move(message), std::move(hint)));
    }

    void check_term(const LinearTerm& term) {
        const std::string who = "AU" + std::to_string(term.au) + "'s term";
        if (term.scale == 0.0f)
            warn(term.line, who + " has scale 0 and moves nothing",
                 "give it a scale (0.08 face units is about 5 mm) or remove the line");
        const glm::vec3 c = term.centre;
        if (std::abs(c.x) > kFaceHalfWidth || c.y < kFaceBottom || c.y > kFaceTop ||
            c.z < kFaceBack || c.z > kFaceFront) {
            warn(term.line,
                 who + " is centred outside the face (" + number(c.x) + ", " + number(c.y) + ", " +
                     number(c.z) + " face units from the point between the eyes)",
                 "one face unit is the distance between the eye centres; +X is the subject's "
                 "left, +Y up, +Z out of the face");
        }
        if (term.mirrored && c.x < -kMidlineTolerance)
            warn(term.line,
                 who + " is written `mirror` but centred on the subject's right (x " + number(c.x) +
                     "): its mirror image lands on the left",
                 "a `mirror` line gives the left term (x > 0); its right half is made from it");
        else if (!term.mirrored && term.side == RigSide::left && c.x < -kMidlineTolerance)
            warn(term.line,
                 who + " is driven by the left side but centred on the subject's right (x " +
                     number(c.x) + ")",
                 "+X is the subject's left; use `right`, or a positive x");
        else if (term.side == RigSide::right && c.x > kMidlineTolerance)
            warn(term.line,
                 who + " is driven by the right side but centred on the subject's left (x " +
                     number(c.x) + ")",
                 "+X is the subject's left; use `left`, or a negative x");
    }

    template <typename Motion>
    void check_repeated(const char* kind, const std::vector<Motion>& motions) {
        std::map<int, int> first_line;
        for (const Motion& m : motions) {
            const auto [it, inserted] = first_line.emplace(m.au, m.line);
            if (!inserted && m.line > 0)
                warn(m.line,
                     std::string("a second ") + kind + " motion for AU" + std::to_string(m.au) +
                         " (the first is on line " + std::to_string(it->second) + "): the two add",
                     "write one line with their sum, unless adding them is meant");
        }
    }

    void check_unmoved() {
        std::set<int> moved;
        for (const auto& t : data_.terms)
            moved.insert(t.au);
        auto add = [&](const auto& motions) {
            for (const auto& m : motions)
                moved.insert(m.au);
        };
        add(data_.jaw);
        add(data_.lids);
        add(data_.eyes);
        add(data_.head);
        add(data_.tongue);
        std::string missing;
        int count = 0;
        for (const ActionUnit& au : au_catalogue()) {
            if (moved.count(au.number))
                continue;
            missing += (missing.empty() ? "" : ", ") + std::to_string(au.number);
            ++count;
        }
        if (count == 0)
            return;
        Diagnostic note;
        note.severity = Severity::note;
        note.file = source_;
        note.message = std::to_string(count) + (count == 1 ? " AU" : " AUs") +
                       " of mien's catalogue " + (count == 1 ? "is" : "are") +
                       " not moved by this rig: " + missing;
        note.hint =
            "a face with this rig shows nothing for them (see assets/rig/default_rig.txt "
            "for a term or motion of each)";
        diagnostics_.push_back(std::move(note));
    }

    static std::string number(float v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.2f", static_cast<double>(v));
        return text;
    }

    const RigData& data_;
    const SourceFilePtr& source_;
    std::vector<Diagnostic> diagnostics_;
};

}  // namespace

std::vector<Diagnostic> lint_rig_data(const RigData& data, const SourceFilePtr& source) {
    return RigLinter(data, source).run();
}

}  // namespace mien

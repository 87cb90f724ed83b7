#include "suggest/strip_emblems.h"

namespace mien {
namespace {

bool blank(char c) {
    return c == ' ' || c == '\t';
}
bool line_end(char c) {
    return c == '\n' || c == '\r';
}

}  // namespace

std::string strip_emblems(const Script& script) {
    const std::string_view text = script.file->text();
    std::string out;
    out.reserve(text.size());
    std::size_t copied = 0;
    for (const Emblem& e : script.emblems) {
        if (e.kind == EmblemKind::pause)
            continue;
        out.append(text.substr(copied, e.span.begin - copied));
        std::size_t after = e.span.end;
        const bool blank_before = out.empty() || blank(out.back()) || line_end(out.back());
        if (blank_before) {
            while (after < text.size() && blank(text[after]))
                ++after;
            // At the end of a line, drop the blanks that led to the emblem too.
            if (after == text.size() || line_end(text[after])) {
                while (!out.empty() && blank(out.back()))
                    out.pop_back();
                // A line that held only emblems goes with its line end: left empty, it would
                // be a blank line, which splits a paragraph.
                if (out.empty() || line_end(out.back())) {
                    if (after < text.size() && text[after] == '\r')
                        ++after;
                    if (after < text.size() && text[after] == '\n')
                        ++after;
                }
            }
        } else if (after < text.size() && !blank(text[after]) && !line_end(text[after])) {
            out += ' ';  // `Hi{nod}there`: two words still
        }
        copied = after;
    }
    out.append(text.substr(copied));
    return out;
}

}  // namespace mien

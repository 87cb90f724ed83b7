#include "face/shape_mapping.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "face/data_file.h"
#include "facs/action_unit.h"
#include "source/closest_names.h"
#include "source/limits.h"
#include "source/line_words.h"

namespace mien {
namespace {

// docs/limits.md says why.
constexpr InputLimit kShapeMapping{1 * input_limits::kMiB, "a shape mapping"};

bool looks_numeric(std::string_view t) {
    return !t.empty() && (std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '-' ||
                          t[0] == '+' || t[0] == '.');
}

class Parser {
  public:
    explicit Parser(SourceFilePtr source) : source_(std::move(source)) {
        result_.mapping.source = source_;
    }

    ShapeMappingResult run() {
        const std::string_view text = source_->text();
        bool header_seen = false;
        std::size_t offset = 0;
        int line = 0;
        while (offset <= text.size()) {
            std::size_t end = text.find('\n', offset);
            if (end == std::string_view::npos)
                end = text.size();
            ++line;
            const std::vector<LineWord> words =
                split_line_words(text.substr(offset, end - offset), offset);
            if (!words.empty()) {
                if (!header_seen) {
                    header_seen = true;
                    if (words[0].text != "mien-shape-mapping" || words.size() != 2 ||
                        words[1].text != "1") {
                        error(words[0],
                              "a shape mapping starts with the line 'mien-shape-mapping 1'",
                              "this file is not a mien shape mapping, or of a version this mien "
                              "cannot read");
                        break;
                    }
                } else {
                    statement(words, line, end);
                }
            }
            if (end == text.size())
                break;
            offset = end + 1;
        }
        if (!header_seen) {
            result_.diagnostics.push_back(
                make_error(source_, Span{0, 0}, "empty shape mapping",
                           "a shape mapping starts with the line 'mien-shape-mapping 1'"));
        }
        return std::move(result_);
    }

  private:
    void error(const LineWord& w, std::string message, std::string hint = {}) {
        result_.diagnostics.push_back(make_error(source_, Span{w.offset, w.offset + w.text.size()},
                                                 std::move(message), std::move(hint)));
    }
    void warning(const LineWord& w, std::string message, std::string hint = {}) {
        result_.diagnostics.push_back(make_warning(source_,
                                                   Span{w.offset, w.offset + w.text.size()},
                                                   std::move(message), std::move(hint)));
    }

    // "12 L: a 1 b 0.5", "12L: a", "17: a", "12 L : a": the AU, its side, a colon, then shapes.
    void statement(const std::vector<LineWord>& words, int line, std::size_t line_end) {
        // Split the words at the first colon, wherever it is written.
        std::vector<LineWord> head, tail;
        bool colon = false;
        for (const LineWord& w : words) {
            if (colon) {
                tail.push_back(w);
                continue;
            }
            const std::size_t at = w.text.find(':');
            if (at == std::string_view::npos) {
                head.push_back(w);
                continue;
            }
            colon = true;
            if (at > 0)
                head.push_back({w.text.substr(0, at), w.offset});
            if (at + 1 < w.text.size())
                tail.push_back({w.text.substr(at + 1), w.offset + at + 1});
        }
        if (!colon) {
            error(words[0], "expected 'AU [L|R]: SHAPE [WEIGHT] ...'",
                  "a colon separates the AU and its side from the shapes, as in "
                  "'12 L: mouthSmile_L 1.0'");
            return;
        }
        if (head.empty()) {
            error(words[0], "the line names no action unit before the colon");
            return;
        }
        // The AU, with the side possibly glued to it ("12L").
        LineWord au_word = head[0];
        std::string_view side_text;
        std::size_t side_offset = 0;
        if (!au_word.text.empty() && (au_word.text.back() == 'L' || au_word.text.back() == 'R') &&
            head.size() == 1) {
            side_text = au_word.text.substr(au_word.text.size() - 1);
            side_offset = au_word.offset + au_word.text.size() - 1;
            au_word.text.remove_suffix(1);
        } else if (head.size() >= 2) {
            side_text = head[1].text;
            side_offset = head[1].offset;
        }
        float au_value = 0.0f;
        if (!finite_float(au_word.text, au_value) || au_value != std::floor(au_value) ||
            !find_au(static_cast<int>(au_value))) {
            error(au_word, "'" + std::string(au_word.text) + "' is not an action unit mien knows",
                  "see `mien aus` for the catalogue");
            return;
        }
        const int au = static_cast<int>(au_value);
        MappingSide side = MappingSide::both;
        if (!side_text.empty()) {
            const LineWord side_word{side_text, side_offset};
            if (side_text == "L" || side_text == "l")
                side = MappingSide::left;
            else if (side_text == "R" || side_text == "r")
                side = MappingSide::right;
            else {
                error(side_word, "unknown side '" + std::string(side_text) + "'",
                      "write L (the subject's left), R (the right), or nothing for both");
                return;
            }
            if (head.size() > 2) {
                error(head[2], "unexpected '" + std::string(head[2].text) + "' before the colon",
                      "a line is 'AU [L|R]: SHAPE [WEIGHT] ...'");
                return;
            }
        }
        if (tail.empty()) {
            result_.diagnostics.push_back(make_error(
                source_, Span{line_end, line_end}, "AU" + std::to_string(au) + " names no shape",
                "list its shapes after the colon, each with an optional weight"));
            return;
        }
        for (std::size_t i = 0; i < tail.size();) {
            const LineWord& name = tail[i];
            if (looks_numeric(name.text)) {
                error(name,
                      "expected a shape name, not the number '" + std::string(name.text) + "'",
                      "a weight follows the shape it weighs: 'mouthSmile_L 1.0'");
                return;
            }
            ShapeLink link;
            link.au = au;
            link.side = side;
            link.shape = std::string(name.text);
            link.shape_span = Span{name.offset, name.offset + name.text.size()};
            link.line = line;
            ++i;
            if (i < tail.size() && looks_numeric(tail[i].text)) {
                if (!finite_float(tail[i].text, link.weight)) {
                    error(tail[i], "'" + std::string(tail[i].text) + "' is not a number");
                    return;
                }
                ++i;
            }
            for (const ShapeLink& earlier : result_.mapping.links) {
                if (earlier.au == au && earlier.side == side && earlier.shape == link.shape) {
                    warning(name,
                            "'" + link.shape + "' is already part of AU" + std::to_string(au) +
                                " on this side (line " + std::to_string(earlier.line) + ")",
                            "the weights add up");
                    break;
                }
            }
            result_.mapping.links.push_back(std::move(link));
        }
    }

    SourceFilePtr source_;
    ShapeMappingResult result_;
};

}  // namespace

std::vector<int> ShapeMapping::aus() const {
    std::set<int> set;
    for (const ShapeLink& l : links)
        set.insert(l.au);
    return {set.begin(), set.end()};
}

std::vector<const ShapeLink*> ShapeMapping::links_of(int au) const {
    std::vector<const ShapeLink*> out;
    for (const ShapeLink& l : links)
        if (l.au == au)
            out.push_back(&l);
    return out;
}

ShapeMappingResult parse_shape_mapping(const SourceFilePtr& source) {
    return Parser(source).run();
}

ShapeMappingResult load_shape_mapping(const std::string& path) {
    return load_data_file<ShapeMappingResult>(path, kShapeMapping, "shape mapping",
                                              parse_shape_mapping);
}

std::vector<Diagnostic> check_shape_names(const ShapeMapping& mapping,
                                          const std::vector<std::string>& available,
                                          const std::string& where) {
    std::vector<Diagnostic> out;
    const std::set<std::string, std::less<>> names(available.begin(), available.end());
    for (const ShapeLink& l : mapping.links) {
        if (names.count(l.shape))
            continue;
        const std::string near = did_you_mean(closest_names(l.shape, available));
        if (!near.empty()) {
            out.push_back(make_error(mapping.source, l.shape_span,
                                     "no shape '" + l.shape + "' in " + where, near));
        } else {
            out.push_back(
                make_warning(mapping.source, l.shape_span, "no shape '" + l.shape + "' in " + where,
                             "AU" + std::to_string(l.au) +
                                 " moves without it (the shapes are the files in " + where + ")"));
        }
    }
    return out;
}

std::string shape_name_key(std::string_view name) {
    std::string key;
    for (const char c : name) {
        if (c == '_' || c == '-' || c == '.' || c == ' ')
            continue;
        key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    auto ends_with = [&](std::string_view end) {
        return key.size() > end.size() &&
               key.compare(key.size() - end.size(), end.size(), end) == 0;
    };
    if (ends_with("left"))
        key.replace(key.size() - 4, 4, "l");
    else if (ends_with("right"))
        key.replace(key.size() - 5, 5, "r");
    return key;
}

std::vector<std::string> resolve_shape_names(const ShapeMapping& mapping,
                                             const std::vector<std::string>& available) {
    std::map<std::string, std::string, std::less<>> by_key;
    for (const std::string& name : available)
        by_key.emplace(shape_name_key(name), name);  // the first of a key wins: a fixed choice
    const std::set<std::string, std::less<>> exact(available.begin(), available.end());
    std::vector<std::string> out;
    out.reserve(mapping.links.size());
    for (const ShapeLink& l : mapping.links) {
        if (exact.count(l.shape)) {
            out.push_back(l.shape);
            continue;
        }
        const auto it = by_key.find(shape_name_key(l.shape));
        out.push_back(it == by_key.end() ? std::string() : it->second);
    }
    return out;
}

std::map<std::string, float> shape_weights(const ShapeMapping& mapping, const AuFrame& frame) {
    std::map<std::string, float> out;
    for (const ShapeLink& l : mapping.links) {
        const Side side = l.side == MappingSide::left    ? Side::left
                          : l.side == MappingSide::right ? Side::right
                                                         : Side::both;
        const float tau = frame.get(l.au, side);
        if (tau != 0.0f)
            out[l.shape] += tau * l.weight;
    }
    return out;
}

}  // namespace mien

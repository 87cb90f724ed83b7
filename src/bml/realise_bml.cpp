#include "bml/realise_bml.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "bml/xml_document.h"
#include "facs/action_unit.h"
#include "source/closest_names.h"
#include "source/limits.h"

namespace mien {
namespace {

// ---- small text helpers ------------------------------------------------------------------------

std::string lower(std::string_view text) {
    std::string out(text);
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
}

std::string_view trim(std::string_view text) {
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos)
        return {};
    const std::size_t last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

// A whole decimal number, signed, with an optional fraction: "-0.5639", "2", "+1.5".
std::optional<double> parse_number(std::string_view text) {
    text = trim(text);
    if (!text.empty() && text.front() == '+')
        text.remove_prefix(1);
    if (text.empty())
        return std::nullopt;
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

// "500ms", "0.5s", "1.2" (seconds): an SSML time.
std::optional<double> parse_seconds(std::string_view text) {
    text = trim(text);
    double scale = 1.0;
    if (text.size() > 2 && text.substr(text.size() - 2) == "ms") {
        text.remove_suffix(2);
        scale = 0.001;
    } else if (text.size() > 1 && text.back() == 's') {
        text.remove_suffix(1);
    }
    const auto value = parse_number(text);
    if (!value || *value < 0)
        return std::nullopt;
    return *value * scale;
}

// "+250ms", "-564ms": a mien offset or duration in whole milliseconds. A BML time past the
// longest performance (start="1e300") is held just past it, so that the script's length check
// refuses it at its place instead of the conversion overflowing.
long long whole_ms(double seconds) {
    constexpr double kBeyond = 2.0 * kLongestPerformanceSeconds;
    return std::llround(std::clamp(seconds, -kBeyond, kBeyond) * 1000.0);
}

std::string signed_ms(double seconds) {
    const long long ms = whole_ms(seconds);
    return (ms < 0 ? "-" : "+") + std::to_string(ms < 0 ? -ms : ms) + "ms";
}

// A percentage for a FACS code or an intensity: "80", "33.3".
std::string percent_text(double fraction) {
    const double percent = std::round(fraction * 1000.0) / 10.0;
    char buffer[32];
    if (percent == std::floor(percent))
        std::snprintf(buffer, sizeof buffer, "%.0f", percent);
    else
        std::snprintf(buffer, sizeof buffer, "%.1f", percent);
    return buffer;
}

// The head's rotations on mien's default rig at 100 % (assets/rig/default_rig.txt): AU51/52 turn
// it, AU53/54 raise and lower it, AU55/56 tilt it.
constexpr double kRigHeadYawDegrees = 30.0;
constexpr double kRigHeadPitchRollDegrees = 20.0;

// ---- the behaviours, before they are written
// ------------------------------------------------------

// A moment of the performance as the script can say it: before the beat `at` (a word or pause
// of the realised speech; beats.size() is after the last) and `offset` seconds later. A script
// has no absolute time: a number in BML is an offset from its block's first beat.
struct Moment {
    std::size_t at = 0;
    double offset = 0.0;
};

struct Beat {
    bool pause = false;
    std::string text;  // a word as the script writes it (escaped), or a pause's emblem
    Span bml;          // where it is in the BML
    double pause_seconds = 0.0;
    std::size_t block = 0;
    bool unused = false;  // a speechless block's pause that no behaviour needs: not written
};

// One emblem to write: a point, or a span's opening and its close.
struct Emblem {
    std::string head;                 // an entry's name or a FACS code
    std::optional<double> intensity;  // a fraction; none: as the entry is
    Moment start;
    std::optional<Moment> close;     // a span: closed before this beat, with this offset
    std::optional<double> duration;  // a point: its length in seconds
    double rise = 0.25;              // seconds from its start to its apex (a span's attack)
    Span bml;
    std::string id;
    std::string element;
};

// A <constraint>'s demand on one behaviour's sync point: at (align), no later than (before) or no
// earlier than (after) the anchor. <synchronize ref="s1:tm2"><sync ref="h1:stroke"/> aligns
// h1's stroke with s1:tm2; <before ref="s1:tm3"><sync ref="h1:end"/> keeps h1's end before it.
struct Constraint {
    enum class Kind { align, before, after };
    Kind kind = Kind::align;
    std::string point;                     // of the behaviour: "stroke", "end", ...
    double offset = 0.0;                   // its own offset: h1:end+0.2 is at the anchor
    const XmlAttribute* anchor = nullptr;  // the reference it is held to
    const XmlAttribute* at = nullptr;      // the <sync ref> that names the behaviour
};

// What the realiser knows of one behaviour once its sync references are resolved.
struct Timing {
    Moment start;
    std::optional<Moment> end;
};

struct Block {
    const XmlElement* element = nullptr;
    std::string id;
    std::size_t first_beat = 0;            // where its numbers count from
    std::size_t end_beat = 0;              // one past its last beat
    std::optional<std::size_t> own_pause;  // a pause beat that gives a speechless block its time
    std::map<std::string, Moment> syncs;   // "s1:tm3" -> the beat after the sync point
    std::map<std::string, const XmlElement*> behaviours;  // id -> element (the first of an id)
    std::vector<const XmlElement*> gazes;                 // <gaze> and <gazeShift>, in order
    std::map<std::string, Timing> resolved;               // id -> its timing, once known
    std::set<std::string> resolving;                      // cycle guard
    std::map<std::string, std::vector<struct Constraint>> constraints;  // id -> on that behaviour
};

class Realiser {
  public:
    Realiser(const XmlDocument& document, const Lexicon& lexicon, const BmlOptions& options,
             BmlRealisation& out)
        : doc_(document), lexicon_(lexicon), options_(options), out_(out), file_(document.file) {}

    void run() {
        const XmlElement& root = doc_.root();
        std::vector<const XmlElement*> blocks;
        if (root.local() == "bml") {
            blocks.push_back(&root);
        } else {
            for (const XmlElement* child : doc_.child_elements(root)) {
                if (child->local() == "bml")
                    blocks.push_back(child);
                else
                    not_realised(*child, "is not BML");
            }
            if (blocks.empty()) {
                out_.diagnostics.push_back(make_error(
                    file_, root.name_span,
                    "not a BML file: <" + root.name + "> holds no <bml> block",
                    "a BML file is a <bml> element, or a wrapper such as SmartBody's <act> or "
                    "Greta's <fml-apml> around <bml> elements"));
                return;
            }
        }
        for (const XmlElement* block : blocks)
            realise_block(*block);
        check_fixed_constraints();
        finish_not_realised();
        write_script();
    }

  private:
    // ---- diagnostics
    // -----------------------------------------------------------------------------

    void warn(Span span, std::string message, std::string hint = {}) {
        out_.diagnostics.push_back(make_warning(file_, span, std::move(message), std::move(hint)));
    }
    void note(Span span, std::string message) {
        out_.diagnostics.push_back(
            Diagnostic{Severity::note, std::move(message), file_, span, {}, {}});
    }

    // One warning per kind of element not realised: at its first occurrence, with the others as
    // related locations, so that nine <pitchaccent>s are one warning, not nine.
    void not_realised(const XmlElement& element, const std::string& why) {
        const std::string key = element.name;
        auto found = not_realised_.find(key);
        if (found == not_realised_.end()) {
            not_realised_order_.push_back(key);
            not_realised_[key] = {&element, why, {}};
        } else {
            found->second.others.push_back(&element);
        }
    }

    void finish_not_realised() {
        for (const std::string& key : not_realised_order_) {
            const NotRealised& n = not_realised_[key];
            std::string also;
            for (std::size_t i = 0; i < n.others.size() && i < 12; ++i) {
                also += (i == 0 ? "" : ", ") +
                        std::to_string(file_->line_column(n.others[i]->span.begin).line);
            }
            if (n.others.size() > 12)
                also += " and " + std::to_string(n.others.size() - 12) + " more";
            out_.diagnostics.push_back(make_warning(
                file_, n.first->name_span,
                "<" + n.first->name + "> " + n.why + ": not realised" +
                    (n.others.empty() ? std::string()
                                      : " (nor the " + std::to_string(n.others.size()) +
                                            " more, at lines " + also + ")"),
                hint_for(n.first->local())));
        }
    }

    static std::string hint_for(std::string_view local) {
        if (local == "gesture" || local == "pointing" || local == "posture" ||
            local == "postureShift" || local == "locomotion" || local == "gestureShift")
            return "mien animates a face and head; a body behaviour has nothing to move";
        if (local == "pitchaccent" || local == "boundary" || local == "prosody" ||
            local == "emphasis")
            return "the speech's prosody is espeak-ng's own";
        if (local == "lips")
            return "the mouth follows mien's lip sync of the speech; --lips bml makes it follow "
                   "these visemes instead";
        return "docs/bml.md lists the behaviours mien realises";
    }

    // ---- blocks --------------------------------------------------------------------------------

    void realise_block(const XmlElement& element) {
        Block block;
        block.element = &element;
        if (const XmlAttribute* id = element.attribute("id"))
            block.id = id->value;
        const bool append = composes_after(element);
        block.first_beat = append ? beats_.size() : 0;
        const std::size_t speech_begin = beats_.size();

        // Collect the behaviours first, so that references between them resolve in any order.
        std::vector<const XmlElement*> children;
        collect_behaviours(element, children);
        for (const XmlElement* child : children) {
            if (child->local() == "constraint")
                continue;
            if (const XmlAttribute* id = child->attribute("id"))
                block.behaviours.emplace(id->value, child);
            if (child->local() == "gaze" || child->local() == "gazeShift")
                block.gazes.push_back(child);
        }
        for (const XmlElement* child : children) {
            if (child->local() == "constraint")
                read_constraint(*child, block);
        }
        bool has_speech = false;
        for (const XmlElement* child : children) {
            if (child->local() == "speech") {
                if (!append && speech_begin > 0 && !has_speech && !warned_merge_speech_) {
                    warn(child->name_span,
                         "this speech would overlap the speech of an earlier block (" +
                             composition_name(element) + "): it follows it instead",
                         "one voice says one thing at a time; give the block "
                         "composition=\"append\" to say so");
                    warned_merge_speech_ = true;
                }
                realise_speech(*child, block, blocks_.size());
                has_speech = true;
            }
        }
        if (!has_speech && (append || beats_.empty())) {
            // A block without speech still takes time: a pause as long as its behaviours.
            block.own_pause = beats_.size();
            block.first_beat = beats_.size();
            Beat pause;
            pause.pause = true;
            pause.bml = element.name_span;
            pause.block = blocks_.size();
            beats_.push_back(pause);
        }
        block.end_beat = beats_.size();
        blocks_.push_back(std::move(block));
        Block& b = blocks_.back();

        for (const XmlElement* child : children)
            realise_behaviour(*child, b);

        if (b.own_pause) {
            double longest = 0.0;
            bool used = false;
            for (const Emblem& e : emblems_) {
                if (e.start.at != *b.own_pause)
                    continue;
                used = true;
                if (!e.close)
                    longest = std::max(longest, e.start.offset + length_of(e));
            }
            // A block that realised nothing (an interrupt, emitters) takes no time.
            beats_[*b.own_pause].unused = !used;
            beats_[*b.own_pause].pause_seconds = std::clamp(longest, 0.1, 3600.0);
        }
    }

    // The elements of a block that are behaviours: its children, and those of SmartBody's
    // <act> or any wrapper the block nests them in.
    void collect_behaviours(const XmlElement& element, std::vector<const XmlElement*>& into) {
        for (const XmlElement* child : doc_.child_elements(element)) {
            if (child->local() == "act" || child->local() == "required")
                collect_behaviours(*child, into);
            else
                into.push_back(child);
        }
    }

    std::string composition_name(const XmlElement& element) const {
        if (const XmlAttribute* c = element.attribute("composition"))
            return "composition=\"" + c->value + "\"";
        return "merged, BML's default";
    }

    // Whether the block starts after the blocks before it (append, ASAP's appendAfter and
    // chunkAfter, and replace, which in a file played whole means the same), or with them.
    bool composes_after(const XmlElement& element) {
        bool after = false;
        if (const XmlAttribute* c = element.attribute("composition")) {
            const std::string value = lower(trim(c->value));
            if (value == "append" || value == "append-after") {
                after = true;
            } else if (value == "replace") {
                warn(c->span,
                     "composition=\"replace\" stops what plays before; a file is played whole, so "
                     "this block follows the blocks before it");
                after = true;
            } else if (value != "merge" && value != "blend") {
                warn(c->value_span, "unknown composition '" + c->value + "': read as merge",
                     "BML's compositions are merge, append and replace");
            }
        }
        for (const char* name : {"appendAfter", "chunkAfter"}) {
            if (const XmlAttribute* a = element.attribute(name)) {
                after = true;
                for (const std::string& id : split_ids(a->value)) {
                    if (std::none_of(blocks_.begin(), blocks_.end(),
                                     [&](const Block& b) { return b.id == id; }))
                        warn(a->value_span,
                             "no block '" + id + "' before this one: it follows the last block",
                             "in a file, blocks play in order; " + std::string(name) +
                                 " names an earlier block's id");
                }
            }
        }
        if (const XmlAttribute* a = element.attribute("interrupt")) {
            warn(a->span,
                 "interrupt is not realised: mien plays every block of a file, none is stopped",
                 "interrupting belongs to a realiser that runs blocks live; leave the interrupted "
                 "block out of the file instead");
        }
        return after;
    }

    static std::vector<std::string> split_ids(std::string_view text) {
        std::vector<std::string> ids;
        std::string current;
        for (char c : text) {
            if (c == ',' || c == ' ' || c == '\t') {
                if (!current.empty())
                    ids.push_back(current);
                current.clear();
            } else {
                current += c;
            }
        }
        if (!current.empty())
            ids.push_back(current);
        return ids;
    }

    // ---- speech --------------------------------------------------------------------------------

    void realise_speech(const XmlElement& speech, Block& block, std::size_t block_index) {
        std::string id;
        if (const XmlAttribute* a = speech.attribute("id"))
            id = a->value;
        language(speech);
        const std::size_t first = beats_.size();
        speech_content(speech, id, block, block_index);
        if (beats_.size() == first)
            warn(speech.name_span, "this speech says nothing");
        if (!id.empty()) {
            block.syncs[id + ":start"] = {first, 0.0};
            block.syncs[id + ":end"] = {beats_.size(), 0.0};
        }
    }

    void language(const XmlElement& speech) {
        const XmlAttribute* a = speech.attribute("language");
        if (!a)
            a = speech.attribute("lang");
        if (!a || trim(a->value).empty())
            return;
        static const std::map<std::string, std::string> kNames = {
            {"english", "en"}, {"french", "fr"},  {"german", "de"}, {"dutch", "nl"},
            {"italian", "it"}, {"spanish", "es"}, {"polish", "pl"}, {"portuguese", "pt"},
            {"swedish", "sv"}, {"russian", "ru"}, {"greek", "el"},  {"japanese", "ja"},
            {"chinese", "cmn"}};
        std::string value = lower(trim(a->value));
        std::string voice;
        if (const auto found = kNames.find(value); found != kNames.end()) {
            voice = found->second;
        } else if ((value.size() == 2 || (value.size() == 5 && value[2] == '-')) &&
                   std::all_of(value.begin(), value.end(),
                               [](char c) { return (c >= 'a' && c <= 'z') || c == '-'; })) {
            voice = value;
        } else {
            warn(a->value_span, "unknown language '" + a->value + "': the voice is mien's default",
                 "give a language as 'english' or a code such as 'en-us'");
            return;
        }
        if (voice_.empty())
            voice_ = voice;
        else if (voice_ != voice)
            warn(a->value_span, "a second language '" + a->value +
                                    "': the whole file is spoken as '" + voice_ + "'");
    }

    void speech_content(const XmlElement& element, const std::string& speech_id, Block& block,
                        std::size_t block_index) {
        for (const XmlNode& node : element.children) {
            if (node.kind == XmlNodeKind::text) {
                add_words(node, block_index);
                continue;
            }
            const XmlElement& child = doc_.elements[node.element];
            const std::string_view local = child.local();
            if (local == "text" || local == "s" || local == "p" || local == "speak" ||
                local == "sentence") {
                speech_content(child, speech_id, block, block_index);
            } else if (local == "sync" || local == "tm" || local == "mark") {
                const XmlAttribute* a = child.attribute(local == "mark" ? "name" : "id");
                if (!a && local == "mark")
                    a = child.attribute("id");
                if (!a) {
                    warn(child.name_span, "<" + child.name + "> without an id marks nothing");
                    continue;
                }
                block.syncs[speech_id + ":" + a->value] = {beats_.size(), 0.0};
            } else if (local == "break") {
                realise_break(child, block_index);
            } else if (local == "description") {
                // Greta's and BML's descriptions are for other realisers.
            } else {
                not_realised(child, local == "pitchaccent" || local == "boundary"
                                        ? "sets prosody"
                                        : "inside speech is not known to mien; its text is spoken");
                speech_content(child, speech_id, block, block_index);
            }
        }
    }

    void realise_break(const XmlElement& element, std::size_t block_index) {
        double seconds = 0.5;
        if (const XmlAttribute* time = element.attribute("time")) {
            const auto value = parse_seconds(time->value);
            if (!value) {
                warn(time->value_span, "break time '" + time->value + "' is not a time: 500 ms",
                     "write time=\"500ms\" or time=\"1.5s\"");
            } else {
                seconds = *value;
            }
        } else if (const XmlAttribute* strength = element.attribute("strength")) {
            static const std::map<std::string, double> kStrengths = {
                {"none", 0.0},   {"x-weak", 0.1},  {"weak", 0.25},
                {"medium", 0.5}, {"strong", 0.75}, {"x-strong", 1.0}};
            const auto found = kStrengths.find(lower(trim(strength->value)));
            if (found == kStrengths.end())
                warn(strength->value_span, "unknown break strength '" + strength->value + "'");
            else
                seconds = found->second;
        }
        if (seconds <= 0.0)
            return;
        seconds = std::min(seconds, 3600.0);
        Beat pause;
        pause.pause = true;
        pause.pause_seconds = seconds;
        pause.bml = element.name_span;
        pause.block = block_index;
        beats_.push_back(pause);
    }

    // A word as a script writes it: braces, backslashes, '#' and '@' escaped, and a word that
    // is a dictionary symbol ("<3") escaped so that it is said, not shown.
    std::string script_word(std::string_view word) const {
        std::string out;
        if (lexicon_.find_symbol(word))
            out += '\\';
        for (char c : word) {
            if (c == '{' || c == '}' || c == '\\' || c == '#' || c == '@')
                out += '\\';
            out += c;
        }
        return out;
    }

    void add_words(const XmlNode& node, std::size_t block_index) {
        const std::string_view text = node.text;
        // Where the decoded text is the text as written (no references, no "\r"), a word's
        // offset in it is its offset in the file.
        const std::string_view raw = file_->text().substr(node.span.begin, node.span.size());
        const bool exact = raw == text;
        // Control characters (XML allows U+007F and, as references, others) separate words like
        // blanks: a script may not hold them, and they are not spoken.
        auto gap = [](char c) {
            const auto u = static_cast<unsigned char>(c);
            return u <= 0x20 || u == 0x7F;
        };
        bool warned = false;
        std::size_t i = 0;
        while (i < text.size()) {
            while (i < text.size() && gap(text[i])) {
                const auto u = static_cast<unsigned char>(text[i]);
                if (!warned && u != ' ' && u != '\t' && u != '\n' && u != '\r') {
                    warn(exact ? Span{node.span.begin + i, node.span.begin + i + 1} : node.span,
                         "a control character in the text is not spoken: left out");
                    warned = true;
                }
                ++i;
            }
            const std::size_t begin = i;
            while (i < text.size() && !gap(text[i]))
                ++i;
            if (i == begin)
                continue;
            Beat word;
            word.text = script_word(text.substr(begin, i - begin));
            word.bml = exact ? Span{node.span.begin + begin, node.span.begin + i} : node.span;
            word.block = block_index;
            beats_.push_back(std::move(word));
        }
    }

    // ---- sync references
    // -------------------------------------------------------------------------

    // Resolves "s1:tm3", "s1:tm3+0.5", "h1:end-0.2", "2.5" or "-0.56" in `block`. Null (with a
    // warning) when it names nothing.
    std::optional<Moment> resolve_reference(const XmlAttribute& attribute, Block& block) {
        const std::string_view text = trim(attribute.value);
        if (const auto number = parse_number(text))
            return Moment{block.first_beat, *number};
        // A trailing offset: the last '+' or '-' after which a number follows.
        std::string_view reference = text;
        double offset = 0.0;
        for (std::size_t i = text.size(); i-- > 1;) {
            if (text[i] != '+' && text[i] != '-')
                continue;
            if (const auto value = parse_number(text.substr(i))) {
                reference = trim(text.substr(0, i));
                offset = *value;
            }
            break;
        }
        const std::size_t colon = reference.rfind(':');
        if (colon == std::string_view::npos || colon == 0 || colon + 1 == reference.size()) {
            warn(attribute.value_span,
                 "'" + attribute.value + "' is neither a time nor a sync reference",
                 "write a time in seconds (1.5), or behaviour:syncpoint (s1:start, h1:end), "
                 "with an optional +/- offset in seconds (s1:tm2+0.3)");
            return std::nullopt;
        }
        std::string target(reference.substr(0, colon));
        const std::string point(reference.substr(colon + 1));
        Block* in = &block;
        // "bml1:s1:tm2": a sync point of another block.
        if (const std::size_t first = target.find(':'); first != std::string::npos) {
            const std::string block_id = target.substr(0, first);
            target = target.substr(first + 1);
            in = nullptr;
            for (Block& b : blocks_) {
                if (b.id == block_id)
                    in = &b;
            }
            if (!in) {
                warn(attribute.value_span, "no block '" + block_id + "' before this one");
                return std::nullopt;
            }
        }
        if (const auto sync = in->syncs.find(target + ":" + point); sync != in->syncs.end())
            return Moment{sync->second.at, sync->second.offset + offset};
        if (const auto behaviour = in->behaviours.find(target); behaviour != in->behaviours.end()) {
            if (behaviour->second->local() == "speech") {
                warn(attribute.value_span,
                     "the speech '" + target + "' has no sync point '" + point + "'",
                     suggest(point, [&] { return sync_names(*in, target); }));
                return std::nullopt;
            }
            const std::optional<Timing> timing = timing_of(target, *in);
            if (!timing)
                return std::nullopt;
            const bool at_end =
                point == "stroke_end" || point == "strokeEnd" || point == "relax" || point == "end";
            if (!at_end && point != "start" && point != "ready" && point != "stroke_start" &&
                point != "strokeStart" && point != "stroke") {
                warn(attribute.value_span, "'" + point + "' is not a BML sync point",
                     "BML's sync points are start, ready, stroke_start, stroke, stroke_end, "
                     "relax and end");
                return std::nullopt;
            }
            // ready and the strokes are the behaviour's apex: its start and its rise.
            Moment moment =
                point_of(*timing, point, rise_of(*behaviour->second), *behaviour->second);
            moment.offset += offset;
            return moment;
        }
        warn(attribute.value_span, "no behaviour '" + target + "' in this block",
             suggest(target, [&] {
                 std::vector<std::string> names;
                 for (const auto& [id, element] : in->behaviours)
                     names.push_back(id);
                 return names;
             }));
        return std::nullopt;
    }

    // "did you mean ..." for the first few unknown names only: each costs a pass over every
    // name of the block, and a file of thousands of bad references must stay linear.
    template <typename Names>
    std::string suggest(std::string_view name, Names&& names) {
        if (suggestions_ >= 20)
            return {};
        ++suggestions_;
        return did_you_mean(closest_names(name, names()));
    }

    std::vector<std::string> sync_names(const Block& block, const std::string& speech) const {
        std::vector<std::string> names;
        for (const auto& [key, moment] : block.syncs) {
            if (key.compare(0, speech.size() + 1, speech + ":") == 0)
                names.push_back(key.substr(speech.size() + 1));
        }
        return names;
    }

    // The own length of a behaviour without an end: its entry's duration, else a second.
    double duration_of(const XmlElement& element) const {
        if (const XmlAttribute* lexeme = element.attribute("lexeme")) {
            if (const LexiconEntry* entry = lexicon_.find_name(bml_name(lexeme->value)))
                return std::chrono::duration<double>(entry->duration).count();
        }
        return 1.0;
    }

    // The time from a behaviour's start to its apex, as it is realised: its entry's rise, else a
    // FACS code's (250 ms). Found without warnings (the behaviour's own realisation warns).
    double rise_of(const XmlElement& element) const {
        const XmlAttribute* lexeme = element.attribute("lexeme");
        if (!lexeme && element.local() == "face") {
            for (const XmlElement* child : doc_.child_elements(element)) {
                if (child->local() == "lexeme" && (lexeme = child->attribute("lexeme")))
                    break;
            }
        }
        std::string name = lexeme ? bml_name(lexeme->value) : std::string();
        if (element.local() == "blink")
            name = "blink";
        if (const LexiconEntry* entry = name.empty() ? nullptr : lexicon_.find_name(name))
            return std::chrono::duration<double>(entry->onset_time()).count();
        return 0.25;
    }

    // A behaviour's timing, from its sync attributes: it starts at `start`, else at `ready` or
    // `stroke_start` or `stroke` less the rise (`rise` seconds), and ends at `end`, else at
    // `relax` or `stroke_end`.
    std::optional<Timing> timing_of(const std::string& id, Block& block) {
        if (const auto found = block.resolved.find(id); found != block.resolved.end())
            return found->second;
        const auto behaviour = block.behaviours.find(id);
        if (behaviour == block.behaviours.end())
            return std::nullopt;
        if (!block.resolving.insert(id).second) {
            warn(behaviour->second->name_span,
                 "the sync references of '" + id + "' lead back to itself");
            return std::nullopt;
        }
        std::optional<Timing> timing =
            read_timing(*behaviour->second, block, rise_of(*behaviour->second));
        block.resolving.erase(id);
        if (timing)
            block.resolved[id] = *timing;
        return timing;
    }

    std::optional<Timing> read_timing(const XmlElement& element, Block& block, double rise) {
        Timing timing;
        timing.start = {block.first_beat, 0.0};
        bool started = false;
        if (const XmlAttribute* start = element.attribute("start")) {
            const auto moment = resolve_reference(*start, block);
            if (!moment)
                return std::nullopt;
            timing.start = *moment;
            started = true;
        }
        if (!started) {
            for (const char* name : {"ready", "stroke_start", "strokeStart", "stroke"}) {
                if (const XmlAttribute* a = element.attribute(name)) {
                    const auto moment = resolve_reference(*a, block);
                    if (!moment)
                        return std::nullopt;
                    timing.start = *moment;
                    timing.start.offset -= rise;
                    break;
                }
            }
        }
        for (const char* name : {"end", "relax", "stroke_end", "strokeEnd"}) {
            if (const XmlAttribute* a = element.attribute(name)) {
                const auto moment = resolve_reference(*a, block);
                if (!moment)
                    return std::nullopt;
                timing.end = *moment;
                break;
            }
        }
        apply_constraints(element, block, rise, timing);
        return timing;
    }

    // ---- constraints ---------------------------------------------------------------------------

    // "h1:stroke+0.2" as the behaviour, its sync point and its offset; none (with a warning) when
    // it is not one of this block's behaviours.
    struct NamedPoint {
        std::string behaviour;
        std::string point;
        double offset = 0.0;
    };
    static std::optional<NamedPoint> split_point(std::string_view text) {
        text = trim(text);
        NamedPoint named;
        for (std::size_t i = text.size(); i-- > 1;) {
            if (text[i] != '+' && text[i] != '-')
                continue;
            if (const auto value = parse_number(text.substr(i))) {
                named.offset = *value;
                text = trim(text.substr(0, i));
            }
            break;
        }
        const std::size_t colon = text.find(':');
        if (colon == std::string_view::npos || colon == 0 || colon + 1 == text.size() ||
            text.find(':', colon + 1) != std::string_view::npos)
            return std::nullopt;
        named.behaviour = std::string(text.substr(0, colon));
        named.point = std::string(text.substr(colon + 1));
        return named;
    }

    // Whether `ref` names a point that cannot move: a number, a speech's sync point, another
    // block's.
    bool is_fixed(const XmlAttribute& ref, const Block& block) const {
        if (parse_number(ref.value))
            return true;
        const auto named = split_point(ref.value);
        if (!named)
            return true;
        const auto behaviour = block.behaviours.find(named->behaviour);
        return behaviour == block.behaviours.end() || behaviour->second->local() == "speech";
    }

    // <constraint> holds <synchronize>, <before> and <after>, each with <sync ref=...> children
    // (and a ref of its own, which for synchronize is optional).
    void read_constraint(const XmlElement& constraint, Block& block) {
        if (doc_.child_elements(constraint).empty())
            warn(constraint.name_span, "<" + constraint.name +
                                           "> holds no <synchronize>, <before> or <after>: nothing "
                                           "is constrained");
        for (const XmlElement* rule : doc_.child_elements(constraint)) {
            const std::string_view kind = rule->local();
            if (kind != "synchronize" && kind != "before" && kind != "after") {
                not_realised(*rule, "inside <constraint> is not known to mien");
                continue;
            }
            std::vector<const XmlAttribute*> syncs;
            for (const XmlElement* sync : doc_.child_elements(*rule)) {
                if (sync->local() != "sync") {
                    not_realised(*sync, "inside <" + rule->name + "> is not a <sync>");
                    continue;
                }
                if (const XmlAttribute* ref = sync->attribute("ref"))
                    syncs.push_back(ref);
                else
                    warn(sync->name_span, "<" + sync->name + "> without a ref names nothing");
            }
            const XmlAttribute* anchor = rule->attribute("ref");
            if (kind == "synchronize" && !anchor) {
                // The first point that cannot move anchors the others; else the first.
                const auto fixed = std::find_if(syncs.begin(), syncs.end(), [&](const auto* ref) {
                    return is_fixed(*ref, block);
                });
                const auto chosen = fixed != syncs.end() ? fixed : syncs.begin();
                if (chosen != syncs.end()) {
                    anchor = *chosen;
                    syncs.erase(chosen);
                }
            }
            if (!anchor) {
                warn(rule->name_span, "<" + rule->name + "> without a ref constrains nothing",
                     "give the sync point the others are held to: <" + rule->name +
                         " ref=\"s1:tm2\">");
                continue;
            }
            if (syncs.empty()) {
                warn(rule->name_span, "<" + rule->name +
                                          "> holds no <sync ref=...>: nothing is "
                                          "constrained");
                continue;
            }
            Constraint::Kind k = kind == "synchronize" ? Constraint::Kind::align
                                 : kind == "before"    ? Constraint::Kind::before
                                                       : Constraint::Kind::after;
            for (const XmlAttribute* ref : syncs)
                add_constraint(k, *ref, *anchor, block);
        }
    }

    void add_constraint(Constraint::Kind kind, const XmlAttribute& ref, const XmlAttribute& anchor,
                        Block& block) {
        const XmlAttribute* moved = &ref;
        const XmlAttribute* held = &anchor;
        if (is_fixed(ref, block)) {
            if (is_fixed(anchor, block)) {
                fixed_checks_.push_back({kind, &ref, &anchor, blocks_.size()});
                return;
            }
            // The named point cannot move: the anchor's behaviour moves instead, the other way.
            std::swap(moved, held);
            if (kind == Constraint::Kind::before)
                kind = Constraint::Kind::after;
            else if (kind == Constraint::Kind::after)
                kind = Constraint::Kind::before;
        }
        const auto named = split_point(moved->value);
        if (!named) {
            warn(moved->value_span, "'" + moved->value + "' is not a behaviour's sync point",
                 "write behaviour:syncpoint, such as h1:stroke");
            return;
        }
        if (!is_sync_point(named->point)) {
            warn(moved->value_span, "'" + named->point + "' is not a BML sync point",
                 "BML's sync points are start, ready, stroke_start, stroke, stroke_end, relax "
                 "and end");
            return;
        }
        Constraint c;
        c.kind = kind;
        c.point = named->point;
        c.offset = named->offset;
        c.anchor = held;
        c.at = moved;
        block.constraints[named->behaviour].push_back(c);
    }

    static bool is_sync_point(std::string_view point) {
        return point == "start" || point == "ready" || point == "stroke_start" ||
               point == "strokeStart" || point == "stroke" || is_end_point(point);
    }
    static bool is_end_point(std::string_view point) {
        return point == "stroke_end" || point == "strokeEnd" || point == "relax" || point == "end";
    }

    enum class Order { before, same, after, unknown };
    // Whether the beats' times are known (BmlOptions::beat_times, one per beat).
    bool timed() const { return !beats_.empty() && options_.beat_times.size() == beats_.size(); }
    // A moment's time when timed(): its beat's start and its offset; after the last beat, that
    // beat's end.
    double time_of(const Moment& m) const {
        if (m.at < beats_.size())
            return options_.beat_times[m.at].start + m.offset;
        return options_.beat_times.back().end + m.offset;
    }
    // The order of two moments: by the words' times when they are known; without them certain
    // only on one beat, or when the offsets do not undo the beats' order.
    Order order(const Moment& a, const Moment& b) const {
        constexpr double kSame = 0.0005;  // half a millisecond: the script's resolution
        if (timed() && a.at != b.at) {
            const double ta = time_of(a), tb = time_of(b);
            if (std::abs(ta - tb) < kSame)
                return Order::same;
            return ta < tb ? Order::before : Order::after;
        }
        if (a.at == b.at) {
            if (std::abs(a.offset - b.offset) < kSame)
                return Order::same;
            return a.offset < b.offset ? Order::before : Order::after;
        }
        if (a.at < b.at)
            return a.offset <= b.offset + kSame ? Order::before : Order::unknown;
        return a.offset + kSame >= b.offset ? Order::after : Order::unknown;
    }
    static bool satisfied(Constraint::Kind kind, Order o) {
        switch (kind) {
            case Constraint::Kind::align:
                return o == Order::same;
            case Constraint::Kind::before:
                return o == Order::before || o == Order::same;
            case Constraint::Kind::after:
                return o == Order::after || o == Order::same;
        }
        return false;
    }

    // The moment of one of a behaviour's sync points under `timing`.
    Moment point_of(const Timing& timing, std::string_view point, double rise,
                    const XmlElement& element) const {
        if (is_end_point(point)) {
            if (timing.end)
                return *timing.end;
            return {timing.start.at, timing.start.offset + duration_of(element)};
        }
        if (point == "start")
            return timing.start;
        return {timing.start.at, timing.start.offset + rise};
    }

    // Moves the behaviour so that its sync point is at `target`: what is on the point's beat
    // moves with it (a point behaviour keeps its length), what is on another beat stays.
    static void move(Timing& timing, const Moment& from, const Moment& target) {
        const auto carry = [&](Moment& m) {
            if (m.at == from.at)
                m = {target.at, m.offset + (target.offset - from.offset)};
        };
        if (timing.end && timing.end->at == from.at && timing.start.at != from.at) {
            carry(*timing.end);  // only the end is on the point's beat: it alone moves
            return;
        }
        carry(timing.start);
        if (timing.end)
            carry(*timing.end);
    }

    void apply_constraints(const XmlElement& element, Block& block, double rise, Timing& timing) {
        const XmlAttribute* id = element.attribute("id");
        if (!id)
            return;
        const auto found = block.constraints.find(id->value);
        if (found == block.constraints.end())
            return;
        // Resolve the anchors first: one may name another behaviour, resolved with its own
        // constraints (timing_of guards against cycles).
        std::vector<std::pair<const Constraint*, Moment>> anchored;
        for (const Constraint& c : found->second) {
            const auto anchor = resolve_reference(*c.anchor, block);
            if (!anchor)
                continue;
            anchored.push_back({&c, Moment{anchor->at, anchor->offset - c.offset}});
        }
        for (const auto& [c, target] : anchored) {
            const Moment current = point_of(timing, c->point, rise, element);
            const Order o = order(current, target);
            if (satisfied(c->kind, o))
                continue;
            if (o == Order::unknown && c->kind != Constraint::Kind::align) {
                // Decided when the speech is timed: the performing verbs realise the file again
                // with its words' times (BmlOptions::beat_times).
                out_.wants_beat_times = true;
                if (warned_at_.insert(c->at->value_span.begin).second)
                    note(c->at->value_span,
                         "whether '" + c->at->value + "' comes " +
                             (c->kind == Constraint::Kind::before ? "before" : "after") + " '" +
                             c->anchor->value +
                             "' depends on how long the words between them take: the words' "
                             "times decide it when the file is performed (tracks, play, render)");
                continue;
            }
            move(timing, current, target);
        }
        // Every constraint once more: one that a later one undid cannot be satisfied.
        for (const auto& [c, target] : anchored) {
            const Order o = order(point_of(timing, c->point, rise, element), target);
            if (satisfied(c->kind, o) || o == Order::unknown)
                continue;
            warn_once(c->at->value_span,
                      "'" + c->at->value + "' cannot be " +
                          (c->kind == Constraint::Kind::align    ? "at"
                           : c->kind == Constraint::Kind::before ? "before"
                                                                 : "after") +
                          " '" + c->anchor->value + "' and keep the behaviour's other constraints",
                      "the constraints on '" + id->value +
                          "' contradict each other; the last "
                          "that moved it holds");
        }
    }

    // The unmovable pairs (two speech sync points, numbers): only checked.
    void check_fixed_constraints() {
        for (const FixedCheck& f : fixed_checks_) {
            Block& block = blocks_[f.block];
            const auto a = resolve_reference(*f.ref, block);
            const auto b = resolve_reference(*f.anchor, block);
            if (!a || !b)
                continue;
            const Order o = order(*a, *b);
            if (satisfied(f.kind, o) || o == Order::unknown)
                continue;
            warn(f.ref->value_span,
                 "'" + f.ref->value + "' cannot be " +
                     (f.kind == Constraint::Kind::align    ? "at"
                      : f.kind == Constraint::Kind::before ? "before"
                                                           : "after") +
                     " '" + f.anchor->value + "': neither can move",
                 "a speech's sync points and times in seconds stay where they are; constrain a "
                 "behaviour's sync point instead");
        }
    }

    void warn_once(Span span, std::string message, std::string hint) {
        if (warned_at_.insert(span.begin).second)
            warn(span, std::move(message), std::move(hint));
    }

    // ---- behaviours
    // ------------------------------------------------------------------------------

    void realise_behaviour(const XmlElement& element, Block& block) {
        const std::string_view local = element.local();
        if (local == "speech")
            return;
        if (local == "faceLexeme" || local == "faceShift") {
            realise_face_lexeme(element, block, element.attribute("lexeme"),
                                element.attribute("amount"));
        } else if (local == "face") {
            realise_face(element, block);
        } else if (local == "faceFacs") {
            realise_face_facs(element, block, element.attribute("au"), element.attribute("side"),
                              element.attribute("amount"));
        } else if (local == "head" || local == "headDirectionShift") {
            realise_head(element, block);
        } else if (local == "gaze" || local == "gazeShift") {
            realise_gaze(element, block);
        } else if (local == "blink") {
            realise_entry(element, block, "blink", element.attribute("amount"));
        } else if (local == "blinkemitter" || local == "breathingemitter") {
            idle_ = true;
            note(element.name_span,
                 "<" + element.name +
                     "> becomes mien's idle life (blinks and breathing at its own rates; "
                     "range and avgwaitingtime are not used)");
        } else if (local == "lips" && options_.lips) {
            realise_lips(element, block);
        } else if (local == "constraint") {
            // Read with the block (read_constraint); it moves the behaviours it names.
        } else if (local == "description" || local == "participant") {
            // Greta's descriptions and SmartBody's participant name things mien has no use for.
        } else {
            not_realised(element, "is not a face, head, gaze or speech behaviour");
        }
    }

    // "Eyebrows_Raise", "RAISE_BROWS", "joy": as the dictionary finds them (it ignores case,
    // '-', '_' and blanks). BML's own head lexemes are the dictionary's entries.
    static std::string bml_name(std::string_view lexeme) {
        const std::string name = lower(trim(lexeme));
        if (name == "tilt" || name == "tilt_left")
            return "tilt_left";
        return name;
    }

    // The entry a lexeme names: by name or alias, else the entry whose meaning says the word.
    const LexiconEntry* find_lexeme(const XmlAttribute& lexeme) {
        const std::string name = bml_name(lexeme.value);
        if (const LexiconEntry* entry = lexicon_.find_name(name))
            return entry;
        const LexiconEntry* by_meaning = nullptr;
        for (const LexiconEntry& entry : lexicon_.entries()) {
            if (contains_word(lower(entry.meaning), name)) {
                by_meaning = &entry;
                break;
            }
        }
        if (by_meaning) {
            note(lexeme.value_span, "lexeme '" + lexeme.value + "' is '" + by_meaning->name +
                                        "', whose meaning is \"" + by_meaning->meaning + "\"");
            return by_meaning;
        }
        warn(lexeme.value_span,
             "unknown lexeme '" + lexeme.value +
                 "': no dictionary entry has this name, an alias "
                 "or a meaning with the word",
             [&] {
                 const std::string suggestion = did_you_mean(closest_names(name, lexicon_.names()));
                 return suggestion.empty() ? std::string("'mien lexicon list' shows the entries")
                                           : suggestion;
             }());
        return nullptr;
    }

    static bool contains_word(const std::string& text, const std::string& word) {
        if (word.empty())
            return false;
        for (std::size_t at = text.find(word); at != std::string::npos;
             at = text.find(word, at + 1)) {
            const auto letter = [&](std::size_t i) {
                return i < text.size() && ((text[i] >= 'a' && text[i] <= 'z') || text[i] == '_');
            };
            if ((at == 0 || !letter(at - 1)) && !letter(at + word.size()))
                return true;
        }
        return false;
    }

    // amount="0.8" as an intensity fraction; none when absent; nullopt-with-flag when unusable.
    std::optional<double> amount_of(const XmlAttribute* amount, bool& usable) {
        usable = true;
        if (!amount)
            return std::nullopt;
        const auto value = parse_number(amount->value);
        if (!value || *value <= 0.0) {
            warn(amount->value_span,
                 "amount '" + amount->value + "' is not a positive number: not realised",
                 "an amount is a number from 0 to 1 (1: the most)");
            usable = false;
            return std::nullopt;
        }
        if (*value > 10.0) {
            warn(amount->value_span, "amount " + amount->value + " is more than 10: read as 10");
            return 10.0;
        }
        return *value;
    }

    void realise_face_lexeme(const XmlElement& element, Block& block, const XmlAttribute* lexeme,
                             const XmlAttribute* amount) {
        if (!lexeme) {
            warn(element.name_span, "<" + element.name + "> without a lexeme shows nothing");
            return;
        }
        const LexiconEntry* entry = find_lexeme(*lexeme);
        if (!entry)
            return;
        realise_entry(element, block, entry->name, amount);
    }

    void realise_entry(const XmlElement& element, Block& block, const std::string& entry_name,
                       const XmlAttribute* amount) {
        bool usable = true;
        const std::optional<double> intensity = amount_of(amount, usable);
        if (!usable)
            return;
        const LexiconEntry* entry = lexicon_.find_name(entry_name);
        const double rise =
            entry ? std::chrono::duration<double>(entry->onset_time()).count() : 0.25;
        place(element, block, entry_name, intensity, rise, default_end(element, block));
    }

    // Greta's <face> holds <lexeme lexeme=...>; BML 0.9's and SmartBody's a lexeme or a FACS AU.
    void realise_face(const XmlElement& element, Block& block) {
        const XmlAttribute* type = element.attribute("type");
        if (type && lower(trim(type->value)) == "facs") {
            realise_face_facs(element, block, element.attribute("au"), element.attribute("side"),
                              element.attribute("amount"));
            return;
        }
        bool any = false;
        for (const XmlElement* child : doc_.child_elements(element)) {
            if (child->local() == "lexeme") {
                const XmlAttribute* amount = child->attribute("amount");
                realise_face_lexeme(element, block, child->attribute("lexeme"),
                                    amount ? amount : element.attribute("amount"));
                any = true;
            } else if (child->local() != "description") {
                not_realised(*child, "inside <face> is not known to mien");
            }
        }
        if (!any && element.attribute("lexeme")) {
            realise_face_lexeme(element, block, element.attribute("lexeme"),
                                element.attribute("amount"));
            any = true;
        }
        if (!any)
            warn(element.name_span, "<" + element.name + "> names no lexeme or AU: nothing shown");
    }

    void realise_face_facs(const XmlElement& element, Block& block, const XmlAttribute* au,
                           const XmlAttribute* side, const XmlAttribute* amount) {
        if (!au) {
            warn(element.name_span, "<" + element.name + "> without an au shows nothing");
            return;
        }
        const auto number = parse_number(au->value);
        const ActionUnit* unit =
            number && *number == std::floor(*number) && *number > 0 && *number < 1000
                ? find_au(static_cast<int>(*number))
                : nullptr;
        if (!unit) {
            warn(au->value_span, "'" + au->value + "' is not an action unit mien knows",
                 "'mien aus' lists them");
            return;
        }
        std::string prefix;
        if (side) {
            const std::string value = lower(trim(side->value));
            if (value == "left" || value == "right") {
                if (unit->can_be_unilateral)
                    prefix = value == "left" ? "L" : "R";
                else
                    warn(side->value_span, "AU" + std::to_string(unit->number) +
                                               " cannot be one-sided: both sides move");
            } else if (value != "both") {
                warn(side->value_span, "unknown side '" + side->value + "': both sides move",
                     "a side is LEFT, RIGHT or BOTH");
            }
        }
        bool usable = true;
        std::optional<double> intensity = amount_of(amount, usable);
        if (!usable)
            return;
        double fraction = intensity.value_or(1.0);
        if (fraction > 1.0) {
            warn(amount->value_span, "amount " + amount->value + " is more than 1: AU" +
                                         std::to_string(unit->number) + " at its most");
            fraction = 1.0;
        }
        const std::string code =
            prefix + std::to_string(unit->number) + "@" + percent_text(fraction);
        place(element, block, code, std::nullopt, 0.25, default_end(element, block));
    }

    // NVBG's and SmartBody's viseme names (their diphone set, and FaceFX's), as the ARPAbet phone
    // whose viseme mien's table gives; any other name is tried as ARPAbet itself ("AA", "b").
    static std::string viseme_phone(std::string_view name) {
        static const std::map<std::string, std::string> kNames = {
            {"_", ""},      {"aa", "AA"},   {"ah", "AH"},     {"ao", "AO"}, {"aw", "AW"},
            {"ay", "AY"},   {"bmp", "B"},   {"eh", "EH"},     {"er", "ER"}, {"ey", "EY"},
            {"h", "HH"},    {"ih", "IH"},   {"iy", "IY"},     {"j", "JH"},  {"kg", "K"},
            {"oh", "OW"},   {"ow", "OW"},   {"oy", "OY"},     {"uh", "UH"}, {"uw", "UW"},
            {"open", "AA"}, {"shch", "SH"}, {"pbm", "B"},     {"fv", "F"},  {"wide", "IY"},
            {"tback", "K"}, {"troof", "T"}, {"tteeth", "TH"}, {"sil", ""}};
        const std::string key = lower(trim(name));
        if (const auto found = kNames.find(key); found != kNames.end())
            return found->second;
        std::string upper(trim(name));
        for (char& c : upper) {
            if (c >= 'a' && c <= 'z')
                c = static_cast<char>(c - 'a' + 'A');
        }
        return upper;
    }

    // <lips viseme="Ih" articulation="1.0" start="0.17" ready="0.17" relax="0.31" end="0.31"/>:
    // its times as any behaviour's (a number counts from the block's first word).
    void realise_lips(const XmlElement& element, Block& block) {
        const XmlAttribute* viseme = element.attribute("viseme");
        if (!viseme || trim(viseme->value).empty()) {
            warn(element.name_span, "<" + element.name + "> without a viseme shapes nothing");
            return;
        }
        auto timing = read_timing(element, block, 0.0);
        if (!timing)
            return;
        Moment end = timing->end.value_or(Moment{timing->start.at, timing->start.offset + 0.1});
        if (end.at != timing->start.at) {
            warn(element.name_span,
                 "a viseme that ends at another word than it starts is not realised",
                 "give <lips> times in seconds, as NVBG writes them");
            return;
        }
        if (end.offset < timing->start.offset) {
            warn(element.name_span, "this viseme ends before it starts: not realised");
            return;
        }
        lips_.push_back(
            {viseme_phone(viseme->value), timing->start, end.offset, viseme->value_span});
    }

    // Where a behaviour without an end ends: a shift holds to the end of its block, a gaze
    // until the next gaze of the block; the rest play for their own duration.
    std::optional<Moment> default_end(const XmlElement& element, const Block& block) const {
        const std::string_view local = element.local();
        if (local == "faceShift" || local == "gazeShift" || local == "headDirectionShift")
            return Moment{std::max(block.end_beat, block.first_beat + 1), 0.0};
        return std::nullopt;
    }

    void realise_head(const XmlElement& element, Block& block) {
        const XmlAttribute* lexeme = element.attribute("lexeme");
        if (!lexeme) {
            if (element.attribute("target"))
                warn(element.attribute("target")->span,
                     "head targets are not realised: mien has no scene to turn toward");
            else
                warn(element.name_span, "<" + element.name + "> without a lexeme moves nothing");
            return;
        }
        bool usable = true;
        const std::optional<double> amount = amount_of(element.attribute("amount"), usable);
        if (!usable)
            return;
        int repetition = 1;
        if (const XmlAttribute* r = element.attribute("repetition")) {
            const auto value = parse_number(r->value);
            if (!value || *value < 1 || *value != std::floor(*value)) {
                warn(r->value_span, "repetition '" + r->value + "' is not a whole number from 1");
            } else if (*value > 20) {
                warn(r->value_span, "repetition " + r->value + " is more than 20: read as 20");
                repetition = 20;
            } else {
                repetition = static_cast<int>(*value);
            }
        }
        const std::string name = bml_name(lexeme->value);
        std::vector<std::string> strokes;
        const LexiconEntry* entry = lexicon_.find_name(name);
        std::optional<double> scale = amount;
        if (amount && entry && is_bml_rotation(lexeme->value))
            scale = rotation_scale(*entry, *amount, *element.attribute("amount"));
        if (name == "shake") {
            // A shake turns one way and then the other; the entry holds the first turn.
            for (int i = 0; i < repetition; ++i) {
                strokes.push_back("shake");
                strokes.push_back(shake_back());
            }
        } else if (entry) {
            for (int i = 0; i < repetition; ++i)
                strokes.push_back(entry->name);
        } else if (const std::string code = head_direction(lexeme->value); !code.empty()) {
            strokes.push_back(code);
            if (repetition > 1)
                warn(element.attribute("repetition")->span, "a direction is held, not repeated");
        } else {
            find_lexeme(*lexeme);  // warns, with the closest names
            return;
        }
        const double rise =
            entry ? std::chrono::duration<double>(entry->onset_time()).count() : 0.25;
        auto timing = read_timing(element, block, rise);
        if (!timing)
            return;
        if (!timing->end)
            timing->end = after_start(default_end(element, block), *timing);
        double own_length = 0.0;  // of the strokes as the dictionary plays them
        for (const std::string& stroke : strokes) {
            const LexiconEntry* e = lexicon_.find_name(stroke);
            own_length += e ? std::chrono::duration<double>(e->duration).count() : 0.7;
        }
        // Past an entry's own reach (a nod's 6 degrees at 100 %), a stroke is written as its
        // head AUs at the intensity that turns that far: an entry above 100 % would be warned
        // about as exaggerated, which the BML did not ask for.
        std::optional<double> intensity = scale;
        if (scale && *scale > 1.0 + 1e-9) {
            for (std::string& stroke : strokes) {
                if (const LexiconEntry* e = lexicon_.find_name(stroke)) {
                    if (strokes.size() == 1 && !timing->end)
                        timing->end =
                            Moment{timing->start.at,
                                   timing->start.offset +
                                       std::chrono::duration<double>(e->duration).count()};
                    stroke = scaled_code(e->aus, *scale);
                } else if (name == "shake") {
                    stroke = shake_back(*scale);
                }
            }
            intensity = std::nullopt;
        }
        if (strokes.size() == 1) {
            emit(element, strokes.front(), intensity, *timing, rise);
            return;
        }
        // Repeated strokes share the behaviour's time: each its part of the whole.
        double total = 0.0;
        if (timing->end && timing->end->at == timing->start.at) {
            total = timing->end->offset - timing->start.offset;
        } else {
            if (timing->end)
                warn(element.name_span,
                     "the strokes of a repeated head movement that spans words play for "
                     "their own duration each");
            total = own_length;
        }
        if (total <= 0.0) {
            warn(element.name_span, "this head movement ends before it starts: not realised");
            return;
        }
        const double each = total / static_cast<double>(strokes.size());
        for (std::size_t i = 0; i < strokes.size(); ++i) {
            Timing stroke;
            stroke.start = {timing->start.at, timing->start.offset + each * static_cast<double>(i)};
            stroke.end = Moment{stroke.start.at, stroke.start.offset + each};
            emit(element, strokes[i], intensity, stroke, rise);
        }
    }

    // BML 1.0's head rotations: <head lexeme="NOD|SHAKE|TILT">.
    static bool is_bml_rotation(std::string_view lexeme) {
        const std::string name = lower(trim(lexeme));
        return name == "nod" || name == "shake" || name == "tilt";
    }

    // A rotation's amount is its angle in radians, as AsapRealizer reads it (its gesture binding
    // passes `amount` to the procedural nod, shake and tilt as their angle: its own scripts
    // write amount="0.05" for a beat nod, 2.9 degrees, and "0.1" for a tilt). The scale of the
    // entry that turns the head by that much on mien's rig (AUs 51/52 turn it 30 degrees at
    // 100 %, 53-56 20 degrees); an angle past the AU's reach is held at it, with a warning.
    double rotation_scale(const LexiconEntry& entry, double radians, const XmlAttribute& amount) {
        const AuActivation* head = nullptr;
        for (const AuActivation& a : entry.aus) {
            if (a.au >= 51 && a.au <= 56 && (!head || a.intensity > head->intensity))
                head = &a;
        }
        if (!head || head->intensity <= 0.0)
            return radians;  // an entry that does not turn the head: amount as its intensity
        constexpr double kDegreesPerRadian = 57.29577951308232;
        const double reach = head->au <= 52 ? kRigHeadYawDegrees : kRigHeadPitchRollDegrees;
        const double scale = radians * kDegreesPerRadian / (reach * head->intensity);
        if (scale * head->intensity > 1.0 + 1e-9) {
            char degrees[32];
            std::snprintf(degrees, sizeof degrees, "%.0f", radians * kDegreesPerRadian);
            warn(amount.value_span,
                 "amount " + amount.value + " is " + degrees + " degrees, past the head's reach (" +
                     std::to_string(static_cast<int>(reach)) +
                     " degrees): it turns as far as it goes",
                 "a head rotation's amount is its angle in radians, as AsapRealizer reads it");
            return 1.0 / head->intensity;
        }
        return scale;
    }

    // `aus` at `scale` times their intensity (each at most 100 %) as a FACS code: "54@57.3".
    static std::string scaled_code(const std::vector<AuActivation>& aus, double scale) {
        std::string code;
        for (const AuActivation& a : aus) {
            if (!code.empty())
                code += '+';
            code += std::to_string(a.au) + "@" + percent_text(std::min(1.0, a.intensity * scale));
        }
        return code;
    }

    // The turn back of a shake: the other side of the shake entry's turn (times `scale`).
    std::string shake_back(double scale = 1.0) const {
        double intensity = 0.3;
        if (const LexiconEntry* shake = lexicon_.find_name("shake")) {
            for (const AuActivation& a : shake->aus) {
                if (a.au == 51 || a.au == 52)
                    intensity = a.intensity;
            }
        }
        return "52@" + percent_text(std::min(1.0, intensity * scale));
    }

    // Greta's directional head lexemes: "Down_Aside_Right", "UP", "Aside_Left" (aside: tilted).
    static std::string head_direction(std::string_view lexeme) {
        std::vector<std::string> words;
        std::string current;
        for (char c : lower(lexeme)) {
            if (c == '_' || c == '-' || c == ' ') {
                if (!current.empty())
                    words.push_back(current);
                current.clear();
            } else {
                current += c;
            }
        }
        if (!current.empty())
            words.push_back(current);
        const auto has = [&](const char* w) {
            return std::find(words.begin(), words.end(), w) != words.end();
        };
        for (const std::string& w : words) {
            if (w != "up" && w != "down" && w != "left" && w != "right" && w != "aside" &&
                w != "forward" && w != "backward" && w != "back")
                return {};
        }
        std::vector<std::string> terms;
        if (has("down"))
            terms.push_back("54@30");
        if (has("up"))
            terms.push_back("53@30");
        const bool aside = has("aside");
        if (has("left"))
            terms.push_back(aside ? "55@30" : "51@30");
        if (has("right"))
            terms.push_back(aside ? "56@30" : "52@30");
        if (has("forward"))
            terms.push_back("57@30");
        if (has("backward") || has("back"))
            terms.push_back("58@30");
        std::string code;
        for (const std::string& t : terms)
            code += (code.empty() ? "" : "+") + t;
        return code;
    }

    void realise_gaze(const XmlElement& element, Block& block) {
        const XmlAttribute* target = element.attribute("target");
        if (target) {
            const std::string value = lower(trim(target->value));
            if (value != "camera")
                warn(target->span,
                     "gaze target '" + target->value +
                         "' is read as straight ahead (mien has no scene to look at), then the "
                         "offset",
                     "give offsetDirection and offsetAngle for where the eyes should go");
        }
        double yaw = 0.0, pitch = 0.0;  // degrees; yaw + to the subject's right, pitch + up
        if (const XmlAttribute* direction = element.attribute("offsetDirection")) {
            double angle = 0.0;
            if (const XmlAttribute* a = element.attribute("offsetAngle")) {
                const auto value = parse_number(a->value);
                if (!value) {
                    warn(a->value_span, "offsetAngle '" + a->value + "' is not a number");
                    return;
                }
                angle = *value;
            }
            const std::string d = lower(trim(direction->value));
            const double diagonal = angle / std::sqrt(2.0);
            if (d == "right")
                yaw = angle;
            else if (d == "left")
                yaw = -angle;
            else if (d == "up")
                pitch = angle;
            else if (d == "down")
                pitch = -angle;
            else if (d == "upright")
                yaw = diagonal, pitch = diagonal;
            else if (d == "upleft")
                yaw = -diagonal, pitch = diagonal;
            else if (d == "downright")
                yaw = diagonal, pitch = -diagonal;
            else if (d == "downleft")
                yaw = -diagonal, pitch = -diagonal;
            else {
                warn(direction->value_span,
                     "offsetDirection '" + direction->value + "' is not realised: no offset",
                     "mien realises RIGHT, LEFT, UP, DOWN, UPRIGHT, UPLEFT, DOWNRIGHT and "
                     "DOWNLEFT");
            }
        }
        if (yaw == 0.0 && pitch == 0.0) {
            if (!target)
                warn(element.name_span, "<" + element.name + "> without a target or offset");
            return;  // straight ahead is where the eyes rest anyway
        }
        // The eyes turn up to 15 degrees; a gaze that involves more than the eyes turns the head
        // for the rest. mien's rig turns the eyes 30 degrees yaw and 25 pitch at full intensity,
        // the head 30 and 20.
        std::string influence = "eyes";
        const XmlAttribute* a = element.attribute("influence");
        if (!a)
            a = element.attribute("modality");  // Greta's name for it
        if (a)
            influence = lower(trim(a->value));
        const bool eyes_only = influence == "eyes";
        const auto split = [&](double angle, double& eyes, double& head) {
            eyes = eyes_only ? angle : std::clamp(angle, -15.0, 15.0);
            head = eyes_only ? 0.0 : angle - eyes;
        };
        double eye_yaw = 0, head_yaw = 0, eye_pitch = 0, head_pitch = 0;
        split(yaw, eye_yaw, head_yaw);
        split(pitch, eye_pitch, head_pitch);
        std::vector<std::string> terms;
        bool capped = false;
        const auto term = [&](int au, double degrees, double full) {
            if (degrees <= 0.0)
                return;
            double fraction = degrees / full;
            if (fraction > 1.0) {
                fraction = 1.0;
                capped = true;
            }
            terms.push_back(std::to_string(au) + "@" + percent_text(fraction));
        };
        term(62, eye_yaw, 30.0);
        term(61, -eye_yaw, 30.0);
        term(63, eye_pitch, 25.0);
        term(64, -eye_pitch, 25.0);
        term(52, head_yaw, 30.0);
        term(51, -head_yaw, 30.0);
        term(53, head_pitch, 20.0);
        term(54, -head_pitch, 20.0);
        if (capped)
            warn(element.attribute("offsetAngle")->value_span,
                 "the angle is past what the eyes (30 degrees sideways, 25 up or down) or the "
                 "head turn: they turn as far as they go",
                 "influence=\"HEAD\" lets the head take part");
        std::string code;
        for (const std::string& t : terms)
            code += (code.empty() ? "" : "+") + t;
        auto timing = read_timing(element, block, 0.25);
        if (!timing)
            return;
        if (!timing->end)
            timing->end = gaze_end(element, block, *timing);
        emit(element, code, std::nullopt, *timing);
    }

    // A gaze without an end holds until the next gaze of its block begins, else to the block's
    // end.
    std::optional<Moment> gaze_end(const XmlElement& element, Block& block, const Timing& timing) {
        const auto found = std::find(block.gazes.begin(), block.gazes.end(), &element);
        // The next few gazes are enough: a gaze that starts no later than this one does not end
        // it, and looking further would make a file of thousands of gazes quadratic.
        constexpr std::ptrdiff_t kLookAhead = 16;
        for (auto next = found == block.gazes.end() ? found : found + 1;
             next != block.gazes.end() && next - found <= kLookAhead; ++next) {
            const XmlAttribute* id = (*next)->attribute("id");
            const auto named = id ? block.behaviours.find(id->value) : block.behaviours.end();
            if (named == block.behaviours.end() || named->second != *next)
                continue;
            const std::optional<Timing> other = timing_of(id->value, block);
            if (other &&
                (other->start.at > timing.start.at ||
                 (other->start.at == timing.start.at && other->start.offset > timing.start.offset)))
                return other->start;
        }
        return after_start(Moment{std::max(block.end_beat, block.first_beat + 1), 0.0}, timing);
    }

    // `end` when it comes after the behaviour's start; none otherwise (a gaze or a shift that
    // starts at its block's end, `s1:end`: it plays for its own duration).
    static std::optional<Moment> after_start(std::optional<Moment> end, const Timing& timing) {
        if (end && (end->at < timing.start.at ||
                    (end->at == timing.start.at && end->offset <= timing.start.offset)))
            return std::nullopt;
        return end;
    }

    void place(const XmlElement& element, Block& block, const std::string& head,
               std::optional<double> intensity, double rise, std::optional<Moment> fallback_end) {
        auto timing = read_timing(element, block, rise);
        if (!timing)
            return;
        if (!timing->end)
            timing->end = after_start(fallback_end, *timing);
        emit(element, head, intensity, *timing, rise);
    }

    // Writes a behaviour's emblem: a point when it starts and ends at the same beat (its
    // duration the difference) or has no end, a span when it ends at a later beat.
    void emit(const XmlElement& element, const std::string& head, std::optional<double> intensity,
              const Timing& timing, double rise = 0.25) {
        Emblem e;
        e.head = head;
        e.rise = rise;
        e.intensity = intensity;
        e.start = timing.start;
        e.bml = element.name_span;
        if (const XmlAttribute* id = element.attribute("id"))
            e.id = id->value;
        e.element = std::string(element.local());
        if (timing.end) {
            const Moment& end = *timing.end;
            if (end.at == e.start.at) {
                const double length = end.offset - e.start.offset;
                if (length <= 0.0) {
                    warn(element.name_span,
                         "this behaviour ends before it starts: it plays for its own duration");
                } else if (holds_over_its_word(element, e, length)) {
                    if (timed()) {
                        // A span over the one word: it rises as its entry does and holds to
                        // its end. A close before the next beat counts from the word's end.
                        const BmlBeatTime& word = options_.beat_times[e.start.at];
                        e.close = Moment{e.start.at + 1, end.offset - (word.end - word.start)};
                        e.start.offset += rise;
                    } else {
                        out_.wants_beat_times = true;
                        e.duration = length;
                    }
                } else {
                    e.duration = length;
                }
            } else if (end.at > e.start.at) {
                // A span's opening places its apex (the rise comes before it), a point's its
                // start: the behaviour's start is the span's apex less its rise.
                e.close = end;
                e.start.offset += rise;
            } else {
                warn(element.name_span,
                     "this behaviour ends at an earlier word than it starts: it plays for its own "
                     "duration");
            }
        }
        if (e.start.at >= beats_.size() && !e.close)
            trailing_ = std::max(trailing_, e.start.offset + length_of(e));
        emblems_.push_back(std::move(e));
    }

    // Whether a behaviour that starts and ends within the one word `e` starts at is held: an
    // expression or a gaze (not a head movement or a blink, which are strokes) that lasts longer
    // than its entry plays by itself. As a point it would rise for its entry's ONSET % of the
    // whole length; as a span over the word it rises in its own time and holds.
    bool holds_over_its_word(const XmlElement& element, const Emblem& e, double length) const {
        const std::string_view local = element.local();
        if (local != "faceLexeme" && local != "faceShift" && local != "face" &&
            local != "faceFacs" && local != "gaze" && local != "gazeShift")
            return false;
        if (e.start.at >= beats_.size() || beats_[e.start.at].pause)
            return false;  // a span encloses a word
        return length > length_of(e) + 1e-9;
    }

    // How long a point emblem plays: its duration, else its entry's, else a FACS code's second.
    double length_of(const Emblem& e) const {
        if (e.duration)
            return *e.duration;
        if (const LexiconEntry* entry = lexicon_.find_name(e.head))
            return std::chrono::duration<double>(entry->duration).count();
        return 1.0;
    }

    // ---- writing the script ---------------------------------------------------------------------

    struct Piece {
        std::string text;
        Span bml;
        std::string id;
        std::string element;
    };

    void write_script() {
        const std::size_t slash = file_->path().find_last_of('/');
        const std::string name =
            slash == std::string::npos ? file_->path() : file_->path().substr(slash + 1);
        std::string text = "# Realised from " + name +
                           " by mien (docs/bml.md); edit it and go on in mien's language.\n";
        if (!voice_.empty())
            text += "@voice " + voice_ + "\n";
        if (!options_.timing.empty()) {
            if (!options_.audio.empty())
                text += "@audio \"" + options_.audio + "\"\n";
            text += "@timing \"" + options_.timing + "\"\n";
        }
        if (idle_)
            text += "@idle on\n";

        // What goes before each beat: closes first (a span ends after the word before), then
        // the openings and points, in the order the behaviours were written.
        const std::size_t count = beats_.size();
        std::vector<std::vector<Piece>> before(count + 1);
        for (const Emblem& e : emblems_) {
            std::string open = "{" + e.head;
            if (e.intensity && std::abs(*e.intensity - 1.0) > 1e-9)
                open += " " + percent_text(*e.intensity) + "%";
            if (e.duration)
                open += " ~" + std::to_string(std::max<long long>(1, whole_ms(*e.duration))) + "ms";
            if (whole_ms(e.start.offset) != 0)
                open += " " + signed_ms(e.start.offset);
            open += "}";
            before[std::min(e.start.at, count)].push_back({open, e.bml, e.id, e.element});
        }
        std::vector<std::vector<Piece>> closes(count + 1);
        for (const Emblem& e : emblems_) {
            if (!e.close)
                continue;
            std::string close = "{/" + e.head;
            if (whole_ms(e.close->offset) != 0)
                close += " " + signed_ms(e.close->offset);
            close += "}";
            closes[std::min(e.close->at, count)].push_back({close, e.bml, e.id, e.element});
        }

        // BML may start a behaviour before the first word (Greta's start="-0.6", a gaze ready
        // at s1:start); a script cannot start before its beginning, so the speech waits: a pause
        // opens the script, long enough for the earliest such behaviour to rise whole (with the
        // scheduler's anticipation, 120 ms), and the behaviours still count from the first word.
        std::size_t first = 0;
        while (first < count && beats_[first].unused)
            ++first;
        double lead = 0.0;
        const Emblem* earliest = nullptr;
        for (const Emblem& e : emblems_) {
            // How far before the first beat it starts: by its offset on that beat, or, with the
            // words' times, from any later beat (a constraint may have moved it back there).
            double before_first = 0.0;
            if (e.start.at == first)
                before_first = -e.start.offset;
            else if (timed() && e.start.at > first && e.start.at < count)
                before_first = time_of(Moment{first, 0.0}) - time_of(e.start);
            else
                continue;
            constexpr double kAnticipation = 0.12;  // ScheduleOptions::anticipation
            const double needed = before_first + kAnticipation + (e.close ? e.rise : 0.0);
            if (needed > lead) {
                lead = needed;
                earliest = &e;
            }
        }

        std::size_t line_start = text.size();
        std::size_t block = SIZE_MAX;
        std::vector<Span> beat_spans(count);  // where each beat is written (empty: not written)
        const auto add = [&](const Piece& piece) {
            if (text.size() > line_start && text.size() - line_start + piece.text.size() > 96) {
                text += '\n';
                line_start = text.size();
            } else if (text.size() > line_start) {
                text += ' ';
            }
            const std::size_t begin = text.size();
            text += piece.text;
            out_.origins.push_back({{begin, text.size()}, piece.bml, piece.id, piece.element});
        };
        for (std::size_t i = 0; i <= count; ++i) {
            if (i < count && !beats_[i].unused && beats_[i].block != block) {
                block = beats_[i].block;
                if (text.size() > line_start)
                    text += '\n';
                const Block& b = blocks_[block];
                text += "# <bml" + (b.id.empty() ? std::string() : " id=\"" + b.id + "\"") +
                        "> at " + std::to_string(file_->line_column(b.element->span.begin).line) +
                        "\n";
                line_start = text.size();
            }
            if (i == first && earliest)
                add({"{pause " + std::to_string(whole_ms(std::ceil(lead * 10.0 - 1e-9) / 10.0)) +
                         "ms}",
                     earliest->bml,
                     {},
                     "pause"});
            for (const Piece& piece : closes[i])
                add(piece);
            for (const Piece& piece : before[i])
                add(piece);
            if (i < count && beats_[i].unused) {
                continue;
            } else if (i < count) {
                const Beat& beat = beats_[i];
                if (beat.pause)
                    add({"{pause " +
                             std::to_string(std::max<long long>(1, whole_ms(beat.pause_seconds))) +
                             "ms}",
                         beat.bml,
                         {},
                         "pause"});
                else
                    add({beat.text, beat.bml, {}, "word"});
                beat_spans[i] = out_.origins.back().script;
            } else if (!before[i].empty()) {
                // Something starts after the last word: a pause gives it a moment to start at.
                add({"{pause " + std::to_string(std::max<long long>(100, whole_ms(trailing_))) +
                         "ms}",
                     doc_.root().name_span,
                     {},
                     "pause"});
            }
        }
        text += '\n';
        out_.beats = beat_spans;
        for (const Lip& lip : lips_) {
            const Span anchor = lip.start.at < count ? beat_spans[lip.start.at] : Span{};
            out_.lips.push_back({lip.phone, anchor, lip.start.offset, lip.end, lip.bml});
        }
        out_.script_file = make_source(file_->path() + ".mien", std::move(text));
        out_.parse = parse_script(out_.script_file);
    }

    struct NotRealised {
        const XmlElement* first = nullptr;
        std::string why;
        std::vector<const XmlElement*> others;
    };

    const XmlDocument& doc_;
    const Lexicon& lexicon_;
    BmlOptions options_;
    BmlRealisation& out_;
    SourceFilePtr file_;
    std::vector<Beat> beats_;
    std::vector<Block> blocks_;
    std::vector<Emblem> emblems_;
    std::map<std::string, NotRealised> not_realised_;
    std::vector<std::string> not_realised_order_;
    std::string voice_;
    bool idle_ = false;
    bool warned_merge_speech_ = false;
    int suggestions_ = 0;
    double trailing_ = 0.0;
    struct FixedCheck {
        Constraint::Kind kind;
        const XmlAttribute* ref;
        const XmlAttribute* anchor;
        std::size_t block;  // index into blocks_ (the block is read before it is stored)
    };
    std::vector<FixedCheck> fixed_checks_;
    struct Lip {
        std::string phone;
        Moment start;
        double end = 0.0;  // offset from start.at
        Span bml;
    };
    std::vector<Lip> lips_;
    std::set<std::size_t> warned_at_;
};

bool ends_with_ignoring_case(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() &&
           lower(text.substr(text.size() - suffix.size())) == suffix;
}

}  // namespace

const BmlOrigin* BmlRealisation::origin_of(Span script_span) const {
    // Origins are in the order of the script and do not overlap.
    const auto after = std::upper_bound(
        origins.begin(), origins.end(), script_span.begin,
        [](std::size_t offset, const BmlOrigin& origin) { return offset < origin.script.begin; });
    if (after == origins.begin())
        return nullptr;
    const BmlOrigin& origin = *(after - 1);
    return script_span.begin < origin.script.end ? &origin : nullptr;
}

std::vector<Diagnostic> BmlRealisation::located_in_bml(
    std::vector<Diagnostic> script_diagnostics) const {
    for (Diagnostic& d : script_diagnostics) {
        if (!d.file || d.file != script_file)
            continue;
        const BmlOrigin* origin = origin_of(d.span);
        d.message += " (in the realised script: '" +
                     std::string(script_file->line_containing(d.span.begin)) + "')";
        d.file = bml_file;
        d.span = origin ? origin->bml : Span{0, 0};
        for (RelatedLocation& related : d.related) {
            if (related.file == script_file) {
                const BmlOrigin* o = origin_of(related.span);
                related.file = bml_file;
                related.span = o ? o->bml : Span{0, 0};
            }
        }
    }
    return script_diagnostics;
}

BmlRealisation realise_bml(const SourceFilePtr& file, const Lexicon& lexicon,
                           const BmlOptions& options) {
    BmlRealisation result;
    result.bml_file = file;
    XmlRead read = read_xml(file);
    result.diagnostics = std::move(read.diagnostics);
    if (!read.document) {
        result.script_file = make_source(file ? file->path() + ".mien" : ".mien", "");
        result.parse = parse_script(result.script_file);
        return result;
    }
    result.well_formed = true;
    Realiser(*read.document, lexicon, options, result).run();
    if (!result.script_file) {
        result.script_file = make_source(file->path() + ".mien", "");
        result.parse = parse_script(result.script_file);
    }
    sort_diagnostics(result.diagnostics);
    return result;
}

BmlRecording bml_recording_beside(std::string_view path,
                                  const std::function<bool(const std::string&)>& exists) {
    BmlRecording found;
    const std::size_t slash = path.find_last_of('/');
    const std::size_t dot = path.find_last_of('.');
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash))
        return found;
    const std::string folder(path.substr(0, slash == std::string_view::npos ? 0 : slash + 1));
    const std::string stem(path.substr(folder.size(), dot - folder.size()));
    // A name the script would have to quote around a quote is not used.
    if (stem.empty() || stem.find('"') != std::string::npos)
        return found;
    for (const char* extension : {".TextGrid", ".textgrid", ".srt", ".vtt"}) {
        if (exists(folder + stem + extension)) {
            found.timing = stem + extension;
            break;
        }
    }
    if (!found.timing.empty() && exists(folder + stem + ".wav"))
        found.audio = stem + ".wav";
    return found;
}

bool has_bml_extension(std::string_view path) {
    return ends_with_ignoring_case(path, ".xml") || ends_with_ignoring_case(path, ".bml");
}

bool is_bml_file(std::string_view path, std::string_view text) {
    if (has_bml_extension(path))
        return true;
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    for (;;) {
        text = trim(text);
        if (text.substr(0, 4) != "<!--")
            break;
        const std::size_t end = text.find("-->");
        if (end == std::string_view::npos)
            return false;
        text.remove_prefix(end + 3);
    }
    for (std::string_view start : {"<?xml", "<bml", "<act", "<fml-apml"}) {
        if (text.substr(0, start.size()) != start)
            continue;
        const char next = text.size() > start.size() ? text[start.size()] : '\0';
        if (next == ' ' || next == '>' || next == '/' || next == '\t' || next == '\n' ||
            next == '\r')
            return true;
    }
    return false;
}

}  // namespace mien

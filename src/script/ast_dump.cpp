#include "script/ast_dump.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <sstream>

namespace mien {
namespace {

std::string quoted(std::string_view text) {
    return "\"" + json_escape(text) + "\"";
}

std::string number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

class Dumper {
  public:
    explicit Dumper(const Script& script) : script_(script), file_(*script.file) {}

    std::string where(Span span) const {
        // O(log n) each, whatever the length of the line (SourceFile::line_column).
        const LineColumn a = file_.line_column(span.begin);
        const LineColumn b = file_.line_column(span.end);
        std::string out = std::to_string(a.line) + ":" + std::to_string(a.column);
        if (b.line != a.line) {
            out += "-" + std::to_string(b.line) + ":" + std::to_string(b.column);
        } else if (b.column != a.column) {
            out += "-" + std::to_string(b.column);
        }
        return out;
    }

    void word(std::ostringstream& out, const Word& w) const {
        out << "  " << where(w.span) << " word " << quoted(script_.text(w));
        if (w.leading)
            out << " lead " << quoted(script_.leading_punctuation(w));
        if (w.trailing)
            out << " trail " << quoted(script_.trailing_punctuation(w));
        if (w.has_escapes)
            out << " spoken " << quoted(script_.spoken_text(w));
        out << '\n';
    }

    void modifier(std::ostringstream& out, const Modifier& m) const {
        out << "    " << where(m.span) << ' ' << modifier_kind_name(m.kind) << ' '
            << quoted(script_.text(m.span));
        switch (m.kind) {
            case ModifierKind::intensity_percent:
                out << " = " << number(m.percent) << '%';
                break;
            case ModifierKind::intensity_letter:
                break;
            case ModifierKind::duration:
            case ModifierKind::shift:
            case ModifierKind::bare_duration:
                out << " = " << number(m.time.count()) << "ms";
                break;
            case ModifierKind::side:
                out << (m.side == Side::left ? " = left" : " = right");
                break;
        }
        out << '\n';
    }

    void emblem(std::ostringstream& out, const Emblem& e) const {
        out << "  " << where(e.span) << " emblem " << emblem_kind_name(e.kind) << ' '
            << head_kind_name(e.head_kind) << ' ' << quoted(script_.head(e)) << " at "
            << where(e.head_span) << " before word " << e.next_word << '\n';
        for (const Modifier& m : script_.modifiers_of(e))
            modifier(out, m);
    }

    std::string run() const {
        std::ostringstream out;
        out << "script " << script_.file->path() << '\n';
        out << "directives " << script_.directives.size() << '\n';
        for (const Directive& d : script_.directives) {
            out << "  " << where(d.span) << " @" << d.name << '\n';
            for (const DirectiveArgument& a : d.arguments) {
                out << "    " << where(a.span) << " argument " << quoted(a.text)
                    << (a.quoted ? " quoted" : "") << '\n';
            }
        }
        out << "items " << script_.words.size() << " words, " << script_.emblems.size()
            << " emblems, " << script_.paragraph_breaks.size() << " paragraph breaks\n";
        for_each_item(script_, [&](ItemRef item) {
            switch (item.kind) {
                case ItemKind::word:
                    word(out, script_.words[item.index]);
                    break;
                case ItemKind::emblem:
                    emblem(out, script_.emblems[item.index]);
                    break;
                case ItemKind::paragraph_break: {
                    const ParagraphBreak& p = script_.paragraph_breaks[item.index];
                    out << "  " << where(p.span) << " paragraph before word " << p.next_word
                        << '\n';
                    break;
                }
            }
        });
        return out.str();
    }

  private:
    const Script& script_;
    const SourceFile& file_;
};

template <typename T>
void setting(std::ostringstream& out, const Dumper& d, const char* name,
             const std::optional<Setting<T>>& s, std::string value) {
    if (s)
        out << "  " << name << ' ' << value << " at " << d.where(s->span) << '\n';
}

std::string beat_text(const CheckedScript& c, std::size_t beat) {
    if (beat >= c.beats.size())
        return "end";
    const Beat& b = c.beats[beat];
    switch (b.kind) {
        case BeatKind::word:
            return quoted(c.script->text(c.script->words[b.index]));
        case BeatKind::pause:
            return "pause";
        case BeatKind::paragraph_break:
            return "paragraph";
    }
    return "?";
}

}  // namespace

std::string dump_ast(const Script& script) {
    if (!script.file)
        return "script (none)\n";
    return Dumper(script).run();
}

std::string dump_checked(const CheckedScript& c) {
    if (!c.script || !c.script->file)
        return "checked (none)\n";
    const Dumper d(*c.script);
    std::ostringstream out;
    out << "settings\n";
    const ScriptSettings& s = c.settings;
    if (s.voice)
        setting(out, d, "voice", s.voice, quoted(s.voice->value));
    if (s.rate_wpm)
        setting(out, d, "rate", s.rate_wpm, std::to_string(s.rate_wpm->value) + "wpm");
    if (s.pitch)
        setting(out, d, "pitch", s.pitch, std::to_string(s.pitch->value));
    // Paths are shown as written: resolved ones depend on where the checkout is.
    const auto written = [&](Span span) {
        std::string_view text = c.script->text(span);
        if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
            text = text.substr(1, text.size() - 2);
        }
        return quoted(text);
    };
    if (s.lexicon)
        setting(out, d, "lexicon", s.lexicon, written(s.lexicon->span));
    if (s.face)
        setting(out, d, "face", s.face, written(s.face->span));
    if (s.audio)
        setting(out, d, "audio", s.audio, written(s.audio->span));
    if (s.timing)
        setting(out, d, "timing", s.timing, written(s.timing->span));
    if (s.idle)
        setting(out, d, "idle", s.idle, s.idle->value ? "on" : "off");

    std::size_t words = 0, pauses = 0, paragraphs = 0;
    for (const Beat& b : c.beats) {
        (b.kind == BeatKind::word ? words : b.kind == BeatKind::pause ? pauses : paragraphs)++;
    }
    out << "beats " << c.beats.size() << ": " << words << " words, " << pauses << " pauses, "
        << paragraphs << " paragraph breaks\n";
    for (const CheckedPause& p : c.pauses) {
        out << "  " << d.where(p.span) << " pause " << p.length.count() << "ms"
            << (p.explicit_length ? "" : " (default)") << '\n';
    }
    out << "emblems " << c.emblems.size() << '\n';
    for (const ResolvedEmblem& r : c.emblems) {
        out << "  " << d.where(r.span) << (r.shape == EmblemShape::span ? " span " : " point ");
        if (r.entry) {
            out << r.entry->name;
            if (r.from_symbol)
                out << " (symbol " << quoted(c.script->text(r.span)) << ')';
        } else {
            out << "facs " << format_facs_code(r.activations);
        }
        if (r.intensity != 1.0)
            out << " intensity " << number(r.intensity);
        if (r.side != Side::both)
            out << " side " << (r.side == Side::left ? "L" : "R");
        if (r.explicit_duration)
            out << " duration " << r.duration.count() << "ms";
        if (r.shift.count() != 0)
            out << " shift " << r.shift.count() << "ms";
        if (r.shape == EmblemShape::span) {
            out << " beats [" << r.anchor << ", " << r.end_beat << ") (" << beat_text(c, r.anchor);
            if (r.end_beat > r.anchor + 1)
                out << " .. " << beat_text(c, r.end_beat - 1);
            out << ") closed at " << d.where(r.close_span);
            if (r.close_shift.count() != 0)
                out << " shift " << r.close_shift.count() << "ms";
        } else {
            out << " at beat " << r.anchor << " (" << beat_text(c, r.anchor) << ')';
        }
        out << '\n';
    }
    return out.str();
}

}  // namespace mien

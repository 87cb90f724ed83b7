#include "script/check_script.h"

#include <algorithm>
#include <array>
#include <bitset>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "facs/action_unit.h"
#include "facs/facs_diagnostics.h"
#include "source/closest_names.h"

namespace mien {
namespace {

using std::chrono::milliseconds;

// Longest duration or shift accepted; beyond it a value is surely a typo (and would overflow).
constexpr double kMaxMilliseconds = 3600.0 * 1000.0;
// Highest intensity accepted: above 100% exaggerates (with a warning), beyond this it is a typo
// (and a product with it would overflow).
constexpr double kMaxPercent = 1000.0;

// What the author wrote, for a message: a number of hundreds of digits is quoted by its start.
std::string shortened(std::string_view written) {
    constexpr std::size_t kLongest = 24;
    if (written.size() <= kLongest)
        return std::string(written);
    std::size_t cut = 20;
    while (cut > 0 && (static_cast<unsigned char>(written[cut]) & 0xC0) == 0x80)
        --cut;  // not inside a UTF-8 sequence
    return std::string(written.substr(0, cut)) + "\u2026";
}

std::string format_percent(double percent) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g%%", percent);
    return buffer;
}

// Finds bare symbols among the words quickly: almost every word is rejected by its first byte.
class SymbolIndex {
  public:
    explicit SymbolIndex(const Lexicon& lexicon) : listed_(lexicon.symbols()) {
        for (const LexiconEntry& entry : lexicon.entries()) {
            for (const std::string& symbol : entry.symbols) {
                if (symbol.empty())
                    continue;
                first_bytes_.set(static_cast<unsigned char>(symbol[0]));
                by_symbol_.emplace(symbol, &entry);
            }
        }
    }
    bool may_start_with(char c) const { return first_bytes_.test(static_cast<unsigned char>(c)); }
    const LexiconEntry* find(std::string_view word) const {
        const auto found = by_symbol_.find(word);
        return found == by_symbol_.end() ? nullptr : found->second;
    }
    const std::vector<std::string>& all() const { return listed_; }

  private:
    std::vector<std::string> listed_;  // longest first, for hints
    std::bitset<256> first_bytes_;
    std::unordered_map<std::string_view, const LexiconEntry*> by_symbol_;  // views into entries
};

// What an open emblem is matched by: the entry it resolved to, or a FACS literal's text.
struct SpanKey {
    const LexiconEntry* entry = nullptr;
    std::string_view code;
};

// Emblem heads already looked up, by their text. Scripts repeat a few dozen names thousands of
// times, so this open-addressing table with a cheap hash beats both Lexicon::find (which folds
// case into a new string) and std::unordered_map.
class NameCache {
  public:
    NameCache() : slots_(256) {}

    const LexiconEntry** find(std::string_view name) {
        Slot& slot = slots_[probe(name)];
        return slot.used ? &slot.entry : nullptr;
    }
    const LexiconEntry* insert(std::string_view name, const LexiconEntry* entry) {
        if (2 * (used_ + 1) > slots_.size())
            grow();
        Slot& slot = slots_[probe(name)];
        slot = {name, entry, true};
        ++used_;
        return entry;
    }

  private:
    struct Slot {
        std::string_view name;
        const LexiconEntry* entry = nullptr;
        bool used = false;
    };
    static std::size_t hash(std::string_view text) {
        std::uint64_t h = 14695981039346656037ull;  // FNV-1a
        for (const char c : text)
            h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        return static_cast<std::size_t>(h);
    }
    std::size_t probe(std::string_view name) const {
        const std::size_t mask = slots_.size() - 1;
        std::size_t i = hash(name) & mask;
        while (slots_[i].used && slots_[i].name != name)
            i = (i + 1) & mask;
        return i;
    }
    void grow() {
        std::vector<Slot> old = std::move(slots_);
        slots_.assign(old.size() * 2, Slot{});
        for (const Slot& s : old) {
            if (s.used)
                slots_[probe(s.name)] = s;
        }
    }

    std::vector<Slot> slots_;  // a power of two in size, at most half full
    std::size_t used_ = 0;
};

struct OpenCandidate {
    std::size_t resolved;   // index into CheckedScript::emblems
    std::size_t paragraph;  // paragraph it was written in
};

struct KeyState {
    std::vector<OpenCandidate> open;          // unmatched openings, oldest first
    std::optional<std::size_t> last_matched;  // the latest span matched for this key
};

// The modifiers of one emblem, sorted by meaning, after duplicate checks.
struct ModifierSet {
    const Modifier* intensity = nullptr;  // percent or letter
    const Modifier* duration = nullptr;
    const Modifier* shift = nullptr;
    const Modifier* side = nullptr;
    const Modifier* length = nullptr;  // bare duration
};

bool looks_like_modifier(std::string_view head) {
    if (head.empty())
        return false;
    const char c = head.front();
    if ((c == '~' || c == '+' || c == '-') && head.size() > 1 &&
        std::isdigit(static_cast<unsigned char>(head[1]))) {
        return true;
    }
    if (!std::isdigit(static_cast<unsigned char>(c)))
        return false;
    std::size_t n = 0;
    while (n < head.size() &&
           (std::isdigit(static_cast<unsigned char>(head[n])) || head[n] == '.')) {
        ++n;
    }
    const std::string_view rest = head.substr(n);
    return rest == "%" || rest == "s" || rest == "ms";
}

class ScriptChecker {
  public:
    ScriptChecker(const Script& script, const Lexicon& lexicon, const CheckOptions& options)
        : script_(script),
          lexicon_(lexicon),
          options_(options),
          symbols_(lexicon),
          source_(script.file ? script.file->text().data() : "") {}

    CheckedScript run() {
        out_.script = &script_;
        out_.settings = check_directives(script_, options_.directives, out_.diagnostics);
        out_.beats.reserve(script_.words.size() + script_.paragraph_breaks.size() + 8);
        out_.emblems.reserve(script_.emblems.size() + 8);
        duration_modifiers_.reserve(script_.emblems.size() + 8);
        entry_keys_.resize(lexicon_.entries().size());
        for_each_item(script_, [this](ItemRef item) {
            switch (item.kind) {
                case ItemKind::word:
                    word(item.index);
                    break;
                case ItemKind::emblem:
                    emblem(script_.emblems[item.index]);
                    break;
                case ItemKind::paragraph_break:
                    ++paragraph_;
                    push_beat(BeatKind::paragraph_break, item.index);
                    break;
            }
        });
        finish();
        sort_diagnostics(out_.diagnostics);
        return std::move(out_);
    }

  private:
    // ---- diagnostics ----
    void error(Span span, std::string message, std::string hint,
               std::vector<RelatedLocation> related = {}) {
        out_.diagnostics.push_back(Diagnostic{Severity::error, std::move(message), script_.file,
                                              span, std::move(hint), std::move(related)});
    }
    void warning(Span span, std::string message, std::string hint,
                 std::vector<RelatedLocation> related = {}) {
        out_.diagnostics.push_back(Diagnostic{Severity::warning, std::move(message), script_.file,
                                              span, std::move(hint), std::move(related)});
    }
    RelatedLocation note(Span span, std::string message) const {
        return {script_.file, span, std::move(message)};
    }

    void push_beat(BeatKind kind, std::size_t index) {
        out_.beats.push_back(Beat{kind, static_cast<std::uint32_t>(index)});
    }

    // ---- words and bare symbols ----
    void word(std::size_t index) {
        const Word& w = script_.words[index];
        if (!w.has_escapes && symbols_.may_start_with(source_[w.span.begin])) {
            if (const LexiconEntry* entry = symbols_.find(script_.text(w))) {
                ResolvedEmblem& r = out_.emblems.emplace_back();
                r.span = w.span;
                r.head_span = w.span;
                r.from_symbol = true;
                r.entry = entry;
                r.duration = entry->duration;
                r.anchor = out_.beats.size();
                duration_modifiers_.push_back(nullptr);
                return;
            }
        }
        push_beat(BeatKind::word, index);
    }

    // ---- emblems ----
    void emblem(const Emblem& e) {
        switch (e.kind) {
            case EmblemKind::pause:
                pause(e);
                break;
            case EmblemKind::open:
                open(e);
                break;
            case EmblemKind::close:
                close(e);
                break;
        }
    }

    ModifierSet sort_modifiers(const Emblem& e) {
        ModifierSet set;
        if (e.modifier_count == 0)
            return set;
        for (const Modifier& m : script_.modifiers_of(e)) {
            const Modifier** slot = nullptr;
            const char* what = "";
            switch (m.kind) {
                case ModifierKind::intensity_percent:
                case ModifierKind::intensity_letter:
                    slot = &set.intensity;
                    what = "an intensity";
                    break;
                case ModifierKind::duration:
                    slot = &set.duration;
                    what = "a duration";
                    break;
                case ModifierKind::shift:
                    slot = &set.shift;
                    what = "a shift";
                    break;
                case ModifierKind::side:
                    slot = &set.side;
                    what = "a side";
                    break;
                case ModifierKind::bare_duration:
                    slot = &set.length;
                    what = "a length";
                    break;
            }
            if (*slot) {
                error(m.span, std::string("the emblem already has ") + what,
                      "give each modifier once; remove '" + std::string(script_.text(m.span)) + "'",
                      {note((*slot)->span, "the first one is here")});
                continue;
            }
            *slot = &m;
        }
        return set;
    }

    // A time modifier in milliseconds, or nullopt (reported) when out of range.
    std::optional<milliseconds> time_of(const Modifier& m, bool must_be_positive) {
        const double ms = m.time.count();
        if (!(std::abs(ms) <= kMaxMilliseconds)) {
            error(m.span, "'" + shortened(script_.text(m.span)) + "' is longer than an hour",
                  "times are written in s or ms, as in ~2s or +200ms");
            return std::nullopt;
        }
        const milliseconds rounded{static_cast<milliseconds::rep>(std::llround(ms))};
        if (must_be_positive && rounded.count() <= 0) {
            error(m.span, "'" + std::string(script_.text(m.span)) + "' is no time at all",
                  "a duration or a pause must last at least 1ms");
            return std::nullopt;
        }
        return rounded;
    }

    void pause(const Emblem& e) {
        const ModifierSet set = sort_modifiers(e);
        for (const Modifier* m : {set.intensity, set.shift, set.side}) {
            if (m) {
                error(m->span, "a pause takes only its length",
                      "write {pause} or {pause 500ms}; put expressions in their own emblems");
            }
        }
        const Modifier* length = set.length ? set.length : set.duration;
        if (set.length && set.duration) {
            error(set.duration->span, "the pause already has a length",
                  "write one length, as in {pause 500ms}", {note(set.length->span, "it is here")});
        }
        CheckedPause p{e.span, kDefaultPause, false};
        if (length) {
            if (const auto t = time_of(*length, true)) {
                p.length = *t;
                p.explicit_length = true;
            }
        }
        out_.pauses.push_back(p);
        push_beat(BeatKind::pause, out_.pauses.size() - 1);
    }

    // The entry or FACS code an emblem's head names; nullopt (reported) when it names nothing.
    struct Resolution {
        const LexiconEntry* entry = nullptr;
        std::vector<AuActivation> activations;  // FACS literals
        SpanKey key;
    };

    std::optional<Resolution> resolve(const Emblem& e) {
        const std::string_view head = script_.head(e);
        if (looks_like_modifier(head)) {
            error(e.head_span, "the emblem has a modifier but no expression",
                  "write the expression first, as in {smile " + std::string(head) + "}");
            return std::nullopt;
        }
        if (e.head_kind == HeadKind::facs_code) {
            // Studies repeat their codes; each is decoded once.
            const auto [cached, fresh] = facs_codes_.try_emplace(head);
            if (fresh)
                cached->second = parse_facs_code(head, options_.scale);
            const FacsCode& code = cached->second;
            append_facs_diagnostics(code, script_.file, e.head_span.begin, out_.diagnostics);
            if (!code.ok() || code.activations.empty())
                return std::nullopt;
            Resolution r;
            r.activations = code.activations;
            r.key.code = head;
            return r;
        }
        if (head == "pause") {
            error(e.span, "a pause is not a span",
                  "write {pause} or {pause 500ms} on its own; it needs no closing");
            return std::nullopt;
        }
        const LexiconEntry** cached = names_.find(head);
        const LexiconEntry* entry = cached ? *cached : names_.insert(head, lexicon_.find(head));
        if (!entry) {
            error(e.head_span, "unknown expression '" + std::string(head) + "'",
                  unknown_name_hint(head));
            return std::nullopt;
        }
        Resolution r;
        r.entry = entry;
        r.key.entry = entry;
        return r;
    }

    std::string unknown_name_hint(std::string_view head) {
        const bool symbol_like = std::none_of(head.begin(), head.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c));
        });
        if (symbol_like) {
            std::string list;
            std::size_t shown = 0;
            for (const std::string& s : symbols_.all()) {
                if (shown == 12)
                    break;
                list += (shown++ ? " " : "") + s;
            }
            return list.empty() ? "the dictionary declares no symbols"
                                : "the dictionary's symbols are " + list;
        }
        // A suggestion costs a comparison with every name of the dictionary: computed once per
        // unknown name, and for the first kMaxDiagnosticsPerFile names only (no more are shown),
        // so that {x} 30,000 times or 30,000 different typos check in linear time.
        const std::string list = "`mien lexicon list` shows every entry";
        if (const auto known = suggestions_.find(head); known != suggestions_.end())
            return known->second;
        if (suggestions_.size() >= kMaxDiagnosticsPerFile)
            return list;
        if (!all_names_)
            all_names_ = lexicon_.names();
        const std::string suggestion = did_you_mean(closest_names(head, *all_names_));
        std::string hint =
            suggestion.empty() ? "no dictionary entry is close; " + list : suggestion + " " + list;
        suggestions_.emplace(std::string(head), hint);
        return hint;
    }

    // Applies the intensity, duration, shift and side modifiers to an opening or point emblem.
    void apply(const ModifierSet& set, ResolvedEmblem& r, std::string_view shown_name) {
        if (set.intensity) {
            const Modifier& m = *set.intensity;
            if (m.kind == ModifierKind::intensity_letter) {
                r.intensity = options_.scale.of_letter(m.letter);
            } else {
                r.intensity = m.percent / 100.0;
                if (!(m.percent <= kMaxPercent)) {
                    error(m.span,
                          "intensity '" + shortened(script_.text(m.span)) + "' is above " +
                              format_percent(kMaxPercent),
                          "intensities are percentages, as in 80%; above 100% exaggerates");
                    r.intensity = 1.0;
                } else if (m.percent > 100.0) {
                    warning(m.span, "intensity " + format_percent(m.percent) + " is above 100%",
                            "the expression is exaggerated; each action unit is still capped at "
                            "100%");
                }
            }
        }
        if (set.shift) {
            if (const auto t = time_of(*set.shift, false))
                r.shift = *t;
        }
        if (set.duration) {
            if (const auto t = time_of(*set.duration, true)) {
                r.duration = *t;
                r.explicit_duration = true;
            }
        }
        if (set.length) {
            const std::string written(script_.text(set.length->span));
            error(set.length->span, "a bare time means nothing here",
                  "write ~" + written + " for a duration or +" + written +
                      " for a shift; a bare length belongs to {pause " + written + "}");
        }
        if (set.side)
            apply_side(*set.side, r, shown_name);
    }

    void apply_side(const Modifier& m, ResolvedEmblem& r, std::string_view shown_name) {
        std::vector<AuActivation> aus(r.aus().begin(), r.aus().end());
        bool any = false;
        for (AuActivation& a : aus) {
            const ActionUnit* au = find_au(a.au);
            if (au && au->can_be_unilateral) {
                a.side = m.side;
                any = true;
            }
        }
        if (!any) {
            error(m.span, "'" + std::string(shown_name) + "' cannot be one-sided",
                  "none of its action units can be scored L or R; remove '" +
                      std::string(script_.text(m.span)) + "'");
            return;
        }
        r.side = m.side;
        r.activations = std::move(aus);
    }

    void open(const Emblem& e) {
        const ModifierSet set = sort_modifiers(e);
        std::optional<Resolution> resolution = resolve(e);
        if (!resolution) {
            failed_heads_.insert(script_.head(e));
            failed_in_paragraph_.push_back({script_.head(e), paragraph_});
            return;
        }
        // Built in place: the struct is large and most scripts have many emblems.
        ResolvedEmblem& r = out_.emblems.emplace_back();
        r.span = e.span;
        r.head_span = e.head_span;
        r.entry = resolution->entry;
        r.activations = std::move(resolution->activations);
        r.duration = r.entry ? r.entry->duration : kDefaultFacsDuration;
        r.anchor = out_.beats.size();
        apply(set, r, script_.head(e));
        duration_modifiers_.push_back(set.duration);
        key_state(resolution->key).open.push_back({out_.emblems.size() - 1, paragraph_});
    }

    void close(const Emblem& e) {
        const ModifierSet set = sort_modifiers(e);
        for (const Modifier* m : {set.intensity, set.duration, set.side, set.length}) {
            if (m) {
                error(m->span, "a closing emblem takes only a shift",
                      "put '" + std::string(script_.text(m->span)) +
                          "' on the opening emblem; {/x +200ms} ends the span later");
            }
        }
        const std::string_view head = script_.head(e);
        if (!failed_heads_.empty() && failed_heads_.count(head))
            return;  // its opening was already reported
        std::optional<Resolution> resolution = resolve(e);
        if (!resolution)
            return;
        KeyState& state = key_state(resolution->key);
        if (state.open.empty()) {
            if (misspelt_opening(head))
                return;  // `{hapy} ... {/happy}`: one mistake, reported
            warning(e.span, "'{/" + std::string(head) + "}' closes a span that was never opened",
                    "open it with {" + std::string(head) +
                        "} before the words it goes with, or remove this");
            return;
        }
        const OpenCandidate candidate = state.open.back();
        state.open.pop_back();
        ResolvedEmblem& opening = out_.emblems[candidate.resolved];
        if (candidate.paragraph != paragraph_) {
            error(e.span,
                  "'{/" + std::string(head) + "}' closes a span opened in an earlier paragraph",
                  "spans end at a blank line: close it before the blank line, and open it again "
                  "after it if it should go on",
                  {note(opening.span, "the span is opened here")});
            return;
        }
        if (state.last_matched &&
            out_.emblems[*state.last_matched].span.begin > opening.span.begin) {
            const ResolvedEmblem& inner = out_.emblems[*state.last_matched];
            warning(inner.span,
                    "overlapping spans of '" + std::string(script_.text(inner.head_span)) + "'",
                    "a span of an expression inside another of the same expression adds "
                    "nothing; close the first before opening the second",
                    {note(opening.span, "the outer span opens here")});
        }
        state.last_matched = candidate.resolved;
        opening.shape = EmblemShape::span;
        opening.close_span = e.span;
        opening.end_beat = out_.beats.size();
        if (set.shift) {
            if (const auto t = time_of(*set.shift, false))
                opening.close_shift = *t;
        }
        if (const Modifier* duration = duration_modifiers_[candidate.resolved]) {
            const Span* duration_span = &duration->span;
            error(*duration_span, "a span lasts as long as the words it encloses",
                  "remove '" + std::string(script_.text(*duration_span)) + "', or remove '{/" +
                      std::string(head) + "}' to make it a point emblem of that length");
            opening.duration = milliseconds{0};
            opening.explicit_duration = false;
        } else {
            opening.duration = milliseconds{0};
        }
        if (opening.end_beat == opening.anchor) {
            warning(opening.span, "span '" + std::string(head) + "' encloses no words",
                    "put the words it goes with between {" + std::string(head) + "} and {/" +
                        std::string(head) + "}");
        }
    }

    // True when an opening in this paragraph failed to resolve and looks like a misspelling of
    // `head`: the close then belongs to it, and its error already covers the close.
    bool misspelt_opening(std::string_view head) const {
        for (auto it = failed_in_paragraph_.rbegin(); it != failed_in_paragraph_.rend(); ++it) {
            if (it->paragraph != paragraph_)
                break;
            const int allowed = std::max(1, static_cast<int>(head.size()) / 3);
            if (bounded_edit_distance(it->head, head, allowed) <= allowed)
                return true;
        }
        return false;
    }

    KeyState& key_state(const SpanKey& key) {
        if (key.entry) {
            return entry_keys_[static_cast<std::size_t>(key.entry - lexicon_.entries().data())];
        }
        return code_keys_[key.code];
    }

    void finish() {
        for (const ResolvedEmblem& r : out_.emblems) {
            if (r.shape == EmblemShape::point && r.anchor == out_.beats.size()) {
                warning(r.span, "emblem at the end with no text after it",
                        "a point emblem starts at the next word; add text or a {pause} after "
                        "it");
            }
        }
    }

    const Script& script_;
    const Lexicon& lexicon_;
    const CheckOptions& options_;
    SymbolIndex symbols_;
    const char* source_;  // the script's text
    CheckedScript out_;
    std::size_t paragraph_ = 0;
    // Parallel to out_.emblems: the duration modifier of each opening (into the Script).
    std::vector<const Modifier*> duration_modifiers_;
    // Span state by key: entries by their index in the lexicon, FACS codes by their text.
    std::vector<KeyState> entry_keys_;
    std::unordered_map<std::string_view, KeyState> code_keys_;
    NameCache names_;
    std::unordered_map<std::string_view, FacsCode> facs_codes_;
    std::unordered_set<std::string_view> failed_heads_;
    struct FailedOpening {
        std::string_view head;
        std::size_t paragraph;
    };
    std::vector<FailedOpening> failed_in_paragraph_;  // openings that named nothing
    std::optional<std::vector<std::string>> all_names_;
    std::map<std::string, std::string, std::less<>> suggestions_;  // unknown name -> its hint
};

}  // namespace

CheckedScript check_script(const Script& script, const Lexicon& lexicon,
                           const CheckOptions& options) {
    return ScriptChecker(script, lexicon, options).run();
}

std::vector<Diagnostic> script_diagnostics(const ScriptParse& parse, const CheckedScript& checked) {
    std::vector<Diagnostic> all = parse.diagnostics;
    all.insert(all.end(), checked.diagnostics.begin(), checked.diagnostics.end());
    sort_diagnostics(all);
    return all;
}

const char* beat_kind_name(BeatKind kind) {
    switch (kind) {
        case BeatKind::word:
            return "word";
        case BeatKind::pause:
            return "pause";
        case BeatKind::paragraph_break:
            return "paragraph";
    }
    return "word";
}

}  // namespace mien

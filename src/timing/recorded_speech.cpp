#include "timing/recorded_speech.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "source/ascii_case.h"
#include "source/utf16.h"
#include "source/utf8.h"
#include "speech/aligner_labels.h"
#include "speech/subtitles.h"
#include "speech/viseme_table.h"
#include "speech/wav_file.h"
#include "timing/number_words.h"
#include "timing/syllables.h"

namespace mien {
namespace {

// Lower case for the alphabets aligners' dictionaries are written in (Latin, Greek, Cyrillic);
// other scripts have no case.
std::uint32_t fold_case(std::uint32_t cp) {
    if (cp >= 'A' && cp <= 'Z')
        return cp + 0x20;
    if ((cp >= 0xC0 && cp <= 0xDE && cp != 0xD7) || (cp >= 0x391 && cp <= 0x3AB) ||
        (cp >= 0x410 && cp <= 0x42F))
        return cp + 0x20;
    if (cp >= 0x400 && cp <= 0x40F)
        return cp + 0x50;
    if (cp >= 0x100 && cp <= 0x17F && cp != 0x130 && cp != 0x138 && cp != 0x149)
        return (cp >= 0x139 && cp <= 0x148) || (cp >= 0x179 && cp <= 0x17E) ? cp + (cp % 2)
                                                                            : cp | 1u;
    return cp;
}

// Punctuation, symbols and spaces that are not part of a word's spelling.
bool is_not_spelling(std::uint32_t cp) {
    if (cp < 0x80)
        return !std::isalnum(static_cast<int>(cp));
    return (cp >= 0xA0 && cp <= 0xBF) || cp == 0xD7 || cp == 0xF7 ||
           (cp >= 0x2000 && cp <= 0x206F) || (cp >= 0x3000 && cp <= 0x303F) ||
           (cp >= 0x0300 && cp <= 0x036F);  // combining marks: "é" written as e + ´
}

bool is_filler(const std::string& key) {
    static const std::array<const char*, 8> fillers = {"uh", "um",  "er", "ah",
                                                       "eh", "hmm", "mm", "erm"};
    return std::any_of(fillers.begin(), fillers.end(), [&](const char* f) { return key == f; });
}

std::string seconds_text(Seconds t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f s", t.count());
    return text;
}

std::string file_name(const SourceFilePtr& file) {
    return file ? std::filesystem::path(file->path()).filename().string() : "the alignment";
}

struct ScriptWord {
    const SpeechToken* token;
    std::string key;
};

// A word's key and, for a number written in digits, the keys of the ways it is said.
struct MatchKeys {
    std::string key;
    std::vector<std::string> spoken;  // number_words.h; empty for a word that is not a number

    explicit MatchKeys(std::string word_key)
        : key(std::move(word_key)), spoken(spoken_number_forms(key)) {}
    bool says(const std::string& other) const {
        return other == key || std::find(spoken.begin(), spoken.end(), other) != spoken.end();
    }
    // How many words may say it: a number takes up to kMaxNumberWords, any other word three
    // (an aligner's "gonna" for the script's "going to").
    std::size_t most_words() const { return spoken.empty() ? 3 : kMaxNumberWords; }
};

class Matcher {
  public:
    Matcher(std::vector<ScriptWord> script, const std::vector<AlignedWord>& aligned,
            const AlignmentSource& source)
        : script_(std::move(script)), aligned_(aligned), source_(source) {
        for (const AlignedWord& a : aligned_)
            keys_.emplace_back(word_match_key(a.text));
        for (const ScriptWord& w : script_)
            script_keys_.emplace_back(w.key);
        times_.resize(script_.size());
    }

    AlignmentMatch run(std::span<const SpeechToken> tokens) {
        std::size_t i = 0;
        std::size_t j = 0;
        while (i < script_.size() && errors_ < kMaxErrors) {
            if (j >= aligned_.size()) {
                report_out_of_words(i);
                break;
            }
            if (match_here(i, j))
                continue;
            if (is_filler(keys_[j].key)) {
                ++j;
                continue;
            }
            report_mismatch(i, j);
            resynchronise(i, j);
        }
        if (errors_ == 0 && j < aligned_.size())
            report_left_over(j);

        AlignmentMatch match;
        match.diagnostics = std::move(diagnostics_);
        if (!match.ok())
            return match;
        Timeline& timeline = match.timeline;
        for (std::size_t w = 0; w < script_.size(); ++w) {
            TimedWord word;
            word.text = script_[w].token->text;
            word.source = script_[w].token->source;
            const Seconds previous =
                timeline.words.empty() ? Seconds(0) : timeline.words.back().end;
            word.start = std::max(times_[w].first, previous);
            word.end = std::max(times_[w].second, word.start);
            timeline.words.push_back(std::move(word));
        }
        Seconds end = source_.end;
        if (!timeline.words.empty())
            end = std::max(end, timeline.words.back().end);
        add_token_pauses(tokens, timeline, end);
        timeline.end = end;
        return match;
    }

  private:
    static constexpr int kMaxErrors = 10;

    bool same(std::size_t i, std::size_t j) const {
        return script_keys_[i].says(keys_[j].key) || keys_[j].says(script_keys_[i].key) ||
               is_unknown_word(aligned_[j].text);
    }

    // One script word to one, two or three aligned words, or two or three script words to one
    // aligned word; advances both on success.
    bool match_here(std::size_t& i, std::size_t& j) {
        if (same(i, j)) {
            times_[i] = {aligned_[j].start, aligned_[j].end};
            ++i;
            ++j;
            return true;
        }
        for (std::size_t n = 2; n <= script_keys_[i].most_words(); ++n) {
            if (j + n > aligned_.size())
                break;
            std::string joined;
            for (std::size_t k = 0; k < n; ++k)
                joined += keys_[j + k].key;
            if (!joined.empty() && script_keys_[i].says(joined)) {
                times_[i] = {aligned_[j].start, aligned_[j + n - 1].end};
                ++i;
                j += n;
                return true;
            }
        }
        for (std::size_t n = 2; n <= keys_[j].most_words(); ++n) {
            if (i + n > script_.size())
                break;
            std::string joined;
            int syllables = 0;
            for (std::size_t k = 0; k < n; ++k) {
                joined += script_[i + k].key;
                syllables += std::max(1, count_syllables(script_[i + k].token->text));
            }
            if (keys_[j].says(joined)) {
                // Shared by syllables, as an utterance interval is.
                const Seconds start = aligned_[j].start;
                const Seconds length = aligned_[j].end - start;
                int before = 0;
                for (std::size_t k = 0; k < n; ++k) {
                    const int s = std::max(1, count_syllables(script_[i + k].token->text));
                    times_[i + k] = {start + length * (double(before) / syllables),
                                     start + length * (double(before + s) / syllables)};
                    before += s;
                }
                i += n;
                ++j;
                return true;
            }
        }
        return false;
    }

    // After a mismatch, the nearest place where two words in a row agree again (a word left
    // out, added or changed); else both move on by one.
    void resynchronise(std::size_t& i, std::size_t& j) {
        constexpr std::size_t kSearch = 8;
        for (std::size_t d = 1; d <= kSearch; ++d) {
            for (std::size_t x = 0; x <= d; ++x) {
                const std::size_t si = i + x;
                const std::size_t aj = j + (d - x);
                if (si >= script_.size() || aj >= aligned_.size())
                    continue;
                const bool next_agrees =
                    si + 1 >= script_.size() || aj + 1 >= aligned_.size() || same(si + 1, aj + 1);
                if (same(si, aj) && next_agrees) {
                    i = si;
                    j = aj;
                    return;
                }
            }
        }
        ++i;
        ++j;
    }

    Diagnostic at_script_word(std::size_t i, std::string message, std::string hint) const {
        return make_error(source_.script, script_[i].token->source, std::move(message),
                          std::move(hint));
    }

    std::string hint() const {
        return "the script's words must be those of " + file_name(source_.alignment) +
               ", in order; correct the script, or align the recording again with the script's "
               "text";
    }

    void report_mismatch(std::size_t i, std::size_t j) {
        const AlignedWord& a = aligned_[j];
        Diagnostic d =
            at_script_word(i,
                           "script says '" + script_[i].token->text + "', the alignment has '" +
                               a.text + "' at " + seconds_text(a.start),
                           hint());
        if (source_.alignment)
            d.related.push_back({source_.alignment, a.span, "the aligned word '" + a.text + "'"});
        diagnostics_.push_back(std::move(d));
        ++errors_;
    }

    void report_out_of_words(std::size_t i) {
        std::string message = "script says '" + script_[i].token->text + "', the alignment has ";
        if (aligned_.empty()) {
            message += "no words";
        } else {
            message += "no more words (its last, '" + aligned_.back().text + "', ends at " +
                       seconds_text(aligned_.back().end) + ")";
        }
        diagnostics_.push_back(at_script_word(i, std::move(message), hint()));
        ++errors_;
    }

    void report_left_over(std::size_t j) {
        const std::size_t n = aligned_.size() - j;
        std::string words;
        for (std::size_t k = j; k < aligned_.size() && k < j + 3; ++k)
            words += (k == j ? "'" : ", '") + aligned_[k].text + "'";
        if (n > 3)
            words += ", ...";
        Diagnostic d = make_error(source_.script, source_.directive,
                                  "the alignment has " + std::to_string(n) + " more word" +
                                      (n == 1 ? "" : "s") + " after the script's last (" + words +
                                      " from " + seconds_text(aligned_[j].start) + ")",
                                  "the script must contain every word of the recording, in order");
        if (source_.alignment)
            d.related.push_back({source_.alignment, aligned_[j].span, "the first left over"});
        diagnostics_.push_back(std::move(d));
    }

    std::vector<ScriptWord> script_;
    const std::vector<AlignedWord>& aligned_;
    std::vector<MatchKeys> keys_;         // of the aligned words
    std::vector<MatchKeys> script_keys_;  // of the script's words
    const AlignmentSource& source_;
    std::vector<std::pair<Seconds, Seconds>> times_;
    std::vector<Diagnostic> diagnostics_;
    int errors_ = 0;
};

bool has_extension(const std::string& path, std::initializer_list<const char*> extensions) {
    const std::string ext = lower_ascii(std::filesystem::path(path).extension().string());
    return std::any_of(extensions.begin(), extensions.end(),
                       [&](const char* e) { return ext == e; });
}

}  // namespace

std::vector<PhonemeSegment> fit_phonemes(const SpeechTiming& spoken, const Timeline& recorded) {
    // Knots of a monotone map from synthesised time to recorded time.
    std::vector<std::pair<double, double>> knots{{0.0, 0.0}};
    auto add = [&](Seconds from, Seconds to) {
        const double x = from.count(), y = to.count();
        if (x > knots.back().first && y >= knots.back().second)
            knots.push_back({x, y});
    };
    const std::size_t n = std::min(spoken.timeline.words.size(), recorded.words.size());
    for (std::size_t w = 0; w < n; ++w) {
        const TimedWord& s = spoken.timeline.words[w];
        const TimedWord& r = recorded.words[w];
        if (s.end <= s.start)
            continue;  // spoken as part of a neighbour
        add(s.start, r.start);
        add(s.end, r.end);
    }
    add(std::max(spoken.timeline.end, Seconds(knots.back().first + 1e-3)),
        std::max(recorded.end, Seconds(knots.back().second)));
    auto map = [&](Seconds t) {
        const double x = t.count();
        auto it = std::upper_bound(knots.begin(), knots.end(), x,
                                   [](double v, const auto& k) { return v < k.first; });
        if (it == knots.begin())
            return Seconds(knots.front().second);
        if (it == knots.end())
            return Seconds(knots.back().second);
        const auto& [x1, y1] = *it;
        const auto& [x0, y0] = *(it - 1);
        return Seconds(y0 + (y1 - y0) * (x - x0) / (x1 - x0));
    };
    std::vector<PhonemeSegment> fitted;
    for (const PhonemeSegment& p : spoken.phonemes) {
        PhonemeSegment f = p;
        f.start = map(p.start);
        f.end = map(p.end);
        if (f.end > f.start)
            fitted.push_back(std::move(f));
    }
    return fitted;
}

std::string word_match_key(std::string_view word) {
    std::string key;
    for (std::size_t i = 0; i < word.size();) {
        const std::uint32_t cp = next_code_point(word, i);
        if (!is_not_spelling(cp))
            append_utf8(key, fold_case(cp));
    }
    return key;
}

std::vector<AlignedWord> aligned_words(const AlignmentTier& tier) {
    std::vector<AlignedWord> words;
    for (const AlignedInterval& interval : tier.intervals) {
        if (is_silence_label(interval.text) || is_noise_label(interval.text))
            continue;
        if (is_unknown_word(interval.text)) {
            words.push_back({interval.text, interval.start, interval.end, interval.span});
            continue;
        }
        std::vector<std::string> texts;
        for (const SpeechToken& token : split_speech_text(interval.text)) {
            if (token.kind == SpeechToken::Kind::word && !word_match_key(token.text).empty())
                texts.push_back(token.text);
        }
        int total = 0;
        for (const std::string& t : texts)
            total += std::max(1, count_syllables(t));
        const Seconds length = interval.end - interval.start;
        int before = 0;
        for (const std::string& t : texts) {
            const int s = std::max(1, count_syllables(t));
            words.push_back({t, interval.start + length * (double(before) / total),
                             interval.start + length * (double(before + s) / total),
                             interval.span});
            before += s;
        }
    }
    return words;
}

AlignmentMatch time_by_alignment(std::span<const SpeechToken> tokens,
                                 const std::vector<AlignedWord>& words,
                                 const AlignmentSource& source) {
    std::vector<ScriptWord> script;
    for (const SpeechToken& token : tokens) {
        if (token.kind == SpeechToken::Kind::word)
            script.push_back({&token, word_match_key(token.text)});
    }
    return Matcher(std::move(script), words, source).run(tokens);
}

RecordedTiming time_by_recording(std::span<const SpeechToken> tokens,
                                 const ScriptSettings& settings, const SourceFilePtr& script) {
    RecordedTiming result;
    SpeechTiming& timing = result.timing;
    timing.origin = SpeechOrigin::recorded;
    auto& diagnostics = result.diagnostics;
    if (!settings.timing) {
        if (settings.audio) {
            diagnostics.push_back(make_error(
                script, settings.audio->span,
                "@audio needs @timing: mien times a recording by its word alignment",
                "align the recording with the script's text (for example with Montreal Forced "
                "Aligner) and add @timing take.TextGrid"));
        }
        return result;
    }
    const std::string& timing_path = settings.timing->value;
    const Span timing_span = settings.timing->span;

    // The alignment.
    std::string reason;
    const bool subtitles = has_extension(timing_path, {".srt", ".vtt"});
    SourceFilePtr alignment_file = read_source_file(
        timing_path, subtitles ? input_limits::kSubtitles : input_limits::kTextGrid, reason);
    if (!alignment_file) {
        diagnostics.push_back(make_error(
            script, timing_span, "cannot read the timing file '" + timing_path + "': " + reason,
            "paths are relative to the script's folder"));
        return result;
    }
    if (auto utf8 = utf16_to_utf8_if_marked(alignment_file->text()))
        alignment_file = make_source(timing_path, *utf8);
    AlignmentTier tier;
    Seconds alignment_end{0};
    std::optional<TextGrid> grid;
    if (subtitles) {
        SubtitleRead read = parse_subtitles(alignment_file);
        diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
        if (has_errors(diagnostics))
            return result;
        tier = std::move(read.cues);
        if (!tier.intervals.empty())
            alignment_end = tier.intervals.back().end;
    } else {
        TextGridRead read = parse_text_grid(alignment_file);
        diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
        if (has_errors(diagnostics))
            return result;
        grid = std::move(read.grid);
        alignment_end = grid->end;
        const AlignmentTier* words = grid->word_tier();
        if (!words) {
            diagnostics.push_back(make_error(
                script, timing_span, "'" + timing_path + "' has no interval tier of words",
                "the words tier (named \"words\", or the first interval tier) times the script"));
            return result;
        }
        tier = *words;
    }
    const std::vector<AlignedWord> words = aligned_words(tier);

    // The recording.
    if (settings.audio) {
        PcmAudio audio;
        std::string error;
        if (!read_wav(settings.audio->value, audio, error)) {
            diagnostics.push_back(make_error(
                script, settings.audio->span,
                "cannot read the audio file '" + settings.audio->value + "': " + error,
                "mien reads PCM WAVE files: 8, 16, 24 or 32-bit integer, or 32-bit float"));
            return result;
        }
        timing.speech.sample_rate = audio.sample_rate;
        timing.speech.samples = std::move(audio.samples);
        const Seconds audio_end = timing.speech.length();
        // Aligners write the file's length as the grid's end; allow for rounding.
        constexpr Seconds kSlack{0.05};
        const Seconds last = words.empty() ? Seconds(0) : words.back().end;
        if (last > audio_end + kSlack) {
            diagnostics.push_back(make_error(
                script, timing_span,
                "the alignment's words run to " + seconds_text(last) + ", past the end of '" +
                    std::filesystem::path(settings.audio->value).filename().string() + "' (" +
                    seconds_text(audio_end) + ")",
                "was the alignment made for another recording?"));
            return result;
        }
        alignment_end = audio_end;
    }

    AlignmentSource source;
    source.script = script;
    source.alignment = alignment_file;
    source.directive = timing_span;
    source.end = alignment_end;
    AlignmentMatch match = time_by_alignment(tokens, words, source);
    diagnostics.insert(diagnostics.end(), match.diagnostics.begin(), match.diagnostics.end());
    if (!match.ok())
        return result;
    timing.timeline = std::move(match.timeline);

    // The phone tier drives the visemes.
    if (grid) {
        if (const AlignmentTier* phones = grid->phone_tier()) {
            std::vector<std::string> labels;
            for (const AlignedInterval& p : phones->intervals) {
                PhonemeSegment segment;
                segment.start = p.start;
                segment.end = p.end;
                // Spoken noise (MFA's `spn`) moves no lips: the mouth rests, as in a silence.
                segment.label = is_not_a_phone(p.text) ? std::string() : p.text;
                segment.span = p.span;
                if (segment.end > segment.start)
                    timing.phonemes.push_back(segment);
                if (!segment.label.empty())
                    labels.push_back(segment.label);
            }
            timing.alphabet = guess_alphabet(labels);
            timing.phoneme_file = source.alignment;
        }
    }
    timing.ok = true;
    return result;
}

}  // namespace mien

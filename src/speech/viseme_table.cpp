#include "speech/viseme_table.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>
#include <string_view>

#include "facs/facs_diagnostics.h"
#include "source/closest_names.h"
#include "source/data_file.h"
#include "source/line_words.h"
#include "source/utf8.h"
#include "speech/aligner_labels.h"

namespace mien {
namespace {
// A viseme's reach (how long the mouth takes to form it) beyond which a table is refused: ten
// seconds is far past any articulation, and keeps the conversion to milliseconds exact.
constexpr int kLongestReachMs = 10000;
}  // namespace

namespace {

using Word = LineWord;

bool is_ipa_modifier(std::uint32_t cp) {
    return (cp >= 0x0300 && cp <= 0x036F) ||  // combining diacritics, tie bars
           cp == 0x02C8 || cp == 0x02CC ||    // primary and secondary stress
           cp == 0x02D0 || cp == 0x02D1 ||    // length marks
           cp == 0x02B0 || cp == 0x02B2 || cp == 0x02B7 || cp == 0x02E0 ||  // aspiration etc.
           cp == 0x02DE || cp == '\'' || cp == ',' || cp == ':' || cp == '.' || cp == 0x203F ||
           cp == '-';  // espeak-ng's mark of a reduced (unstressed, shortened) vowel
}

std::vector<std::string> code_points(std::string_view s) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t begin = i;
        next_code_point(s, i);
        out.emplace_back(s.substr(begin, i - begin));
    }
    return out;
}

}  // namespace

struct VisemeTableLoader {
    static VisemeTableLoad run(const SourceFilePtr& file) {
        VisemeTableLoad load;
        VisemeTable& table = load.table;
        auto& diagnostics = load.diagnostics;
        std::set<std::pair<int, std::string>> mapped;  // (alphabet, symbol) for duplicates
        struct Mapping {
            Word name;
            std::vector<Word> symbols;
            PhonemeAlphabet alphabet;
        };
        std::vector<Mapping> mappings;

        for (int n = 1; n <= file->line_count(); ++n) {
            const std::vector<Word> words = split_line_words(file->line(n), file->line_start(n));
            if (words.empty())
                continue;
            const Word& key = words[0];
            auto span_of = [](const Word& w) { return Span{w.offset, w.offset + w.text.size()}; };
            if (key.text == "viseme") {
                if (words.size() < 3) {
                    diagnostics.push_back(
                        make_error(file, span_of(key), "a viseme needs a name and a FACS code",
                                   "viseme NAME CODE [dominance=D] [closure] [reach=MS]"));
                    continue;
                }
                Viseme viseme;
                viseme.name = std::string(words[1].text);
                if (table.find_viseme(viseme.name) >= 0) {
                    diagnostics.push_back(make_error(
                        file, span_of(words[1]), "viseme '" + viseme.name + "' is defined twice"));
                    continue;
                }
                if (words[2].text != "-") {
                    const FacsCode code = parse_facs_code(words[2].text);
                    append_facs_diagnostics(code, file, words[2].offset, diagnostics);
                    viseme.targets = code.activations;
                }
                for (std::size_t w = 3; w < words.size(); ++w) {
                    const std::string_view option = words[w].text;
                    const auto eq = option.find('=');
                    const std::string_view name = option.substr(0, eq);
                    const std::string_view value =
                        eq == std::string_view::npos ? "" : option.substr(eq + 1);
                    // The whole value, finite: "1.2.3" is not 1.2 and "inf" is not a weight.
                    double number = 0;
                    const auto [number_end, number_error] =
                        std::from_chars(value.data(), value.data() + value.size(), number);
                    const bool numeric = !value.empty() && number_error == std::errc() &&
                                         number_end == value.data() + value.size() &&
                                         std::isfinite(number);
                    if (name == "closure" && eq == std::string_view::npos) {
                        viseme.closure = true;
                    } else if (name == "dominance" && numeric && number > 0) {
                        viseme.dominance = number;
                    } else if (name == "reach" && numeric && number > 0 &&
                               number <= kLongestReachMs) {
                        viseme.reach = std::chrono::milliseconds(static_cast<int>(number));
                    } else if (name == "reach" && numeric && number > kLongestReachMs) {
                        // Found by fuzz_viseme_table: reach=8e78 overflowed the conversion.
                        diagnostics.push_back(make_error(
                            file, span_of(words[w]),
                            "a reach of " + std::string(value) +
                                " ms is longer than any mouth "
                                "movement",
                            "reach=MS with 0 < MS <= " + std::to_string(kLongestReachMs)));
                    } else {
                        const std::vector<std::string> known{"dominance", "closure", "reach"};
                        std::string hint = did_you_mean(closest_names(name, known));
                        if (hint.empty())
                            hint = "options are dominance=D (D > 0), closure, reach=MS (MS > 0)";
                        diagnostics.push_back(
                            make_error(file, span_of(words[w]),
                                       "bad viseme option '" + std::string(option) + "'", hint));
                    }
                }
                table.visemes_.push_back(std::move(viseme));
            } else if (key.text == "ipa" || key.text == "arpabet") {
                if (words.size() < 3) {
                    diagnostics.push_back(make_error(file, span_of(key),
                                                     "a mapping needs a viseme and symbols",
                                                     std::string(key.text) + " VISEME SYMBOL..."));
                    continue;
                }
                mappings.push_back(
                    {words[1],
                     {words.begin() + 2, words.end()},
                     key.text == "ipa" ? PhonemeAlphabet::ipa : PhonemeAlphabet::arpabet});
            } else {
                const std::vector<std::string> known{"viseme", "ipa", "arpabet"};
                std::string hint = did_you_mean(closest_names(key.text, known));
                if (hint.empty())
                    hint = "lines start with viseme, ipa or arpabet";
                diagnostics.push_back(make_error(
                    file, span_of(key), "unknown line kind '" + std::string(key.text) + "'", hint));
            }
        }
        table.rest_ = table.find_viseme("rest");
        if (table.rest_ < 0) {
            diagnostics.push_back(
                make_error(file, {0, 0}, "the table has no 'rest' viseme", "add: viseme rest -"));
            table.rest_ = 0;
            if (table.visemes_.empty())
                table.visemes_.push_back(Viseme{"rest", {}, 1.0, false, {}});
        }
        // Mappings are resolved after every viseme is known, so their order in the file is free.
        for (const Mapping& m : mappings) {
            std::vector<int> sequence;
            std::size_t at = 0;
            bool ok = true;
            while (at <= m.name.text.size()) {
                const std::size_t plus = std::min(m.name.text.find('+', at), m.name.text.size());
                const std::string_view part = m.name.text.substr(at, plus - at);
                const int index = table.find_viseme(part);
                if (index < 0) {
                    std::vector<std::string> names;
                    for (const Viseme& v : table.visemes_)
                        names.push_back(v.name);
                    diagnostics.push_back(make_error(file,
                                                     {m.name.offset + at, m.name.offset + plus},
                                                     "unknown viseme '" + std::string(part) + "'",
                                                     did_you_mean(closest_names(part, names))));
                    ok = false;
                }
                sequence.push_back(index);
                at = plus + 1;
            }
            if (!ok)
                continue;
            auto& target = m.alphabet == PhonemeAlphabet::ipa ? table.ipa_ : table.arpabet_;
            for (const Word& symbol : m.symbols) {
                const std::string key = normalise_phoneme(symbol.text, m.alphabet);
                if (!mapped.insert({static_cast<int>(m.alphabet), key}).second) {
                    diagnostics.push_back(
                        make_error(file, {symbol.offset, symbol.offset + symbol.text.size()},
                                   "'" + std::string(symbol.text) + "' is mapped twice"));
                    continue;
                }
                target[key] = sequence;
            }
        }
        return load;
    }
};

int VisemeTable::find_viseme(std::string_view name) const {
    for (std::size_t i = 0; i < visemes_.size(); ++i) {
        if (visemes_[i].name == name)
            return static_cast<int>(i);
    }
    return -1;
}

std::string normalise_phoneme(std::string_view label, PhonemeAlphabet alphabet) {
    std::string out;
    if (alphabet == PhonemeAlphabet::arpabet) {
        for (char c : label) {
            if (std::isdigit(static_cast<unsigned char>(c)))
                continue;
            out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        }
        return out;
    }
    for (std::size_t i = 0; i < label.size();) {
        const std::size_t begin = i;
        const std::uint32_t cp = next_code_point(label, i);
        if (!is_ipa_modifier(cp))
            out.append(label.substr(begin, i - begin));
    }
    return out;
}

bool VisemeTable::map(std::string_view label, PhonemeAlphabet alphabet,
                      std::vector<int>& out) const {
    const std::string key = normalise_phoneme(label, alphabet);
    if (key.empty() || is_not_a_phone(label) || is_not_a_phone(key)) {
        out.push_back(rest_);
        return true;
    }
    const auto& table = alphabet == PhonemeAlphabet::ipa ? ipa_ : arpabet_;
    if (auto it = table.find(key); it != table.end()) {
        out.insert(out.end(), it->second.begin(), it->second.end());
        return true;
    }
    if (alphabet == PhonemeAlphabet::arpabet)
        return false;
    // An IPA sequence (diphthong, affricate) not listed as a whole: its symbols in turn.
    std::vector<int> sequence;
    for (const std::string& symbol : code_points(key)) {
        auto it = table.find(symbol);
        if (it == table.end())
            return false;
        sequence.insert(sequence.end(), it->second.begin(), it->second.end());
    }
    out.insert(out.end(), sequence.begin(), sequence.end());
    return true;
}

PhonemeAlphabet guess_alphabet(const std::vector<std::string>& labels) {
    std::size_t arpabet = 0, ipa = 0;
    for (const std::string& label : labels) {
        if (is_not_a_phone(label) || is_unknown_word(label))
            continue;
        bool non_ascii = false, lower_case = false, upper_case = false, other = false;
        std::size_t letters = 0, digits = 0;
        for (char c : label) {
            const auto u = static_cast<unsigned char>(c);
            if (u >= 0x80) {
                non_ascii = true;
            } else if (std::islower(u)) {
                lower_case = true;
                ++letters;
            } else if (std::isupper(u)) {
                upper_case = true;
                ++letters;
            } else if (std::isdigit(u)) {
                ++digits;
            } else {
                other = true;
            }
        }
        if (non_ascii || (lower_case && !other)) {
            ++ipa;
        } else if (upper_case && !other && letters <= 3 &&
                   (digits == 0 ||
                    (digits == 1 && std::isdigit(static_cast<unsigned char>(label.back())) != 0))) {
            ++arpabet;
        }
    }
    return ipa > arpabet ? PhonemeAlphabet::ipa : PhonemeAlphabet::arpabet;
}

VisemeTableLoad parse_viseme_table(const SourceFilePtr& file) {
    return VisemeTableLoader::run(file);
}

VisemeTableLoad load_viseme_table(const std::string& path) {
    VisemeTableLoad load;
    const SourceFilePtr file =
        read_data_file(path, input_limits::kVisemeTable, "viseme table", load.diagnostics);
    return file ? parse_viseme_table(file) : load;
}

}  // namespace mien

#include "suggest/suggestion_rules.h"

#include <charconv>
#include <span>

#include "schedule/file_tokens.h"
#include "source/closest_names.h"
#include "source/data_file.h"
#include "source/limits.h"
#include "suggest/word_key.h"

namespace mien {

std::string_view suggestion_rule_name(SuggestionRuleKind kind) {
    switch (kind) {
        case SuggestionRuleKind::question:
            return "question";
        case SuggestionRuleKind::exclamation:
            return "exclamation";
        case SuggestionRuleKind::negation:
            return "negation";
        case SuggestionRuleKind::affirmation:
            return "affirmation";
        case SuggestionRuleKind::emotive:
            return "emotive";
        case SuggestionRuleKind::symbol:
            return "symbol";
    }
    return "question";
}

const SuggestionRule* SuggestionRules::find(SuggestionRuleKind kind) const {
    for (const SuggestionRule& rule : rules) {
        if (rule.kind == kind)
            return &rule;
    }
    return nullptr;
}

bool matches_at(const WordPattern& pattern, const std::vector<std::string>& keys, std::size_t at) {
    if (pattern.suffix) {
        const std::string& ending = pattern.words.front();
        return at < keys.size() && keys[at].size() > ending.size() &&
               keys[at].compare(keys[at].size() - ending.size(), ending.size(), ending) == 0;
    }
    if (at + pattern.words.size() > keys.size())
        return false;
    for (std::size_t i = 0; i < pattern.words.size(); ++i) {
        if (keys[at + i] != pattern.words[i])
            return false;
    }
    return true;
}

namespace {

// docs/limits.md: a rules file is small; this one holds word lists, so it gets the same 1 MiB.
constexpr InputLimit kSuggestionRules{1 * input_limits::kMiB, "suggestion rules"};

struct RuleStatement {
    std::string_view name;
    SuggestionRuleKind kind;
    bool takes_entry;
};

constexpr RuleStatement kRuleStatements[] = {
    {"question", SuggestionRuleKind::question, true},
    {"exclamation", SuggestionRuleKind::exclamation, true},
    {"negation", SuggestionRuleKind::negation, true},
    {"affirmation", SuggestionRuleKind::affirmation, true},
    {"emotive", SuggestionRuleKind::emotive, false},
    {"symbol", SuggestionRuleKind::symbol, false},
};

const std::vector<std::string>& statement_names() {
    static const std::vector<std::string> names = {"question",
                                                   "exclamation",
                                                   "negation",
                                                   "affirmation",
                                                   "emotive",
                                                   "symbol",
                                                   "negation_words",
                                                   "negation_exceptions",
                                                   "affirmation_words",
                                                   "function_words",
                                                   "negation_window",
                                                   "stack",
                                                   "rate"};
    return names;
}

// A list word: lower-case letters, digits, apostrophes and hyphens; `_` joins the words of a
// phrase; a leading `*` makes it an ending.
bool valid_list_word(std::string_view word, std::string& problem) {
    std::string_view body = word;
    if (!body.empty() && body.front() == '*')
        body.remove_prefix(1);
    if (body.empty() || body.front() == '_' || body.back() == '_') {
        problem = "an empty word";
        return false;
    }
    for (const char c : body) {
        const auto u = static_cast<unsigned char>(c);
        if (c >= 'A' && c <= 'Z') {
            problem = "upper case";
            return false;
        }
        if (u < 0x80 && !(c >= 'a' && c <= 'z') && !(c >= '0' && c <= '9') && c != '\'' &&
            c != '-' && c != '_') {
            problem = std::string("the character '") + c + "'";
            return false;
        }
    }
    return true;
}

class SuggestionRulesReader {
  public:
    SuggestionRulesReader(const SourceFilePtr& file, const Lexicon& lexicon)
        : file_(file), lexicon_(lexicon) {}

    SuggestionRulesLoad run() {
        SuggestionRulesLoad load;
        load.rules.file = file_;
        const std::vector<FileToken> tokens = split_file_tokens(file_->text());
        std::size_t i = 0;
        while (i < tokens.size()) {
            std::size_t j = i;
            while (j < tokens.size() && tokens[j].line == tokens[i].line)
                ++j;
            line_ = std::span<const FileToken>(tokens.data() + i, j - i);
            statement(load.rules);
            i = j;
        }
        load.diagnostics = std::move(diagnostics_);
        return load;
    }

  private:
    void error(Span span, std::string message, std::string hint = {}) {
        diagnostics_.push_back(make_error(file_, span, std::move(message), std::move(hint)));
    }

    void statement(SuggestionRules& rules) {
        const FileToken& head = line_.front();
        for (const RuleStatement& s : kRuleStatements) {
            if (head.text == s.name) {
                rule(rules, s);
                return;
            }
        }
        if (head.text == "negation_words") {
            word_list(rules.negations);
        } else if (head.text == "negation_exceptions") {
            word_list(rules.negation_exceptions);
        } else if (head.text == "affirmation_words") {
            word_list(rules.affirmations);
        } else if (head.text == "function_words") {
            std::vector<WordPattern> words;
            word_list(words, false);
            for (WordPattern& w : words)
                rules.function_words.insert(w.words.front());
        } else if (head.text == "negation_window") {
            number(rules.negation_window, 0, 20, "words");
        } else if (head.text == "rate") {
            number(rules.default_rate_wpm, 80, 450, "words per minute");
        } else if (head.text == "stack") {
            stack(rules);
        } else {
            const std::string s = did_you_mean(closest_names(head.text, statement_names()));
            error(head.span, "unknown statement '" + std::string(head.text) + "'",
                  s.empty()
                      ? "statements are question, exclamation, negation, affirmation, "
                        "emotive, symbol, negation_words, negation_exceptions, affirmation_words, "
                        "function_words, negation_window, stack and rate"
                      : s);
        }
    }

    void rule(SuggestionRules& rules, const RuleStatement& s) {
        const FileToken& head = line_.front();
        if (const SuggestionRule* first = rules.find(s.kind)) {
            Diagnostic d =
                make_error(file_, head.span, "a second '" + std::string(s.name) + "' rule",
                           "each rule is written once; its line's place is its "
                           "priority");
            d.related.push_back({file_, first->span, "the first one is here"});
            diagnostics_.push_back(std::move(d));
            return;
        }
        SuggestionRule r;
        r.kind = s.kind;
        r.span = {head.span.begin, line_.back().span.end};
        if (s.takes_entry) {
            if (line_.size() < 2) {
                error(head.span,
                      "'" + std::string(s.name) + "' needs the dictionary entry it suggests",
                      "such as: " + std::string(s.name) + " " +
                          (s.kind == SuggestionRuleKind::question      ? "question_brows"
                           : s.kind == SuggestionRuleKind::exclamation ? "eyebrow_flash"
                           : s.kind == SuggestionRuleKind::negation    ? "shake"
                                                                       : "nod"));
                return;
            }
            const FileToken& name = line_[1];
            r.entry = lexicon_.find_name(name.text);
            if (!r.entry) {
                const std::string hint = did_you_mean(closest_names(name.text, lexicon_.names()));
                error(name.span, "no dictionary entry '" + std::string(name.text) + "'",
                      hint.empty() ? "'mien lexicon list' shows the entries" : hint);
                return;
            }
            if (line_.size() > 2) {
                error(line_[2].span, "unexpected '" + std::string(line_[2].text) + "'",
                      "a rule names one entry; its words are listed by '" + std::string(s.name) +
                          "_words'");
                return;
            }
        } else if (line_.size() > 1) {
            error(line_[1].span, "unexpected '" + std::string(line_[1].text) + "'",
                  s.kind == SuggestionRuleKind::emotive
                      ? "the emotive words and their entries are in emotive.words"
                      : "a symbol suggests the entry that declares it");
            return;
        }
        rules.rules.push_back(r);
    }

    void word_list(std::vector<WordPattern>& out, bool phrases = true) {
        if (line_.size() < 2) {
            error(line_.front().span,
                  "'" + std::string(line_.front().text) + "' needs at least one word");
            return;
        }
        for (std::size_t k = 1; k < line_.size(); ++k) {
            const FileToken& t = line_[k];
            std::string problem;
            if (!valid_list_word(t.text, problem)) {
                error(t.span, "'" + std::string(t.text) + "' is not a list word: " + problem,
                      "words are written in lower case; '_' joins the words of a phrase "
                      "(of_course), a leading '*' makes an ending (*n't)");
                continue;
            }
            WordPattern p;
            p.span = t.span;
            std::string_view body = t.text;
            if (body.front() == '*') {
                p.suffix = true;
                body.remove_prefix(1);
            }
            if (!phrases && (p.suffix || body.find('_') != std::string_view::npos)) {
                error(t.span, "a function word is one word",
                      "phrases and endings belong in negation_words or affirmation_words");
                continue;
            }
            if (p.suffix && body.find('_') != std::string_view::npos) {
                error(t.span, "an ending is part of one word", "write *n't, not *a_b");
                continue;
            }
            std::size_t start = 0;
            while (start <= body.size()) {
                const std::size_t end = std::min(body.find('_', start), body.size());
                p.words.push_back(word_key(body.substr(start, end - start)));
                start = end + 1;
            }
            out.push_back(std::move(p));
        }
    }

    bool integer(const FileToken& t, int& value) {
        const char* end = t.text.data() + t.text.size();
        const auto [ptr, ec] = std::from_chars(t.text.data(), end, value);
        return ec == std::errc{} && ptr == end;
    }

    void number(int& out, int low, int high, std::string_view unit) {
        const FileToken& head = line_.front();
        if (line_.size() != 2) {
            error(line_.size() < 2 ? head.span : line_[2].span,
                  "'" + std::string(head.text) + "' takes one number",
                  "such as: " + std::string(head.text) + " " + std::to_string(out));
            return;
        }
        int value = 0;
        if (!integer(line_[1], value) || value < low || value > high) {
            error(line_[1].span,
                  "'" + std::string(line_[1].text) + "' is not a whole number from " +
                      std::to_string(low) + " to " + std::to_string(high),
                  "the " + std::string(head.text) + " in " + std::string(unit));
            return;
        }
        out = value;
    }

    void stack(SuggestionRules& rules) {
        const FileToken& head = line_.front();
        if (line_.size() != 3) {
            error(line_.size() < 3 ? head.span : line_[3].span,
                  "'stack' takes an overlap rule and a count", "such as: stack blend 1");
            return;
        }
        OverlapRule overlap;
        if (!parse_overlap_rule(line_[1].text, overlap)) {
            const std::string s =
                did_you_mean(closest_names(line_[1].text, {"blend", "replace", "max"}));
            error(line_[1].span, "unknown overlap rule '" + std::string(line_[1].text) + "'",
                  s.empty() ? "overlap rules are blend, replace and max" : s);
            return;
        }
        int count = 0;
        if (!integer(line_[2], count) || count < 1 || count > 8) {
            error(line_[2].span,
                  "'" + std::string(line_[2].text) + "' is not a whole number from 1 to 8",
                  "how many expressions a region track with this overlap rule holds at once");
            return;
        }
        rules.stack_limit[static_cast<int>(overlap)] = count;
    }

    SourceFilePtr file_;
    const Lexicon& lexicon_;
    std::span<const FileToken> line_;
    std::vector<Diagnostic> diagnostics_;
};

}  // namespace

SuggestionRulesLoad parse_suggestion_rules(const SourceFilePtr& file, const Lexicon& lexicon) {
    return SuggestionRulesReader(file, lexicon).run();
}

SuggestionRulesLoad load_suggestion_rules(const std::string& path, const Lexicon& lexicon) {
    SuggestionRulesLoad load;
    const SourceFilePtr file =
        read_data_file(path, kSuggestionRules, "suggestion rules", load.diagnostics);
    return file ? parse_suggestion_rules(file, lexicon) : load;
}

std::string default_suggestion_rules_path() {
    return default_lexicon_directory() + "/rules/suggest.rules";
}

}  // namespace mien

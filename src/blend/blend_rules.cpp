#include "blend/blend_rules.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "facs/action_unit.h"
#include "lexicon/lexicon.h"
#include "schedule/file_tokens.h"
#include "source/closest_names.h"
#include "source/data_file.h"

namespace mien {

std::string_view au_rule_kind_name(AuRuleKind kind) {
    switch (kind) {
        case AuRuleKind::exclusive:
            return "exclusive";
        case AuRuleKind::opposite:
            return "opposite";
        case AuRuleKind::antagonist:
            return "antagonist";
        case AuRuleKind::implies:
            return "implies";
        case AuRuleKind::cap:
            return "cap";
    }
    return "cap";
}

BlendRules::BlendRules() {
    for (const ActionUnit& au : au_catalogue())
        order_.push_back(au.number);
}

std::vector<int> BlendRules::blink_suppressors() const {
    std::vector<int> aus;
    for (const ChannelOverride& o : overrides_) {
        if (o.owner != Channel::expression || o.other != Channel::idle)
            continue;
        if (std::find(o.targets.begin(), o.targets.end(), 45) == o.targets.end())
            continue;
        for (int au : o.when) {
            if (std::find(aus.begin(), aus.end(), au) == aus.end())
                aus.push_back(au);
        }
    }
    return aus;
}

class BlendRulesReader {
  public:
    explicit BlendRulesReader(const SourceFilePtr& file) : file_(file) {}

    BlendRulesLoad run() {
        BlendRulesLoad load;
        load.rules.file_ = file_;
        const std::vector<FileToken> tokens = split_file_tokens(file_->text());
        std::size_t i = 0;
        std::vector<int> order;
        bool seen_order = false;
        Span order_span;
        while (i < tokens.size()) {
            std::size_t j = i;
            while (j < tokens.size() && tokens[j].line == tokens[i].line)
                ++j;
            line_ = std::span<const FileToken>(tokens.data() + i, j - i);
            statement(load.rules, order, seen_order, order_span);
            i = j;
        }
        if (seen_order) {
            std::vector<int> full = order;
            for (const ActionUnit& au : au_catalogue()) {
                if (std::find(full.begin(), full.end(), au.number) == full.end()) {
                    full.push_back(au.number);
                }
            }
            load.rules.order_ = std::move(full);
        }
        load.diagnostics = std::move(diagnostics_);
        return load;
    }

  private:
    static const std::vector<std::string>& statement_names() {
        static const std::vector<std::string> names = {
            "track", "override", "exclusive", "opposite", "antagonist", "implies", "cap", "order"};
        return names;
    }

    Span line_span() const { return {line_.front().span.begin, line_.back().span.end}; }

    void error(Span span, std::string message, std::string hint = {}) {
        diagnostics_.push_back(make_error(file_, span, std::move(message), std::move(hint)));
        failed_ = true;
    }

    std::string suggest(std::string_view word, const std::vector<std::string>& names,
                        std::string otherwise) {
        const std::string s = did_you_mean(closest_names(word, names));
        return s.empty() ? otherwise : s;
    }

    void statement(BlendRules& rules, std::vector<int>& order, bool& seen_order, Span& order_span) {
        failed_ = false;
        pos_ = 1;
        const FileToken& head = line_.front();
        const std::string_view word = head.text;
        if (word == "track") {
            track(rules);
        } else if (word == "override") {
            override_statement(rules);
        } else if (word == "exclusive" || word == "opposite" || word == "antagonist" ||
                   word == "implies" || word == "cap") {
            au_rule(rules);
        } else if (word == "order") {
            if (seen_order) {
                Diagnostic d = make_error(file_, head.span, "a second 'order' statement");
                d.related.push_back({file_, order_span, "the first one is here"});
                d.hint = "list the whole treatment order in one statement";
                diagnostics_.push_back(std::move(d));
                return;
            }
            seen_order = true;
            order_span = head.span;
            std::vector<int> aus;
            if (!au_list(aus, {}, "order"))
                return;
            if (aus.empty()) {
                error(head.span, "'order' needs the AUs in the order the face applies them");
                return;
            }
            order = std::move(aus);
        } else {
            error(head.span, "unknown statement '" + std::string(word) + "'",
                  suggest(word, statement_names(),
                          "statements are track, override, exclusive, opposite, antagonist, "
                          "implies, cap and order"));
        }
    }

    bool more() const { return pos_ < line_.size(); }
    const FileToken& next() { return line_[pos_++]; }

    bool expect_more(std::string_view what) {
        if (more())
            return true;
        error(line_.back().span,
              "'" + std::string(line_.front().text) + "' needs " + std::string(what) + " here");
        return false;
    }

    bool channel(Channel& out) {
        if (!expect_more("a channel (expression, speech, idle)"))
            return false;
        const FileToken& token = next();
        if (parse_channel(token.text, out))
            return true;
        error(token.span, "unknown channel '" + std::string(token.text) + "'",
              suggest(token.text, {"expression", "speech", "idle"},
                      "channels are expression, speech and idle"));
        return false;
    }

    void track(BlendRules& rules) {
        Channel c;
        if (!channel(c))
            return;
        if (!expect_more("a region (upper_face, lower_face, eyes, head)"))
            return;
        const FileToken& region_token = next();
        FaceRegion region;
        if (!parse_region(region_token.text, region)) {
            error(region_token.span, "unknown region '" + std::string(region_token.text) + "'",
                  suggest(region_token.text, {"upper_face", "lower_face", "eyes", "head"},
                          "regions are upper_face, lower_face, eyes and head"));
            return;
        }
        if (!expect_more("an overlap rule (blend, replace, max)"))
            return;
        const FileToken& rule_token = next();
        OverlapRule rule;
        if (!parse_overlap_rule(rule_token.text, rule)) {
            error(rule_token.span, "unknown overlap rule '" + std::string(rule_token.text) + "'",
                  suggest(rule_token.text, {"blend", "replace", "max"},
                          "overlap rules are blend, replace and max"));
            return;
        }
        if (!at_line_end())
            return;
        rules.tracks_.set(c, region, rule);
    }

    bool at_line_end() {
        if (!more())
            return true;
        error(line_[pos_].span, "unexpected '" + std::string(line_[pos_].text) + "'",
              "one statement per line");
        return false;
    }

    // AU numbers up to the end of the line or one of `stops`; reports unknown and repeated AUs.
    bool au_list(std::vector<int>& aus, std::initializer_list<std::string_view> stops,
                 std::string_view context) {
        while (more()) {
            const FileToken& token = line_[pos_];
            if (std::find(stops.begin(), stops.end(), token.text) != stops.end())
                break;
            ++pos_;
            std::string_view text = token.text;
            if (text.size() > 2 && (text[0] == 'A' || text[0] == 'a') &&
                (text[1] == 'U' || text[1] == 'u')) {
                text.remove_prefix(2);
            }
            double number = 0;
            if (!parse_file_number(text, number) || number != std::floor(number)) {
                error(token.span, "expected an AU number in '" + std::string(context) +
                                      "', found '" + std::string(token.text) + "'");
                return false;
            }
            // A number beyond int's range names no AU (and converting it would be undefined).
            const bool fits_int = std::fabs(number) <= 1e9;
            const int au = fits_int ? static_cast<int>(number) : 0;
            if (!fits_int || !find_au(au)) {
                error(token.span, "unknown action unit " + std::string(token.text),
                      "`mien aus` lists the action units mien knows");
                return false;
            }
            if (std::find(aus.begin(), aus.end(), au) != aus.end()) {
                error(token.span, "AU" + std::to_string(au) + " is listed twice");
                return false;
            }
            aus.push_back(au);
        }
        return true;
    }

    bool percentage(double& amount, double low, double high) {
        if (!expect_more("a percentage such as 50%"))
            return false;
        const FileToken& token = next();
        double value = 0;
        if (token.text.empty() || token.text.back() != '%' ||
            !parse_file_number(token.text.substr(0, token.text.size() - 1), value)) {
            error(token.span,
                  "expected a percentage such as 50%, found '" + std::string(token.text) + "'");
            return false;
        }
        if (value < low * 100 || value > high * 100) {
            error(token.span, "percentage " + std::string(token.text) + " is outside " +
                                  std::to_string(static_cast<int>(low * 100)) + "%.." +
                                  std::to_string(static_cast<int>(high * 100)) + "%");
            return false;
        }
        amount = value / 100.0;
        return true;
    }

    bool keyword(std::string_view expected, std::string_view hint) {
        if (!expect_more("'" + std::string(expected) + "'"))
            return false;
        const FileToken& token = next();
        if (token.text == expected)
            return true;
        error(token.span,
              "expected '" + std::string(expected) + "', found '" + std::string(token.text) + "'",
              std::string(hint));
        return false;
    }

    void override_statement(BlendRules& rules) {
        ChannelOverride o;
        o.span = line_span();
        if (!channel(o.owner))
            return;
        if (!expect_more("block or blend"))
            return;
        const FileToken& mode = next();
        if (mode.text == "block") {
            o.mode = OverrideMode::block;
        } else if (mode.text == "blend") {
            o.mode = OverrideMode::blend;
        } else {
            error(mode.span, "unknown override mode '" + std::string(mode.text) + "'",
                  "block sets the other channel's AUs to 0, blend scales them by 1 - weight");
            return;
        }
        if (!channel(o.other))
            return;
        if (o.other == o.owner) {
            error(line_[pos_ - 1].span, "a channel cannot override itself");
            return;
        }
        if (!au_list(o.targets, {"when"}, "override"))
            return;
        if (o.targets.empty()) {
            error(line_[pos_ - 1].span, "'override' needs the AUs of the other channel it affects");
            return;
        }
        if (more()) {
            ++pos_;  // `when`
            if (!au_list(o.when, {}, "override ... when"))
                return;
            if (o.when.empty()) {
                error(line_[pos_ - 1].span, "'when' needs the AUs whose weight decides");
                return;
            }
        } else {
            o.when = o.targets;
        }
        rules.overrides_.push_back(std::move(o));
    }

    void au_rule(BlendRules& rules) {
        AuRule rule;
        rule.span = line_span();
        const std::string_view kind = line_.front().text;
        if (kind == "exclusive") {
            rule.kind = AuRuleKind::exclusive;
            rule.amount = 0.2;
        } else if (kind == "opposite") {
            rule.kind = AuRuleKind::opposite;
        } else if (kind == "antagonist") {
            rule.kind = AuRuleKind::antagonist;
        } else if (kind == "implies") {
            rule.kind = AuRuleKind::implies;
            rule.amount = 1.0;
        } else {
            rule.kind = AuRuleKind::cap;
        }
        const bool has_second = rule.kind != AuRuleKind::cap;
        const std::string_view separator = rule.kind == AuRuleKind::implies ? "->" : "vs";
        const std::string_view amount_word = rule.kind == AuRuleKind::exclusive    ? "margin"
                                             : rule.kind == AuRuleKind::antagonist ? "reduce"
                                             : rule.kind == AuRuleKind::opposite   ? ""
                                                                                   : "at";
        if (!au_list(rule.first, {separator, amount_word}, kind))
            return;
        if (rule.first.empty()) {
            error(line_.front().span, "'" + std::string(kind) + "' needs AUs after it");
            return;
        }
        if (has_second) {
            if (!keyword(separator,
                         std::string(kind) + " A... " + std::string(separator) + " B...")) {
                return;
            }
            if (!au_list(rule.second, {amount_word}, kind))
                return;
            if (rule.second.empty()) {
                error(line_[pos_ - 1].span, "'" + std::string(separator) + "' needs AUs after it");
                return;
            }
            for (int au : rule.second) {
                if (std::find(rule.first.begin(), rule.first.end(), au) != rule.first.end()) {
                    error(rule.span, "AU" + std::to_string(au) + " is on both sides");
                    return;
                }
            }
        }
        if (more() && !amount_word.empty() && line_[pos_].text == amount_word) {
            ++pos_;
            const double low = rule.kind == AuRuleKind::exclusive ? 0.01 : 0.0;
            if (!percentage(rule.amount, low, 1.0))
                return;
        } else if (rule.kind == AuRuleKind::antagonist || rule.kind == AuRuleKind::cap) {
            error(line_.back().span, "'" + std::string(kind) + "' needs '" +
                                         std::string(amount_word) + " P%' at the end");
            return;
        }
        if (!at_line_end())
            return;
        rules.rules_.push_back(std::move(rule));
    }

    SourceFilePtr file_;
    std::span<const FileToken> line_;
    std::size_t pos_ = 0;
    bool failed_ = false;
    std::vector<Diagnostic> diagnostics_;
};

BlendRulesLoad parse_blend_rules(const SourceFilePtr& file) {
    return BlendRulesReader(file).run();
}

BlendRulesLoad load_blend_rules(const std::string& path) {
    BlendRulesLoad load;
    const SourceFilePtr file =
        read_data_file(path, input_limits::kBlendRules, "blend rules", load.diagnostics);
    return file ? parse_blend_rules(file) : load;
}

std::string default_blend_rules_path() {
    return default_lexicon_directory() + "/rules/blend.rules";
}

}  // namespace mien

// How good are the suggestions? For each script given (mien's own scripts/ by default): its
// expression emblems are taken out (strip_emblems), emblems are suggested for what is left, and
// the suggestions are scored against the author's emblems (docs/suggest.md, "How good are
// they"). Prints one row per script and the totals, then the precision of each rule.
//
//     build/tests/suggest/mien_suggest_evaluation [--within N] [--stripped DIR] [SCRIPT...]
//
// --list also prints, per script, the author's emblems and the suggestions, word by word.
// --stripped DIR also writes each stripped script there, to read or to give to `mien suggest`.
//
// Not a test of a figure (the figures are what they are); ctest runs it so that it keeps
// working, and docs/suggest.md quotes its output.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "blend/blend_rules.h"
#include "lexicon/lexicon.h"
#include "script/check_script.h"
#include "script/parse_script.h"
#include "suggest/emotive_words.h"
#include "suggest/strip_emblems.h"
#include "suggest/suggest_emblems.h"
#include "suggest/suggestion_rules.h"
#include "suggest/suggestion_score.h"

namespace {

using namespace mien;

struct RuleTally {
    std::size_t suggested = 0;
    std::size_t matched = 0;  // same region within the window
};

void print_row(const std::string& name, const SuggestionScore& entry,
               const SuggestionScore& region) {
    std::printf("%-22s %7zu %11zu   %5.2f  %5.2f     %5.2f  %5.2f\n", name.c_str(), entry.authored,
                entry.suggestions, entry.precision(), entry.recall(), region.precision(),
                region.recall());
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t within = 2;
    std::string stripped_folder;
    bool list = false;
    std::vector<std::string> scripts;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--within" && i + 1 < argc) {
            within = static_cast<std::size_t>(std::strtoul(argv[++i], nullptr, 10));
        } else if (arg == "--list") {
            list = true;
        } else if (arg == "--stripped" && i + 1 < argc) {
            stripped_folder = argv[++i];
        } else {
            scripts.push_back(arg);
        }
    }
    const std::string root = MIEN_SOURCE_DIR;
    if (scripts.empty()) {
        for (const auto& entry : std::filesystem::directory_iterator(root + "/scripts")) {
            if (entry.path().extension() == ".mien")
                scripts.push_back(entry.path().string());
        }
        std::sort(scripts.begin(), scripts.end());
    }
    const LexiconLoad lexicon = load_lexicon_directory(root + "/lexicon");
    const SuggestionRulesLoad rules =
        load_suggestion_rules(root + "/lexicon/rules/suggest.rules", lexicon.lexicon);
    const EmotiveWordsLoad words =
        load_emotive_words(root + "/lexicon/rules/emotive.words", lexicon.lexicon);
    const BlendRulesLoad blend = load_blend_rules(root + "/lexicon/rules/blend.rules");
    if (!rules.ok() || !words.ok() || !blend.ok()) {
        std::fprintf(stderr, "the rules do not read cleanly: run 'mien suggest' on a script\n");
        return 1;
    }

    std::printf(
        "matching: a suggestion and an author's emblem pair (one to one) when the word is "
        "at most %zu words from the emblem's words\n\n",
        within);
    std::printf("%-22s %7s %11s   %-12s     %-12s\n", "", "", "", "same entry", "same region");
    std::printf("%-22s %7s %11s   %5s  %5s     %5s  %5s\n", "script", "authored", "suggested",
                "prec", "rec", "prec", "rec");
    SuggestionScore total_entry, total_region;
    std::map<std::string, RuleTally> by_rule;
    for (const std::string& path : scripts) {
        std::string error;
        const SourceFilePtr file = read_source_file(path, input_limits::kScript, error);
        if (!file) {
            std::fprintf(stderr, "cannot read %s: %s\n", path.c_str(), error.c_str());
            return 1;
        }
        const ScriptParse original = parse_script(file);
        const CheckedScript original_check = check_script(original.script, lexicon.lexicon);
        // Bare symbols stay in the stripped text, so they are neither to be found nor counted.
        const std::vector<AuthoredEmblem> authored = authored_emblems(original_check, false);

        const std::string stripped_text = strip_emblems(original.script);
        if (!stripped_folder.empty()) {
            const std::filesystem::path out =
                std::filesystem::path(stripped_folder) / std::filesystem::path(path).filename();
            if (FILE* f = std::fopen(out.c_str(), "wb")) {
                std::fwrite(stripped_text.data(), 1, stripped_text.size(), f);
                std::fclose(f);
            }
        }
        const ScriptParse stripped = parse_script(make_source(path, stripped_text));
        const CheckedScript stripped_check = check_script(stripped.script, lexicon.lexicon);
        if (!original_check.ok() || !stripped_check.ok()) {
            std::fprintf(stderr, "%s does not check (stripped or not)\n", path.c_str());
            return 1;
        }
        const SuggestionResult result =
            suggest_emblems(stripped_check, lexicon.lexicon, rules.rules, words.words, blend.rules);
        const SuggestionScore entry =
            score_suggestions(result.suggestions, authored, SuggestionMatch::same_entry, within);
        const SuggestionScore region =
            score_suggestions(result.suggestions, authored, SuggestionMatch::same_region, within);
        print_row(std::filesystem::path(path).filename().string(), entry, region);
        if (list) {
            const auto word = [&](std::size_t w) {
                return w < original.script.words.size()
                           ? std::string(original.script.bare_text(original.script.words[w]))
                           : std::string("(end)");
            };
            std::printf("    author:   ");
            for (const AuthoredEmblem& a : authored)
                std::printf(" %s@%s", a.entry ? a.entry->name.c_str() : "(FACS)",
                            word(a.first_word).c_str());
            std::printf("\n    suggested:");
            for (const Suggestion& sug : result.suggestions)
                std::printf(" %s@%s", sug.entry->name.c_str(), word(sug.word).c_str());
            std::printf("\n");
        }
        total_entry += entry;
        total_region += region;
        for (const Suggestion& s : result.suggestions) {
            RuleTally& tally = by_rule[std::string(suggestion_rule_name(s.rule))];
            ++tally.suggested;
            const Suggestion one[] = {s};
            tally.matched += score_suggestions(one, authored, SuggestionMatch::same_region, within)
                                 .matched_suggestions;
        }
    }
    print_row("all", total_entry, total_region);
    std::printf("\nper rule (same region): suggested, of which near an author's emblem\n");
    for (const auto& [rule, tally] : by_rule)
        std::printf("  %-12s %3zu %3zu\n", rule.c_str(), tally.suggested, tally.matched);
    return 0;
}

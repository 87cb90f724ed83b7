#include "suggest/suggestion_files.h"

#include <filesystem>
#include <system_error>

namespace mien {

std::string suggestion_rules_folder(const std::string& dictionary) {
    std::string folder = dictionary + "/rules";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(folder + "/suggest.rules", ec))
        folder = default_lexicon_directory() + "/rules";
    const std::filesystem::path near = std::filesystem::proximate(folder, ec);
    if (!ec && !near.empty() && *near.begin() != "..")
        return near.string();
    return folder;
}

SuggestionFiles load_suggestion_files(const std::string& dictionary, const Lexicon& lexicon) {
    const std::string folder = suggestion_rules_folder(dictionary);
    SuggestionRulesLoad rules = load_suggestion_rules(folder + "/suggest.rules", lexicon);
    EmotiveWordsLoad words = load_emotive_words(folder + "/emotive.words", lexicon);
    SuggestionFiles files{std::move(rules.rules), std::move(words.words),
                          std::move(rules.diagnostics)};
    files.diagnostics.insert(files.diagnostics.end(), words.diagnostics.begin(),
                             words.diagnostics.end());
    return files;
}

}  // namespace mien

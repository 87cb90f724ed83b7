#pragma once

#include <string>
#include <vector>

#include "lexicon/lexicon.h"
#include "source/diagnostic.h"
#include "suggest/emotive_words.h"
#include "suggest/suggestion_rules.h"

namespace mien {

// The folder of a dictionary's suggestion rules: its own rules/ when it has suggest.rules, else
// mien's (a user's dictionary need not write its own). Named from the working folder when it
// lies below it, so that a note's "from lexicon/rules/suggest.rules:13:1" stays short.
std::string suggestion_rules_folder(const std::string& dictionary);

// Both files of that folder (suggest.rules, emotive.words), read against `lexicon`: their
// entries point into it, so they are read again for another.
struct SuggestionFiles {
    SuggestionRules rules;
    EmotiveWords words;
    std::vector<Diagnostic> diagnostics;  // the rules' first, then the words'
    bool ok() const { return !has_errors(diagnostics); }
};
SuggestionFiles load_suggestion_files(const std::string& dictionary, const Lexicon& lexicon);

}  // namespace mien

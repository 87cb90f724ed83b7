#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lexicon/lexicon.h"
#include "source/diagnostic.h"
#include "source/source_file.h"
#include "source/span.h"

namespace mien {

// The emotive words the suggestions know (lexicon/rules/emotive.words): each English word with
// the dictionary entry that shows it, its emotion and intensity being the entry's
// (glad -> small_joy, happy -> happy, ecstatic -> strong_joy). One line per entry:
//
//     ENTRY WORD WORD ...       # an entry may have several lines
//
// Entries are pointers into the Lexicon the list was read against, which must outlive it.
struct EmotiveWord {
    const LexiconEntry* entry = nullptr;
    Span span;  // the word in the list's file
};

struct EmotiveWords {
    SourceFilePtr file;
    std::unordered_map<std::string, EmotiveWord> words;  // word_key() -> its entry

    // nullptr when `key` (a word_key) is not emotive.
    const EmotiveWord* find(const std::string& key) const {
        const auto found = words.find(key);
        return found == words.end() ? nullptr : &found->second;
    }
};

struct EmotiveWordsLoad {
    EmotiveWords words;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !has_errors(diagnostics); }
};

// Reads an emotive word list against `lexicon`. A line whose entry is unknown is reported and
// left out; so is a bad word or one listed twice (the first stays). Never throws.
EmotiveWordsLoad parse_emotive_words(const SourceFilePtr& file, const Lexicon& lexicon);
EmotiveWordsLoad load_emotive_words(const std::string& path, const Lexicon& lexicon);

// lexicon/rules/emotive.words of the default lexicon folder.
std::string default_emotive_words_path();

}  // namespace mien

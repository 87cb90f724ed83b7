#include "suggest/emotive_words.h"

#include "schedule/file_tokens.h"
#include "source/closest_names.h"
#include "source/data_file.h"
#include "source/limits.h"
#include "suggest/word_key.h"

namespace mien {
namespace {

// docs/limits.md: a word list of several thousand words is far below this.
constexpr InputLimit kEmotiveWords{1 * input_limits::kMiB, "an emotive word list"};

// Lower-case letters, apostrophes and hyphens (heart-broken); anything else cannot be a word
// the script's words are compared with.
std::string word_problem(std::string_view word) {
    for (const char c : word) {
        if (c >= 'A' && c <= 'Z')
            return "upper case";
        if (static_cast<unsigned char>(c) < 0x80 && !(c >= 'a' && c <= 'z') && c != '\'' &&
            c != '-')
            return std::string("the character '") + c + "'";
    }
    return {};
}

}  // namespace

EmotiveWordsLoad parse_emotive_words(const SourceFilePtr& file, const Lexicon& lexicon) {
    EmotiveWordsLoad load;
    load.words.file = file;
    const std::vector<FileToken> tokens = split_file_tokens(file->text());
    std::size_t i = 0;
    while (i < tokens.size()) {
        std::size_t j = i;
        while (j < tokens.size() && tokens[j].line == tokens[i].line)
            ++j;
        const FileToken& head = tokens[i];
        const LexiconEntry* entry = lexicon.find_name(head.text);
        if (!entry) {
            const std::string hint = did_you_mean(closest_names(head.text, lexicon.names()));
            load.diagnostics.push_back(make_error(
                file, head.span, "no dictionary entry '" + std::string(head.text) + "'",
                hint.empty() ? "a line starts with the entry its words suggest ('mien lexicon "
                               "list' shows them)"
                             : hint));
        } else if (j - i < 2) {
            load.diagnostics.push_back(make_error(
                file, head.span, "'" + std::string(head.text) + "' has no words after it",
                "a line is: ENTRY WORD WORD ..."));
        } else {
            for (std::size_t k = i + 1; k < j; ++k) {
                const FileToken& t = tokens[k];
                if (const std::string problem = word_problem(t.text); !problem.empty()) {
                    load.diagnostics.push_back(make_error(
                        file, t.span, "'" + std::string(t.text) + "' is not a word: " + problem,
                        "words are written in lower case, with letters, apostrophes and "
                        "hyphens only"));
                    continue;
                }
                const std::string key = word_key(t.text);
                if (const EmotiveWord* first = load.words.find(key)) {
                    Diagnostic d =
                        make_error(file, t.span, "'" + std::string(t.text) + "' is listed twice",
                                   "a word suggests one entry; keep the line that fits it best");
                    d.related.push_back(
                        {file, first->span, "first listed here, for '" + first->entry->name + "'"});
                    load.diagnostics.push_back(std::move(d));
                    continue;
                }
                load.words.words.emplace(key, EmotiveWord{entry, t.span});
            }
        }
        i = j;
    }
    return load;
}

EmotiveWordsLoad load_emotive_words(const std::string& path, const Lexicon& lexicon) {
    EmotiveWordsLoad load;
    const SourceFilePtr file =
        read_data_file(path, kEmotiveWords, "emotive word list", load.diagnostics);
    return file ? parse_emotive_words(file, lexicon) : load;
}

std::string default_emotive_words_path() {
    return default_lexicon_directory() + "/rules/emotive.words";
}

}  // namespace mien

#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "lexicon/lexicon.h"

// The dictionary's page (docs/lexicon.md): every entry with its pictures, names, symbols,
// meaning and action units as a Markdown table, and where the pictures of an entry live. `mien
// lexicon list --markdown` writes the page and `mien lexicon render` the pictures
// (cli/verb_lexicon.cpp); what is written here is the same wherever it goes.
namespace mien {

// A list of an entry's words (aliases, symbols, tags) as the page and `lexicon show` write it.
std::string join_words(const std::vector<std::string>& words, std::string_view separator = " ");

// An entry's FACS code ("1+2+5B+26"), "-" for the face at rest.
std::string entry_facs_code(const LexiconEntry& entry);

// The entries sorted by name.
std::vector<const LexiconEntry*> entries_by_name(const Lexicon& lexicon);

// The docs/ folder beside a dictionary folder: where the gallery page and the pictures live.
std::filesystem::path lexicon_docs_folder(const std::string& lexicon_folder);

// The three-quarter picture beside an entry's picture: NAME-3q.png for NAME.png.
std::filesystem::path three_quarter_picture_path(const std::filesystem::path& picture);

// Where an entry's picture is: its PICTURE (relative to its file), else
// docs/images/lexicon/NAME.png beside the dictionary folder. Entry names are unique by their
// name_key, so no two entries share a file, even on a case-insensitive file system.
std::filesystem::path entry_picture_path(const LexiconEntry& e, const std::string& lexicon_folder);

// The page: an introduction, then one table row per entry (sorted by name) with its pictures
// as links from the docs/ folder beside `lexicon_folder` (a note to render them while the front
// one does not exist yet), and the count of entries.
void write_lexicon_page(const Lexicon& lexicon, const std::string& lexicon_folder,
                        std::ostream& out);

}  // namespace mien

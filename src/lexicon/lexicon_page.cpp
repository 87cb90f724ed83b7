#include "lexicon/lexicon_page.h"

#include <algorithm>
#include <system_error>

#include "facs/action_unit.h"
#include "facs/facs_code.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

// A Markdown table cell: '|' would end the cell, so it is escaped (also inside code spans).
std::string cell(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (c == '|')
            out += '\\';
        out += c;
    }
    return out;
}

// The pictures of an entry (front, and three-quarter when there is one) as image links from the
// docs/ folder; while the front one does not exist yet, a note to render it.
std::string picture_cell(const LexiconEntry& e, const std::string& lexicon_folder) {
    const fs::path picture = entry_picture_path(e, lexicon_folder);
    const auto link = [&](const fs::path& p) {
        return p.lexically_relative(lexicon_docs_folder(lexicon_folder)).generic_string();
    };
    std::error_code error;
    if (!fs::exists(picture, error))
        return "`" + link(picture) + "` (not rendered yet)";
    std::string cell = "<img src=\"" + link(picture) + "\" width=\"160\" alt=\"" + e.name + "\">";
    const fs::path side = three_quarter_picture_path(picture);
    if (fs::exists(side, error)) {
        cell += "<img src=\"" + link(side) + "\" width=\"160\" alt=\"" + e.name +
                " from three-quarters\">";
    }
    return cell;
}

// The action units of an entry: its FACS code, then one line per AU with its FACS name.
std::string aus_cell(const LexiconEntry& e) {
    if (e.aus.empty())
        return "- (the face at rest)";
    std::string text = "**" + cell(entry_facs_code(e)) + "**";
    std::vector<int> seen;
    for (const AuActivation& a : e.aus) {
        if (std::find(seen.begin(), seen.end(), a.au) != seen.end())
            continue;
        seen.push_back(a.au);
        const ActionUnit* au = find_au(a.au);
        text += "<br>" + std::to_string(a.au) + " " + std::string(au ? au->name : "?");
    }
    return text;
}

}  // namespace

std::string join_words(const std::vector<std::string>& words, std::string_view separator) {
    std::string out;
    for (const std::string& word : words) {
        if (!out.empty())
            out += separator;
        out += word;
    }
    return out;
}

std::string entry_facs_code(const LexiconEntry& entry) {
    return entry.aus.empty() ? "-" : format_facs_code(entry.aus);
}

std::vector<const LexiconEntry*> entries_by_name(const Lexicon& lexicon) {
    std::vector<const LexiconEntry*> all;
    for (const LexiconEntry& entry : lexicon.entries())
        all.push_back(&entry);
    std::sort(all.begin(), all.end(),
              [](const LexiconEntry* a, const LexiconEntry* b) { return a->name < b->name; });
    return all;
}

fs::path lexicon_docs_folder(const std::string& lexicon_folder) {
    return (fs::path(lexicon_folder) / ".." / "docs").lexically_normal();
}

// Where an entry's picture is: its PICTURE (relative to its file), else
// docs/images/lexicon/NAME.png beside the dictionary folder. Entry names are unique by their
// name_key, so no two entries share a file, even on a case-insensitive file system.
fs::path entry_picture_path(const LexiconEntry& e, const std::string& lexicon_folder) {
    if (!e.picture.empty() && e.file)
        return (fs::path(e.file->path()).parent_path() / e.picture).lexically_normal();
    return lexicon_docs_folder(lexicon_folder) / "images" / "lexicon" / (e.name + ".png");
}

fs::path three_quarter_picture_path(const fs::path& picture) {
    fs::path p = picture;
    p.replace_filename(picture.stem().string() + "-3q" + picture.extension().string());
    return p;
}

void write_lexicon_page(const Lexicon& lexicon, const std::string& folder, std::ostream& out) {
    out << "# The expression dictionary\n\n"
           "Every entry of mien's non-verbal dictionary (the `lexicon/` folder) with a picture of\n"
           "mien's default head at the entry's apex: its name (and aliases), the symbols a script\n"
           "may write instead of the name, what it communicates (and its tags) and its action\n"
           "units. Scripts use an entry as `{name}`, `{alias}` or `{symbol}`; names and aliases\n"
           "ignore case, `-`, `_` and spaces. `mien lexicon show NAME` prints an entry's timing,\n"
           "action units and picture; [lexicon-format.md](lexicon-format.md) describes the entry\n"
           "files, [au-gallery.md](au-gallery.md) shows each action unit alone.\n\n"
           "This page and its pictures are generated: edit the entry files, then run\n\n"
           "    mien lexicon render                # docs/images/lexicon/NAME.png, NAME-3q.png\n"
           "    mien lexicon list --markdown > docs/lexicon.md\n\n"
           "The pictures are 200x200 stills from the front and from three-quarters (the\n"
           "subject's left), lit by the studio lights of [rendering.md](rendering.md);\n"
           "`mien pose NAME` renders a larger one.\n"
           "The FACS codes use the intensity letters A-E (15/30/55/85/100 %; no letter: 100 %),\n"
           "`@n` for other percentages, and L/R for one side of the face (the subject's: on the\n"
           "right of a picture for L).\n\n"
           "| picture | name | symbols | meaning | action units |\n"
           "|---|---|---|---|---|\n";
    for (const LexiconEntry* e : entries_by_name(lexicon)) {
        std::string symbols;
        for (const std::string& s : e->symbols) {
            symbols += (symbols.empty() ? "" : " ") + ("`" + cell(s) + "`");
        }
        std::string name = "`" + e->name + "`";
        if (!e->aliases.empty())
            name += "<br>" + cell(join_words(e->aliases, ", "));
        std::string meaning = cell(e->meaning);
        if (!e->tags.empty())
            meaning += "<br>*" + cell(join_words(e->tags, ", ")) + "*";
        out << "| " << picture_cell(*e, folder) << " | " << name << " | " << symbols << " | "
            << meaning << " | " << aus_cell(*e) << " |\n";
    }
    out << "\n" << lexicon.size() << " entries.\n";
}

}  // namespace mien

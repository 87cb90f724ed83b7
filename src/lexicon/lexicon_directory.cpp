#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <system_error>

#include "lexicon/entry_reader.h"
#include "lexicon/lexicon.h"
#include "lexicon/name_key.h"
#include "source/path_policy.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

// Who holds a name, alias or symbol, and where it was declared, for the note of a duplicate.
struct Claim {
    std::string owner;  // the entry's name
    bool is_name = false;
    SourceFilePtr file;
    Span span;
};

struct Claimed {
    std::string text;
    bool is_name = false;
    Span span;
};

class DirectoryLoader {
  public:
    LexiconLoad run(const std::string& directory) {
        const PathStatus status = path_status(directory);
        if (status.kind != PathKind::folder) {
            const std::string why = status.kind == PathKind::missing      ? "no such folder"
                                    : status.kind == PathKind::unresolved ? status.problem
                                                                          : "not a folder";
            load_.diagnostics.push_back(
                Diagnostic{Severity::error,
                           "cannot read the lexicon folder '" + directory + "': " + why,
                           nullptr,
                           {},
                           "pass a folder of .exp entry files, or set MIEN_LEXICON",
                           {}});
            return std::move(load_);
        }
        folder_ = resolve_path(directory).path;
        // Entry files in name order; an entry that is a symbolic link must stay inside the
        // folder, or a dictionary could make `mien lexicon check` quote any file the user can
        // read in its excerpts.
        struct Found {
            fs::path path;
            std::string refusal;  // why it is not read; empty for an entry to read
        };
        std::vector<Found> found;
        std::error_code error;
        fs::directory_iterator item(directory, error);
        for (; !error && item != fs::directory_iterator(); item.increment(error)) {
            const fs::path& path = item->path();
            if (path.extension() != ".exp")
                continue;
            std::error_code kind_error;
            if (item->is_symlink(kind_error)) {
                const ResolvedPath target = resolve_path(path.string());
                if (!target.ok()) {
                    found.push_back({path, "entry file '" + path.filename().string() +
                                               "' is a symbolic link that cannot be followed: " +
                                               target.problem});
                    continue;
                }
                if (!is_within(target.path, folder_)) {
                    found.push_back({path, "entry file '" + path.filename().string() +
                                               "' is a symbolic link out of the dictionary "
                                               "folder (to '" +
                                               target.path + "'); it is not read"});
                    continue;
                }
            }
            if (item->is_regular_file(kind_error))
                found.push_back({path, {}});
        }
        if (error) {
            load_.diagnostics.push_back(
                Diagnostic{Severity::error,
                           "cannot list the lexicon folder '" + directory + "': " + error.message(),
                           nullptr,
                           {},
                           "pass a folder of .exp entry files, or set MIEN_LEXICON",
                           {}});
        }
        std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
            return a.path.filename().string() < b.path.filename().string();
        });
        for (const Found& file : found) {
            if (file.refusal.empty()) {
                entry(file.path);
                continue;
            }
            ++load_.files_read;
            load_.diagnostics.push_back(Diagnostic{
                Severity::error,
                file.refusal,
                make_source(file.path.string(), ""),
                {},
                "a dictionary's entries are files inside its folder; copy the entry in, or "
                "link to a file inside the folder",
                {}});
        }
        return std::move(load_);
    }

  private:
    void entry(const fs::path& file) {
        EntryRead read = read_entry_file(file.string());
        ++load_.files_read;
        load_.diagnostics.insert(load_.diagnostics.end(), read.diagnostics.begin(),
                                 read.diagnostics.end());
        if (!read.ok())
            return;
        const LexiconEntry& entry = read.entry;
        const SourceFilePtr& source = read.document.source;
        if (!picture_inside(file, read))
            return;

        bool unique = true;
        for (const Claimed& claimed : names_and_symbols(read.document)) {
            auto& table = claimed.is_name ? names_ : symbols_;
            const std::string key = claimed.is_name ? name_key(claimed.text) : claimed.text;
            const auto it = table.find(key);
            if (it == table.end())
                continue;
            const Claim& first = it->second;
            const char* kind =
                claimed.is_name ? (claimed.span == entry.name_span ? "name" : "alias") : "symbol";
            const char* held_as =
                claimed.is_name ? (first.is_name ? "the name" : "an alias") : "a symbol";
            load_.diagnostics.push_back(Diagnostic{
                Severity::error,
                std::string(kind) + " '" + claimed.text + "' is already " + held_as +
                    " of entry '" + first.owner + "'",
                source,
                claimed.span,
                "names, aliases and symbols are unique across the dictionary; this entry is left "
                "out until it is renamed",
                {{first.file, first.span, "entry '" + first.owner + "' declares it here"}}});
            unique = false;
        }
        if (!unique)
            return;

        if (entry.meaning.empty()) {
            load_.diagnostics.push_back(
                Diagnostic{Severity::warning,
                           "entry '" + entry.name + "' has no MEANING",
                           source,
                           entry.name_span,
                           "add a line 'MEANING ...' saying what the expression communicates",
                           {}});
        }
        if (name_key(file.stem().string()) != name_key(entry.name)) {
            load_.diagnostics.push_back(Diagnostic{
                Severity::warning,
                "entry '" + entry.name + "' is in a file named '" + file.filename().string() + "'",
                source,
                entry.name_span,
                "name the file " + entry.name + ".exp",
                {}});
        }
        for (const Claimed& claimed : names_and_symbols(read.document)) {
            auto& table = claimed.is_name ? names_ : symbols_;
            const std::string key = claimed.is_name ? name_key(claimed.text) : claimed.text;
            table.emplace(key,
                          Claim{entry.name, claimed.span == entry.name_span, source, claimed.span});
        }
        load_.lexicon.add(std::move(read.entry));
    }

    // An entry's PICTURE is where `mien lexicon render` writes: it must stay inside the
    // dictionary folder, as written and through any symbolic link. False (with the error at the
    // PICTURE line) when it does not.
    bool picture_inside(const fs::path& file, const EntryRead& read) {
        const std::string& picture = read.entry.picture;
        if (picture.empty())
            return true;
        Span span;
        for (const EntryField& field : read.document.fields) {
            if (field.key == EntryKey::picture)
                span = field.value_span;
        }
        const fs::path written(picture);
        const fs::path lexical = (fs::path(folder_) / written).lexically_normal();
        std::string problem;
        if (written.is_absolute()) {
            problem = "PICTURE '" + picture + "' is an absolute path";
        } else if (!is_within(lexical.string(), folder_)) {
            problem = "PICTURE '" + picture + "' leads out of the dictionary folder";
        } else {
            const ResolvedPath real = resolve_path((file.parent_path() / written).string());
            if (!real.ok()) {
                problem = "PICTURE '" + picture + "' cannot be followed: " + real.problem;
            } else if (!is_within(real.path, folder_)) {
                problem = "PICTURE '" + picture +
                          "' leads out of the dictionary folder through a symbolic link (to '" +
                          real.path + "')";
            }
        }
        if (problem.empty())
            return true;
        load_.refused_pictures.push_back(Diagnostic{
            Severity::error,
            problem,
            read.document.source,
            span,
            "a picture stays inside the dictionary folder (mien lexicon render writes it there): "
            "write a path relative to the entry file, such as pictures/" +
                read.entry.name + ".png, or leave PICTURE out for docs/images/lexicon/" +
                read.entry.name + ".png beside the folder",
            {}});
        load_.diagnostics.push_back(load_.refused_pictures.back());
        return false;
    }

    // The NAME value, each alias and each symbol with its location. Only called on entries
    // without errors, so every item is well formed.
    static std::vector<Claimed> names_and_symbols(const EntryDocument& document) {
        std::vector<Claimed> all;
        for (const EntryField& field : document.fields) {
            const bool is_name = field.key == EntryKey::name || field.key == EntryKey::alias;
            if (!is_name && field.key != EntryKey::symbol)
                continue;
            for (const Span item : field.items) {
                all.push_back({std::string(document.text_of(item)), is_name, item});
            }
        }
        return all;
    }

    LexiconLoad load_;
    std::string folder_;                    // the dictionary folder, resolved
    std::map<std::string, Claim> names_;    // by name_key()
    std::map<std::string, Claim> symbols_;  // exact
};

// A folder counts as a dictionary only if it holds entries: a build folder may well contain an
// unrelated `lexicon` folder (the one of the tests, for one).
bool holds_entries(const fs::path& path) {
    std::error_code error;
    if (!fs::is_directory(path, error))
        return false;
    fs::directory_iterator item(path, error);
    for (; !error && item != fs::directory_iterator(); item.increment(error)) {
        if (item->path().extension() == ".exp")
            return true;
    }
    return false;
}

}  // namespace

LexiconLoad load_lexicon_directory(const std::string& directory) {
    return DirectoryLoader().run(directory);
}

std::string default_lexicon_directory() {
    if (const char* configured = std::getenv("MIEN_LEXICON"); configured && *configured) {
        return configured;
    }
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (!error) {
        const fs::path dir = exe.parent_path();
        for (const fs::path& candidate :
             {dir / "lexicon", dir / ".." / "lexicon", dir / ".." / "share" / "mien" / "lexicon"}) {
            if (holds_entries(candidate))
                return candidate.lexically_normal().string();
        }
    }
    return MIEN_LEXICON_SOURCE_DIR;
}

}  // namespace mien

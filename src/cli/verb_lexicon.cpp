#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>

#include "cli/arguments.h"
#include "cli/head_stills.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/verb_list.h"
#include "cli/view_option.h"
#include "facs/action_unit.h"
#include "facs/facs_code.h"
#include "lexicon/entry_search.h"
#include "lexicon/lexicon.h"
#include "lexicon/lexicon_page.h"
#include "source/closest_names.h"
#include "source/path_policy.h"

#if MIEN_HAVE_GRAPHICS
#include "render/camera.h"
#include "render/image.h"

#include <glm/geometric.hpp>
#endif

namespace mien::cli {
namespace {

const VerbCommandLine& sub_command_line(std::string_view name) {
    static const VerbCommandLine list{VerbOptions{
        "lexicon list", "", option_names({"--lexicon", "--markdown", "--width"}, {}),
        "A table of every entry of the dictionary (one .exp file per entry): name, symbols,\n"
        "region, FACS code and meaning."}};
    static const VerbCommandLine show{VerbOptions{
        "lexicon show", "NAME", option_names({"--lexicon"}, {}),
        "Everything about one entry, found by name, alias or symbol, with the path of its\n"
        "picture."}};
    static const VerbCommandLine search{VerbOptions{
        "lexicon search", "TEXT", option_names({"--lexicon", "--width"}, {}),
        "Entries whose name, alias, symbol, meaning or tags contain TEXT; an action-unit number\n"
        "(12, AU12) lists the entries that use it."}};
    static const VerbCommandLine check{VerbOptions{
        "lexicon check", "[DIR]", option_names({"--lexicon", "--json"}, {}),
        "Validates every entry of DIR (default: the dictionary) and the whole (unique names,\n"
        "aliases and symbols); prints the diagnostics and a summary. Exit status 1 when there\n"
        "are errors."}};
    static const VerbCommandLine render{VerbOptions{
        "lexicon render", "[NAME...]",
        option_names({"--lexicon", "--out", "--size", "--view", "--face", "--landmarks",
                      "--save-landmarks", "--no-clobber"},
                     {}),
        "Renders the pictures of every entry (or of the NAMEs given): the entry's apex on mien's\n"
        "default head (or --face's), without a display. Each picture goes to the entry's PICTURE\n"
        "path, by default docs/images/lexicon/NAME.png beside the dictionary folder, with a\n"
        "three-quarter one beside it as NAME-3q.png. Progress goes to stderr."}};
    if (name == "list")
        return list;
    if (name == "show")
        return show;
    if (name == "search")
        return search;
    if (name == "check")
        return check;
    return render;
}

const std::vector<std::string>& sub_command_names() {
    static const std::vector<std::string> names{"list", "show", "search", "check", "render"};
    return names;
}

const std::string& usage() {
    static const std::string text = [] {
        std::string all =
            "Browses and checks the expression dictionary: one .exp file per entry, in the folder\n"
            "given by --lexicon DIR, else $MIEN_LEXICON, else the lexicon/ folder that comes with\n"
            "mien.\n\n";
        for (const std::string& name : sub_command_names())
            all += sub_command_line(name).help + "\n";
        return all;
    }();
    return text;
}

// Every sub-command's options, so that the sub-command can be found wherever it is written
// (`mien lexicon --lexicon DIR list`); the sub-command's own specs are checked after.
const std::vector<OptionSpec>& any_sub_command_specs() {
    static const std::vector<OptionSpec> specs = [] {
        std::vector<OptionSpec> all;
        for (const std::string& name : sub_command_names()) {
            for (const OptionSpec& spec : sub_command_line(name).specs) {
                if (std::none_of(all.begin(), all.end(),
                                 [&](const OptionSpec& s) { return s.name == spec.name; }))
                    all.push_back(spec);
            }
        }
        return all;
    }();
    return specs;
}

// Columns a terminal gives `text`: one per code point, two for the emoji blocks, which
// terminals draw double wide.
int display_width(std::string_view text) {
    int width = 0;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        std::size_t length = 1;
        char32_t code = c;
        if (c >= 0xF0 && i + 3 < text.size()) {
            length = 4;
            code = ((c & 0x07u) << 18) | ((static_cast<unsigned char>(text[i + 1]) & 0x3Fu) << 12) |
                   ((static_cast<unsigned char>(text[i + 2]) & 0x3Fu) << 6) |
                   (static_cast<unsigned char>(text[i + 3]) & 0x3Fu);
        } else if (c >= 0xE0) {
            length = 3;
        } else if (c >= 0xC0) {
            length = 2;
        }
        width += (code >= 0x1F300 && code <= 0x1FAFF) ? 2 : 1;
        i += length;
    }
    return width;
}

std::string pad(std::string_view text, int width) {
    std::string out(text);
    out.append(static_cast<std::size_t>(std::max(0, width - display_width(text))), ' ');
    return out;
}

// `text` cut to `width` columns with "..." at the end; unchanged when it fits or width <= 0.
std::string fit(std::string_view text, int width) {
    if (width <= 0 || display_width(text) <= width)
        return std::string(text);
    std::string out;
    const int room = std::max(0, width - 3);
    for (std::size_t i = 0; i < text.size();) {
        std::size_t length = 1;
        while (i + length < text.size() &&
               (static_cast<unsigned char>(text[i + length]) & 0xC0) == 0x80) {
            ++length;
        }
        if (display_width(out) + display_width(text.substr(i, length)) > room)
            break;
        out.append(text.substr(i, length));
        i += length;
    }
    while (!out.empty() && out.back() == ' ')
        out.pop_back();
    return out + "...";
}

// The width to fit the table to: --width, else $COLUMNS, else the terminal's; 0 for no limit
// (output to a pipe or file is never cut).
std::optional<int> table_width(const Arguments& args, std::ostream& err) {
    if (const auto value = args.value("--width")) {
        int width = 0;
        const auto [end, error] =
            std::from_chars(value->data(), value->data() + value->size(), width);
        if (error != std::errc{} || end != value->data() + value->size() || width < 0) {
            report_to(err, "lexicon")
                << "--width needs a number of columns, got '" << *value << "'\n";
            return std::nullopt;
        }
        return width;
    }
    if (const char* columns = std::getenv("COLUMNS")) {
        const int width = std::atoi(columns);
        if (width > 0)
            return width;
    }
    winsize size{};
    if (::isatty(STDOUT_FILENO) && ::ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col) {
        return static_cast<int>(size.ws_col);
    }
    return 0;
}

void print_table(const std::vector<const LexiconEntry*>& entries, int width, std::ostream& out) {
    int name_width = 4, symbols_width = 7, region_width = 6, facs_width = 4;
    for (const LexiconEntry* e : entries) {
        name_width = std::max(name_width, display_width(e->name));
        symbols_width = std::max(symbols_width, display_width(join_words(e->symbols)));
        region_width = std::max(region_width, display_width(region_name(e->effective_region())));
        facs_width = std::max(facs_width, display_width(entry_facs_code(*e)));
    }
    const int used = name_width + symbols_width + region_width + facs_width + 8;
    const int meaning_width = width > 0 ? std::max(12, width - used) : 0;
    auto row = [&](std::string_view name, std::string_view symbols, std::string_view region,
                   std::string_view facs, std::string_view meaning) {
        std::string line = pad(name, name_width) + "  " + pad(symbols, symbols_width) + "  " +
                           pad(region, region_width) + "  " + pad(facs, facs_width) + "  " +
                           fit(meaning, meaning_width);
        while (!line.empty() && line.back() == ' ')
            line.pop_back();
        // The columns before the meaning may already be wider than the terminal (a long name, a
        // long FACS code): the whole line is cut then, never wrapped.
        out << fit(line, width) << '\n';
    };
    row("name", "symbols", "region", "FACS", "meaning");
    for (const LexiconEntry* e : entries) {
        row(e->name, join_words(e->symbols), region_name(e->effective_region()),
            entry_facs_code(*e), e->meaning);
    }
}

namespace fs = std::filesystem;

// True when `path`, every symbolic link followed, lies inside `folder`.
[[maybe_unused]] bool inside_folder(const fs::path& path, const std::string& folder) {
    const ResolvedPath real = resolve_path(path.string());
    const ResolvedPath root = resolve_path(folder);
    return real.ok() && root.ok() && is_within(real.path, root.path);
}

// A path as the user would type it from the current folder.
std::string shown_path(const fs::path& path) {
    std::error_code error;
    const fs::path here = fs::current_path(error);
    if (error)
        return path.string();
    const fs::path relative = path.lexically_proximate(here);
    return relative.native().starts_with("../..") ? path.string() : relative.string();
}

const char* side_name(Side side) {
    switch (side) {
        case Side::both:
            return "both";
        case Side::left:
            return "left";
        case Side::right:
            return "right";
    }
    return "both";
}

void print_entry(const LexiconEntry& e, const std::string& folder, std::ostream& out) {
    auto line = [&](std::string_view label, std::string_view value) {
        if (!value.empty())
            out << pad(label, 10) << value << '\n';
    };
    line("name", e.name);
    line("aliases", join_words(e.aliases, ", "));
    line("symbols", join_words(e.symbols));
    line("meaning", e.meaning);
    line("region", std::string(region_name(e.effective_region())) +
                       (e.region ? "" : " (from its strongest action unit)"));
    line("tags", join_words(e.tags, ", "));
    line("FACS", entry_facs_code(e));
    line("duration", std::to_string(e.duration.count()) + " ms");
    line("onset", "apex reached at " + std::to_string(e.onset_percent) + "% (" +
                      std::to_string(e.onset_time().count()) + " ms)");
    line("offset", "apex left at " + std::to_string(e.offset_percent) + "% (" +
                       std::to_string(e.offset_time().count()) + " ms)");
    if (e.file)
        line("file", e.file->path());
    const fs::path picture = entry_picture_path(e, folder);
    std::error_code missing;
    line("picture", shown_path(picture) + (fs::exists(picture, missing)
                                               ? ""
                                               : " (not rendered yet: run 'mien lexicon render')"));
    if (e.aus.empty()) {
        out << "action units: none (the face at rest)\n";
        return;
    }
    out << "action units:\n";
    const IntensityScale scale;
    for (const AuActivation& a : e.aus) {
        const ActionUnit* au = find_au(a.au);
        std::string key = "AU" + std::to_string(a.au);
        if (a.side == Side::left)
            key += 'L';
        if (a.side == Side::right)
            key += 'R';
        char percent[16];
        std::snprintf(percent, sizeof percent, "%g%%", std::round(a.intensity * 10000.0) / 100.0);
        std::string text = "  " + pad(key, 7) + pad(au ? au->name : "?", 24) +
                           pad(side_name(a.side), 7) + pad(percent, 6);
        if (const auto letter = scale.letter_for(a.intensity))
            text += std::string(" ") + *letter;
        while (!text.empty() && text.back() == ' ')
            text.pop_back();
        out << text << '\n';
    }
}

// Loads the dictionary for list/show/search; nullopt (with the reason printed) when there is
// no readable folder. Entries with errors are left out, with a one-line warning.
std::optional<LexiconLoad> load(const std::string& directory, VerbContext& context) {
    LexiconLoad loaded = load_lexicon_directory(directory);
    if (loaded.files_read == 0 && has_errors(loaded.diagnostics)) {
        context.err << format_diagnostics(loaded.diagnostics, {context.colour, true});
        return std::nullopt;
    }
    const int errors = count_severity(loaded.diagnostics, Severity::error);
    if (errors > 0) {
        // The dictionary's, whichever sub-command loaded it.
        report_to(context.err, "lexicon")
            << errors << (errors == 1 ? " error" : " errors") << " in " << directory
            << "; entries with errors are left out (run 'mien "
            << "lexicon check' for details)\n";
    }
    return loaded;
}

std::string positional_text(const Arguments& args) {
    std::string text;
    for (std::size_t i = 1; i < args.positional.size(); ++i) {
        text += (text.empty() ? "" : " ") + args.positional[i];
    }
    return text;
}

int run_check(const Arguments& args, const std::string& directory, VerbContext& context) {
    if (args.positional.size() > 2) {
        context.report() << "one folder at most\n" << sub_command_line("check").help;
        return kExitUsage;
    }
    const std::string folder = args.positional.size() == 2 ? args.positional[1] : directory;
    const LexiconLoad loaded = load_lexicon_directory(folder);
    const int errors = count_severity(loaded.diagnostics, Severity::error);
    const int warnings = count_severity(loaded.diagnostics, Severity::warning);
    if (args.has("--json")) {
        context.out << diagnostics_to_json(loaded.diagnostics) << '\n';
    } else {
        context.err << format_diagnostics(loaded.diagnostics, {context.colour, true});
        context.out << loaded.files_read << (loaded.files_read == 1 ? " entry, " : " entries, ")
                    << errors << (errors == 1 ? " error, " : " errors, ") << warnings
                    << (warnings == 1 ? " warning" : " warnings") << '\n';
    }
    if (loaded.files_read == 0 && errors > 0)
        return kExitIo;  // no readable folder
    return errors > 0 ? kExitInputErrors : kExitOk;
}

#if MIEN_HAVE_GRAPHICS
// The head from the crown to just below the chin: at a dictionary's small picture size the face
// is what matters, and the neck below the chin would take a third of the picture.
// From the front only the face's own depth is framed: the back of the head, hidden behind it,
// would push the camera back and shrink the face.
Bounds portrait_bounds(const HeadStills& stills, ViewPreset view) {
    const FaceLandmarks& l = stills.landmarks();
    const float iod = glm::length(l[Landmark::eye_centre_left] - l[Landmark::eye_centre_right]);
    Bounds box = stills.rest_bounds();
    box.min.y = std::max(box.min.y, l[Landmark::chin].y - 0.45f * iod);
    if (view == ViewPreset::front)
        box.min.z = std::max(box.min.z, l[Landmark::eye_centre_left].z - 0.5f * iod);
    return box;
}
#endif

// `lexicon render`: one picture per entry (or per NAME given), each the entry's apex AuFrame on
// the default head, the same frame `mien pose NAME` shows.
int run_render(const Arguments& args, const std::string& directory, VerbContext& context) {
    int picture_width = 200, picture_height = 200;
    if (const auto size = args.value("--size");
        size && !parse_size(*size, 16, 8192, picture_width, picture_height)) {
        context.report() << "--size wants WIDTHxHEIGHT in pixels, 16 to 8192 "
                            "(such as 200x200), not '"
                         << *size << "'\n";
        return kExitUsage;
    }
#if !MIEN_HAVE_GRAPHICS
    context.report() << "this mien was built without graphics "
                        "(MIEN_BUILD_RENDERER=OFF), so it cannot render; configure with "
                        "-DMIEN_BUILD_RENDERER=ON\n";
    (void)directory;
    return kExitUnavailable;
#else
    // Without --view, each entry from the front (NAME.png) and from three-quarters (NAME-3q.png):
    // some expressions read only from one of them.
    ViewPreset view = ViewPreset::front;
    if (!read_view_option(args, context, view))
        return kExitUsage;
    std::vector<ViewPreset> views{view};
    if (!args.has("--view"))
        views.push_back(ViewPreset::three_quarter_left);
    const auto loaded = load(directory, context);
    if (!loaded)
        return kExitIo;
    if (!loaded->refused_pictures.empty()) {
        // The path policy: a picture is written inside the dictionary folder or not at all.
        context.err << format_diagnostics(loaded->refused_pictures, {context.colour, true});
        context.report() << "refused: an entry's PICTURE leads out of the "
                            "dictionary folder; nothing was written\n";
        return kExitInputErrors;
    }
    const Lexicon& lexicon = loaded->lexicon;

    std::vector<const LexiconEntry*> entries;
    if (args.positional.size() <= 1) {
        entries = entries_by_name(lexicon);
    }
    for (std::size_t i = 1; i < args.positional.size(); ++i) {
        const LexiconEntry* entry = lexicon.find(args.positional[i]);
        if (!entry) {
            context.report() << "no entry '" << args.positional[i] << "' in " << directory;
            const std::string suggestion =
                did_you_mean(closest_names(args.positional[i], lexicon.names()));
            if (!suggestion.empty())
                context.err << "; " << suggestion;
            context.err << '\n';
            return kExitInputErrors;
        }
        entries.push_back(entry);
    }
    const std::optional<std::string> out_folder = args.value("--out");

    int code = kExitOk;
    if (args.has("--face") && !out_folder) {
        // The pictures in docs/ are the default head's; another head's go where asked.
        context.report() << "with --face, say where the pictures go (--out DIR)\n";
        return kExitUsage;
    }
    auto stills = HeadStills::create(args, context, code);
    if (!stills)
        return code;
    StillOptions options;
    options.width = picture_width;
    options.height = picture_height;

    std::uintmax_t bytes = 0;
    std::size_t written = 0;
    const int width = static_cast<int>(std::to_string(entries.size()).size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const LexiconEntry& e = *entries[i];
        const fs::path front = out_folder ? fs::path(*out_folder) / (e.name + ".png")
                                          : entry_picture_path(e, directory);
        for (const ViewPreset shown : views) {
            const fs::path path = shown == view ? front : three_quarter_picture_path(front);
            options.view = shown;
            const Camera camera = frame_view(portrait_bounds(*stills, shown), shown,
                                             float(options.width) / float(options.height), 0.04f);
            char counter[32];
            std::snprintf(counter, sizeof counter, "[%*zu/%zu] ", width, i + 1, entries.size());
            context.err << counter << e.name << " -> " << shown_path(path) << '\n' << std::flush;
            if (!out_folder && !e.picture.empty() && !inside_folder(path, directory)) {
                // Checked when the dictionary was read; a link made since must not move it out.
                context.report() << "refused: the picture of '" << e.name
                                 << "' would be written outside the dictionary folder ("
                                 << shown_path(path) << ")\n";
                return kExitInputErrors;
            }
            std::error_code error;
            fs::create_directories(path.parent_path(), error);
            const Image image = stills->render(frame_from_activations(e.aus), options, camera);
            if (image.empty()) {
                context.report() << "the OpenGL driver cannot make a " << options.width << "x"
                                 << options.height << " picture; try a smaller --size\n";
                return kExitUnavailable;
            }
            std::string write_error;
            if (!write_png(image, path.string(), write_error, read_output_options(args))) {
                context.report() << write_error << '\n';
                return kExitIo;
            }
            // file_size gives (uintmax_t)-1 on an error: a picture that cannot be sized adds 0.
            const std::uintmax_t size = fs::file_size(path, error);
            bytes += error ? 0 : size;
            ++written;
        }
    }
    std::string view_names;
    for (const ViewPreset shown : views)
        view_names += (view_names.empty() ? "" : " and ") + std::string(view_preset_name(shown));
    context.out << "wrote " << written << (written == 1 ? " picture" : " pictures") << " ("
                << options.width << "x" << options.height << ", " << view_names << ", "
                << (bytes + 512) / 1024 << " KiB)\n";
    return kExitOk;
#endif
}

int run_lexicon(VerbContext& context) {
    std::string error;
    auto args = parse_arguments(context.args, any_sub_command_specs(), error);
    if (!args) {
        context.report() << error << '\n';
        return kExitUsage;
    }
    const std::vector<std::string>& commands = sub_command_names();
    if (args->positional.empty()) {
        context.err << usage();
        return kExitUsage;
    }
    const std::string command = args->positional[0];
    if (std::find(commands.begin(), commands.end(), command) == commands.end()) {
        context.report() << "unknown sub-command '" << command << "'";
        const std::string suggestion = did_you_mean(closest_names(command, commands));
        if (!suggestion.empty())
            context.err << "; " << suggestion;
        context.err << "\n" << usage();
        return kExitUsage;
    }
    context.verb = "lexicon " + command;  // the sub-command's messages say which it is
    // Again with the sub-command's own options: another one's is refused by name.
    args = parse_arguments(context.args, sub_command_line(command).specs, error);
    if (!args) {
        context.report() << error << '\n' << sub_command_line(command).help;
        return kExitUsage;
    }
    const std::string directory = args->value("--lexicon").value_or(default_lexicon_directory());
    if (command == "check")
        return run_check(*args, directory, context);
    if (command == "render")
        return run_render(*args, directory, context);

    const std::string query = positional_text(*args);
    if (command == "list" && !query.empty()) {
        context.report() << "unexpected argument '" << args->positional[1] << "'\n";
        return kExitUsage;
    }
    if (command != "list" && query.empty()) {
        context.report() << "missing " << (command == "show" ? "NAME" : "TEXT") << '\n'
                         << sub_command_line(command).help;
        return kExitUsage;
    }
    const auto width = table_width(*args, context.err);
    if (!width)
        return kExitUsage;
    const auto loaded = load(directory, context);
    if (!loaded)
        return kExitIo;
    const Lexicon& lexicon = loaded->lexicon;

    if (command == "list") {
        if (args->has("--markdown")) {
            write_lexicon_page(lexicon, directory, context.out);
        } else {
            print_table(entries_by_name(lexicon), *width, context.out);
        }
        return kExitOk;
    }
    if (command == "show") {
        const LexiconEntry* entry = lexicon.find(query);
        if (!entry) {
            context.report() << "no entry '" << query << "' in " << directory;
            const std::string suggestion = did_you_mean(closest_names(query, lexicon.names()));
            if (!suggestion.empty())
                context.err << "; " << suggestion;
            context.err << '\n';
            return kExitInputErrors;
        }
        print_entry(*entry, directory, context.out);
        return kExitOk;
    }
    std::vector<const LexiconEntry*> found;
    for (const LexiconEntry* e : entries_by_name(lexicon)) {
        if (entry_matches(*e, query))
            found.push_back(e);
    }
    if (found.empty()) {
        context.out << "no entry matches '" << query << "'\n";
        return kExitOk;
    }
    print_table(found, *width, context.out);
    return kExitOk;
}

}  // namespace

const Verb& lexicon_verb() {
    static const VerbOptions* const sub_commands[] = {
        &sub_command_line("list").options, &sub_command_line("show").options,
        &sub_command_line("search").options, &sub_command_line("check").options,
        &sub_command_line("render").options};
    static const Verb verb{"lexicon", "browse and check the expression dictionary",
                           usage(),   run_lexicon,
                           nullptr,   sub_commands};
    return verb;
}

}  // namespace mien::cli

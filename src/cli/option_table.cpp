#include "cli/option_table.h"

#include <algorithm>
#include <sstream>

namespace mien::cli {
namespace {

using G = OptionGroup;

constexpr std::string_view kLexiconFolder =
    "the dictionary's folder (default: $MIEN_LEXICON, else the lexicon/ folder that comes with "
    "mien)";

// The table. Shared rows first, by group; then each verb's own, by verb.
constexpr Option kOptions[] = {
    // How a script becomes a performance: every verb that makes one takes all of these.
    {"", "--lexicon", "", "DIR", "the dictionary (default: the script's @lexicon, else mien's own)",
     G::performance},
    {"", "--rules", "", "FILE", "the blend rules (default: lexicon/rules/blend.rules)",
     G::performance},
    {"", "--idle", "", "on|off",
     "idle life (blinks, head and gaze drift); wins over the script's @idle", G::performance},
    {"", "--seed", "", "N", "seed of idle life (default 1): the same seed gives the same blinks",
     G::performance},
    {"", "--rate", "", "WPM", "speaking rate in words per minute; wins over the script's @rate",
     G::performance},
    {"", "--no-speech", "", "",
     "time the script with the rate model instead of speaking it with espeak-ng (no voice, no "
     "visemes then); without espeak-ng's data it is always so",
     G::performance},
    {"", "--lips", "", "speech|bml",
     "what moves the mouth: the speech's visemes (default), or the viseme lists of a BML "
     "file's lips elements (NVBG, SmartBody), which are otherwise left out with a warning",
     G::performance},
    {"", "--allow-path", "", "DIR",
     "let the script read under DIR too (repeatable; by default only under its own folder, its "
     "dictionary and mien's data)",
     G::performance, true},
    {"", "--face-id", "", "N",
     "a captured AU table (OpenFace, py-feat): the face_id to play (default: the first in the "
     "file)",
     G::performance},
    {"", "--min-confidence", "", "C",
     "a captured AU table: leave out rows whose confidence is below C, 0 to 1 (default 0.5; rows "
     "with success 0 always)",
     G::performance},
    {"", "--smooth", "", "MS",
     "a captured AU table or ARKit take: a moving average MS milliseconds wide over every AU "
     "(default 0, off)",
     G::performance},
    {"", "--capture-fps", "", "N",
     "a captured AU table without a timestamp column: its frames per second (default 30); a "
     "Live Link Face take: the rate of its timecodes (default: found from them)",
     G::performance},

    // How a face is drawn.
    {"", "--view", "", "VIEW",
     "front (default), 3q (= 3q-left), 3q-left, 3q-right, profile (= profile-left), "
     "profile-left, profile-right; named after the side of the face the camera sees",
     G::view},
    {"", "--no-wrinkles", "", "", "draw the skin smooth, without the AUs' wrinkles", G::view},
    {"pose", "--gaze", "", "WHERE",
     "camera (default): the eyes look at the camera, as in a portrait (unless the expression "
     "turns them); ahead: they look where the head faces"},

    // Which face.
    {"", "--face", "", "FILE",
     "a face model read with Assimp (.ase .obj .gltf .glb .fbx .dae .ply ...) instead of mien's "
     "default head; the AU rig is carried to it by landmarks: its sidecar (head.obj: "
     "head.landmarks beside it), --landmarks or the landmark fit",
     G::face},
    {"", "--landmarks", "", "FILE",
     "its landmarks (name x y z per line, docs/face.md) instead of the sidecar or the fit",
     G::face},
    {"", "--save-landmarks", "", "FILE", "write the landmarks used, in the sidecar format",
     G::face},
    {"", "--shapes", "", "DIR",
     "the face's own sculpted shapes, for a neutral OBJ given with --face: DIR/*.delta or "
     "*.target (vertex_index dx dy dz, the OBJ's units); a glTF face's morph targets are used "
     "without it. The face then moves by its own shapes for the AUs the mapping covers and by "
     "the carried rig for the rest",
     G::face},
    {"", "--mapping", "", "FILE",
     "the AU → shape mapping that drives the face's own shapes (docs/face.md, \"Faces with "
     "their own shapes\"); default: the preset (assets/mappings/: arkit, makehuman) whose names "
     "the shapes have",
     G::face},

    // What happens to the files written.
    {"", "--no-clobber", "", "",
     "refuse to replace an existing output file (batch work: a second run never overwrites the "
     "first one's results)",
     G::output},

    // check
    {"check", "--json", "", "", "print the diagnostics of all files as one JSON array on stdout"},
    {"check", "--werror", "", "", "treat warnings as errors"},
    {"check", "--dump-ast", "", "", "print each script's syntax tree and checked form on stdout"},

    // suggest
    {"suggest", "--apply", "", "", "write the script with the suggestions inserted (to -o NEW)"},
    {"suggest", "--output", "-o", "NEW",
     "the new script --apply writes ('-' for standard output); never SCRIPT itself"},

    // tracks
    {"tracks", "--fps", "", "N",
     "frames per second of --csv, --arkit, --arkit-json and --plot, up to 1000 (default 60)"},
    {"tracks", "--csv", "", "FILE",
     "one row per frame, OpenFace-compatible columns (docs/csv-columns.md); '-' writes to "
     "standard output"},
    {"tracks", "--plot", "", "FILE",
     "an SVG picture: expression bars, words, one curve per active AU"},
    {"tracks", "--arkit", "", "FILE",
     "one row per frame in Live Link Face's CSV layout: the 52 ARKit weights through "
     "assets/mappings/arkit.txt, head and eye rotations (docs/arkit.md); '-' writes to standard "
     "output"},
    {"tracks", "--arkit-json", "", "FILE", "the same frames as --arkit, as JSON (docs/arkit.md)"},
    {"tracks", "--words", "", "", "with the summary, also list every word with its times"},
    {"tracks", "--blinks", "", "", "with the summary, also list every blink"},

    // convert
    {"convert", "--output", "-o", "OUT", "the .anim to write ('-' for standard output)", G::verb,
     false, true},

    // export
    {"export", "--output", "-o", "OUT", "the GLB to write (default: the script's name with .glb)"},
    {"export", "--fps", "", "N", "keys per second of the animation, 1 to 240 (default 30)"},
    {"export", "--tolerance", "", "W",
     "leave out the keys that linear interpolation between the others gives back within W (a "
     "weight, 0 to 0.1; such as 0.001): keys where the face changes, not at every frame"},
    {"export", "--no-audio", "", "", "write no WAVE file"},

    // speak
    {"speak", "--output", "-o", "FILE", "the WAVE file to write (default speech.wav)"},
    {"speak", "--voices", "", "", "list the installed voices and exit"},

    // lexicon list, show, search, check, render
    {"lexicon list", "--lexicon", "", "DIR", kLexiconFolder},
    {"lexicon list", "--markdown", "", "",
     "print the dictionary's picture gallery instead (docs/lexicon.md is made with it)"},
    {"lexicon list", "--width", "", "N",
     "cut the table to N columns (default: the terminal's width; 0: no limit)"},
    {"lexicon show", "--lexicon", "", "DIR", kLexiconFolder},
    {"lexicon search", "--lexicon", "", "DIR", kLexiconFolder},
    {"lexicon search", "--width", "", "N",
     "cut the table to N columns (default: the terminal's width; 0: no limit)"},
    {"lexicon check", "--lexicon", "", "DIR", kLexiconFolder},
    {"lexicon check", "--json", "", "", "print the diagnostics as JSON instead"},
    {"lexicon render", "--lexicon", "", "DIR", kLexiconFolder},
    {"lexicon render", "--out", "", "DIR",
     "write every picture to DIR instead of each entry's PICTURE path (needed with --face, so "
     "that the dictionary's own pictures stay mien's head's)"},
    {"lexicon render", "--size", "", "WxH", "the size of each picture (default 200x200)"},
    {"lexicon render", "--view", "", "VIEW",
     "render only that view, as NAME.png (front, 3q-left, 3q-right, profile-left, "
     "profile-right); default: the front as NAME.png and the subject's left three-quarter as "
     "NAME-3q.png"},

    // rig fit, rig check
    {"rig fit", "--shapes", "", "DIR",
     "target: a head's own sculpted shapes (DIR/*.delta or *.target, vertex_index dx dy dz), "
     "through --mapping"},
    {"rig fit", "--mapping", "", "FILE",
     "with --shapes: the AU-shape mapping (assets/mappings/arkit.txt, makehuman.txt)"},
    {"rig fit", "--shapes-face", "", "FILE",
     "with --shapes: the head the shapes belong to (default: --face); another head's fields "
     "are carried to the fitted one through the landmark-normalised face frame"},
    {"rig fit", "--markers", "", "FILE",
     "target: marker positions at rest and with one AU (docs/rigging.md)"},
    {"rig fit", "--target-rig", "", "FILE", "target: another rig's field on the same head"},
    {"rig fit", "--face", "", "FILE",
     "the head whose rig is fitted (default: mien's default head)"},
    {"rig fit", "--landmarks", "", "FILE", "its landmarks (docs/face.md)"},
    {"rig fit", "--save-landmarks", "", "FILE", "write the landmarks used, in the sidecar format"},
    {"rig fit", "--rig", "", "FILE", "the rig to start from (default: mien's default rig)"},
    {"rig fit", "--aus", "", "LIST", "only these AUs (12,6,4); default: every AU the target has"},
    {"rig fit", "--output", "-o", "FILE",
     "the fitted rig: the start's text with the fitted AUs' numbers"},
    {"rig fit", "--report", "", "FILE",
     "a Markdown table per AU (residual, cosine, magnitude, iterations)"},
    {"rig fit", "--pictures", "", "DIR",
     "a picture per AU, target beside fit (default: the report's folder/fit-images with "
     "--report; 'none' for no pictures)"},
    {"rig fit", "--no-gradient", "", "", "fit psi's angles only, keeping their gradient"},
    {"rig fit", "--robust", "", "K",
     "the Cauchy loss's scale in multiples of the target's rms motion (default 1; 0: plain "
     "least squares)"},
    {"rig check", "--json", "", "",
     "print the diagnostics as one JSON array on stdout, for an editor"},

    // play
    {"play", "--size", "", "WxH", "window size (default 1280x720)"},
    {"play", "--screenshot", "", "FILE", "render the window at --at, save it as PNG and exit"},
    {"play", "--at", "", "TIME", "the time of the screenshot: 2.5, 2.5s or 2500ms (default 0)"},
    {"play", "--after-change", "", "",
     "with --screenshot: wait until SCRIPT's text changes on disk, then take it of the changed "
     "script"},
    {"play", "--frames", "", "N", "play N frames, print frame-time statistics and exit"},
    {"play", "--rig", "", "FILE",
     "the rig file the face deforms by, open in the Rig tab to edit (saved there, reloaded when "
     "it changes on disk)"},
    {"play", "--stats", "", "",
     "print, for each reload after SCRIPT changed on disk, the time from the file written to "
     "the face showing it"},

    // render
    {"render", "--output", "-o", "OUT",
     ".mp4, .mov, .mkv (H.264 + AAC) or .webm (VP9 + Opus), or a pattern such as "
     "frames/%05d.png for one PNG per frame (numbered from 0); default: the script's name with "
     ".mp4"},
    {"render", "--fps", "", "N", "frames per second, 1 to 240 (default 30)"},
    {"render", "--size", "", "WxH", "frame size in pixels, even numbers (default 1280x720)"},
    {"render", "--from", "", "T",
     "where the part to render starts: 2.5, 2.5s, 2500ms or 1:02.5 (default: the start)"},
    {"render", "--to", "", "T", "where the part to render ends (default: the end)"},
    {"render", "--samples", "", "N",
     "MSAA samples per pixel (default 1; 4 smooths edges at half the speed)"},
    {"render", "--preset", "", "P",
     "libx264 preset, ultrafast .. veryslow (default ultrafast; veryfast makes files about 4x "
     "smaller, 10 % slower)"},
    {"render", "--quality", "", "CRF", "constant rate factor, 0 (lossless) to 51 (default 20)"},
    {"render", "--best", "", "", "the soft shadows of stills (slower; default: the player's)"},
    {"render", "--no-audio", "", "", "leave the sound track out"},
    {"render", "--stats", "", "", "print the median time per frame of each stage"},

    // pose
    {"pose", "--output", "-o", "FILE", "the PNG to write (default pose.png)"},
    {"pose", "--size", "", "WxH", "picture size in pixels (default 800x800)"},
    {"pose", "--samples", "", "N", "MSAA samples per pixel (default 4)"},
    {"pose", "--supersample", "", "N", "draw N times larger and filter down, 1-4 (default 2)"},

    // batch
    {"batch", "--shard", "", "K/N",
     "render only part K of N (1 <= K <= N): the rows numbered K, K+N, K+2N ... (GNU parallel: "
     "--shard {}/4 ::: 1 2 3 4; a Slurm array --array=1-4: --shard "
     "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)"},
    {"batch", "--out", "", "DIR",
     "where the manifest's relative outputs go (default: the manifest's folder)"},
    {"batch", "--list", "", "",
     "render nothing: print each row of the shard (number, 'complete' or 'to render', output)"},
    {"batch", "--samples", "", "N", "MSAA samples per pixel of a still (default 4)"},
    {"batch", "--supersample", "", "N",
     "a still drawn N times larger and filtered down, 1-4 (default 1; 2 draws as `mien pose` "
     "does, at a quarter of the speed)"},

    // aus
    {"aus", "--gallery", "", "DIR",
     "renders every action unit at full intensity on mien's default head, each as a close-up of "
     "the part of the face it moves, and the same close-ups at rest: DIR/auN.png and "
     "DIR/neutral-FRAMING-VIEW.png (docs/images/au/ is made with it). Progress goes to stderr"},
    {"aus", "--size", "", "WxH", "with --gallery: the size of each picture (default 180x180)"},
    {"aus", "--markdown", "", "",
     "prints the action-unit gallery page (docs/au-gallery.md is made with it), linking the "
     "pictures as images/au/NAME.png"},
};

constexpr int kHelpWidth = 79;    // columns of the help text
constexpr int kLabelColumn = 22;  // where an option's help starts

// "-o, --output FILE", "--allow-path DIR".
std::string label_of(const Option& option) {
    std::string label;
    if (!option.alias.empty())
        label += std::string(option.alias) + ", ";
    label += option.name;
    if (!option.value.empty())
        label += " " + std::string(option.value);
    return label;
}

// `text` wrapped at kHelpWidth, the first line starting at column `first`, the others at
// `indent`; each line ends in a newline.
std::string wrap(std::string_view text, int first, int indent, int width = kHelpWidth) {
    std::string out;
    int column = first;
    bool line_empty = true;
    std::istringstream words{std::string(text)};
    std::string word;
    while (words >> word) {
        const int needed = static_cast<int>(word.size()) + (line_empty ? 0 : 1);
        if (!line_empty && column + needed > width) {
            out += "\n" + std::string(indent, ' ');
            column = indent;
            line_empty = true;
        }
        if (!line_empty) {
            out += ' ';
            ++column;
        }
        out += word;
        column += static_cast<int>(word.size());
        line_empty = false;
    }
    return out + "\n";
}

std::string_view group_heading(OptionGroup group) {
    switch (group) {
        case G::verb:
            return "options";
        case G::performance:
            return "performance options (the same in every verb that makes a performance)";
        case G::view:
            return "view options";
        case G::face:
            return "face options";
        case G::output:
            return "output options";
    }
    return "options";
}

std::string_view group_title(OptionGroup group) {
    switch (group) {
        case G::verb:
            return "Options";
        case G::performance:
            return "Performance options";
        case G::view:
            return "View options";
        case G::face:
            return "Face options";
        case G::output:
            return "Output options";
    }
    return "Options";
}

constexpr OptionGroup kGroups[] = {G::verb, G::performance, G::view, G::face, G::output};

// The options a verb takes, each with its row (unknown names are a programming error and left
// out, so that a typo cannot reach a user as a broken spec; OptionTable tests check there are
// none).
std::vector<const Option*> rows_of(const VerbOptions& verb) {
    std::vector<const Option*> rows;
    for (std::string_view name : verb.options) {
        if (const Option* option = find_option(verb.verb, name))
            rows.push_back(option);
    }
    return rows;
}

// "[--fps N]", "-o FILE", "[--allow-path DIR]...".
std::string synopsis_item(const Option& option) {
    std::string item(option.alias.empty() ? option.name : option.alias);
    if (!option.value.empty())
        item += " " + std::string(option.value);
    if (!option.required)
        item = "[" + item + "]";
    if (option.repeatable)
        item += "...";
    return item;
}

// "mien render SCRIPT [-o FILE] [--fps N] ..." wrapped with the options under the operands.
std::string usage_lines(const VerbOptions& verb, std::string_view lead, std::string_view more) {
    std::vector<UsageForm> forms = verb.forms;
    if (forms.empty())
        forms.push_back({verb.operands, verb.options});
    std::string out;
    for (std::size_t f = 0; f < forms.size(); ++f) {
        const std::string start =
            std::string(f == 0 ? lead : more) + "mien " + std::string(verb.verb);
        std::string words(forms[f].operands);
        // Required options first, as a reader needs them to call the verb at all.
        for (bool required : {true, false}) {
            for (std::string_view name : forms[f].options) {
                const Option* option = find_option(verb.verb, name);
                if (option && option->required == required)
                    words += (words.empty() ? "" : " ") + synopsis_item(*option);
            }
        }
        const int indent = static_cast<int>(start.size()) + 1;
        // Break only between items: a bracketed item never splits.
        std::string line = start;
        std::size_t at = 0;
        while (at < words.size()) {
            std::size_t end = at;
            int depth = 0;
            while (end < words.size() && (words[end] != ' ' || depth > 0)) {
                depth += words[end] == '[' ? 1 : words[end] == ']' ? -1 : 0;
                ++end;
            }
            const std::string item = words.substr(at, end - at);
            if (line.size() + 1 + item.size() > static_cast<std::size_t>(kHelpWidth) &&
                line.size() > static_cast<std::size_t>(indent)) {
                out += line + "\n";
                line = std::string(indent - 1, ' ');
            }
            line += " " + item;
            at = end + 1;
        }
        out += line + "\n";
    }
    return out;
}

// "a, b and c".
std::string and_list(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i)
        out += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
    return out;
}

// "`--lexicon`, `--allow-path`".
std::string code_list(const std::vector<std::string_view>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i)
        out += (i == 0 ? "`" : ", `") + std::string(names[i]) + "`";
    return out;
}

// A Markdown table cell: '|' would end it.
std::string cell(std::string_view text) {
    std::string out;
    for (char c : text)
        out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

std::string markdown_rows(const std::vector<const Option*>& rows) {
    std::string out = "| option | what it does |\n|---|---|\n";
    for (const Option* option : rows)
        out += "| `" + cell(label_of(*option)) + "` | " + cell(option->help) + " |\n";
    return out;
}

}  // namespace

std::span<const Option> option_table() {
    return kOptions;
}

std::vector<std::string_view> option_names(std::initializer_list<std::string_view> own,
                                           std::initializer_list<OptionGroup> groups) {
    std::vector<std::string_view> names(own);
    for (OptionGroup group : groups) {
        for (std::string_view name : options_of(group))
            names.push_back(name);
    }
    return names;
}

std::vector<std::string_view> options_of(OptionGroup group) {
    std::vector<std::string_view> names;
    for (const Option& option : kOptions) {
        if (option.verb.empty() && option.group == group)
            names.push_back(option.name);
    }
    return names;
}

const Option* find_option(std::string_view verb, std::string_view name) {
    const Option* shared = nullptr;
    for (const Option& option : kOptions) {
        if (option.name != name)
            continue;
        if (option.verb == verb)
            return &option;
        if (option.verb.empty())
            shared = &option;
    }
    return shared;
}

std::vector<OptionSpec> option_specs(const VerbOptions& verb) {
    std::vector<OptionSpec> specs;
    for (const Option* option : rows_of(verb))
        specs.push_back({option->name, !option->value.empty(), option->alias});
    return specs;
}

std::string verb_help(const VerbOptions& verb) {
    std::string out = usage_lines(verb, "usage: ", "       ") + "\n";
    if (!verb.description.empty())
        out += std::string(verb.description) + "\n";
    const std::vector<const Option*> rows = rows_of(verb);
    for (OptionGroup group : kGroups) {
        std::string section;
        for (const Option* option : rows) {
            if (option->group != group)
                continue;
            std::string line = "  " + label_of(*option);
            if (static_cast<int>(line.size()) + 2 > kLabelColumn)
                line += "  ";
            else
                line.resize(kLabelColumn, ' ');
            section += line + wrap(option->help, static_cast<int>(line.size()), kLabelColumn);
        }
        if (!section.empty())
            out += std::string(group_heading(group)) + ":\n" + section + "\n";
    }
    if (!verb.notes.empty())
        out += std::string(verb.notes);
    return out;
}

std::string options_markdown(std::span<const VerbOptions* const> verbs) {
    std::string out;
    for (OptionGroup group : kGroups) {
        if (group == G::verb)
            continue;
        std::vector<const Option*> rows;
        for (const Option& option : kOptions) {
            if (option.verb.empty() && option.group == group)
                rows.push_back(&option);
        }
        // Who takes the group: whole, or which of its options.
        std::vector<std::string> whole, part;
        for (const VerbOptions* verb : verbs) {
            std::vector<std::string_view> taken;
            for (const Option* option : rows_of(*verb)) {
                if (option->verb.empty() && option->group == group)
                    taken.push_back(option->name);
            }
            if (taken.size() == rows.size())
                whole.push_back("`" + std::string(verb->verb) + "`");
            else if (!taken.empty())
                part.push_back("`" + std::string(verb->verb) + "` (" + code_list(taken) + ")");
        }
        out += "### " + std::string(group_title(group)) + "\n\n";
        if (!whole.empty() || !part.empty()) {
            out +=
                "Taken by " + (whole.empty() ? "" : and_list(whole) + (part.empty() ? "" : "; "));
            out += (part.empty() ? "" : "in part by " + and_list(part)) + ".\n\n";
        }
        out += markdown_rows(rows) + "\n";
    }
    for (const VerbOptions* verb : verbs) {
        out += "### `mien " + std::string(verb->verb) + "`\n\n```\n" + usage_lines(*verb, "", "") +
               "```\n\n";
        std::vector<const Option*> own;
        std::vector<std::string_view> shared;
        for (const Option* option : rows_of(*verb)) {
            if (option->verb.empty())
                shared.push_back(option->name);
            else
                own.push_back(option);
        }
        if (!own.empty())
            out += markdown_rows(own) + "\n";
        if (!shared.empty())
            out += "Shared options (above): " + code_list(shared) + ".\n\n";
    }
    return out;
}

}  // namespace mien::cli

#include "script/check_directives.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <map>

#include "lexicon/lexicon.h"
#include "source/closest_names.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

constexpr int kMinRate = 80;   // espeak-ng's slowest rate, in words per minute
constexpr int kMaxRate = 450;  // espeak-ng's fastest
constexpr int kMaxPitch = 99;

std::string lower(std::string_view text) {
    std::string out(text);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool parse_int(std::string_view text, int& value) {
    if (text.empty() || text.size() > 9)
        return false;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size();
}

// The folder relative paths of `script` resolve against ("" when it has none).
std::string script_folder(const Script& script, const DirectiveCheckOptions& options) {
    if (!options.base_directory.empty())
        return options.base_directory;
    return fs::path(script.file ? script.file->path() : std::string()).parent_path().string();
}

// Reads one directive's arguments into the settings, reporting what is wrong with them.
class DirectiveChecker {
  public:
    DirectiveChecker(const Script& script, const DirectiveCheckOptions& options,
                     std::vector<Diagnostic>& diagnostics)
        : script_(script), options_(options), diagnostics_(diagnostics) {
        if (options_.check_files)
            policy_ = script_path_policy(script_, options_);
    }

    ScriptSettings run() {
        for (const Directive& d : script_.directives)
            check(d);
        // A recording cannot time the words by itself (mien does no alignment of its own).
        if (settings_.audio && !first_seen_.contains("timing")) {
            error(settings_.audio->span,
                  "@audio needs @timing: mien times a recording by its word alignment",
                  "align the recording with the script's text (for example with Montreal Forced "
                  "Aligner) and add @timing take.TextGrid");
        }
        return std::move(settings_);
    }

  private:
    void error(Span span, std::string message, std::string hint,
               std::vector<RelatedLocation> related = {}) {
        diagnostics_.push_back(Diagnostic{Severity::error, std::move(message), script_.file, span,
                                          std::move(hint), std::move(related)});
    }

    void check(const Directive& d) {
        const std::string name(d.name);
        static const std::map<std::string, void (DirectiveChecker::*)(const Directive&)> handlers =
            {
                {"voice", &DirectiveChecker::voice},     {"rate", &DirectiveChecker::rate},
                {"lexicon", &DirectiveChecker::lexicon}, {"face", &DirectiveChecker::face},
                {"audio", &DirectiveChecker::audio},     {"timing", &DirectiveChecker::timing},
                {"idle", &DirectiveChecker::idle},
            };
        const auto handler = handlers.find(name);
        if (handler == handlers.end()) {
            std::vector<std::string> with_at;
            for (const std::string& known : directive_names())
                with_at.push_back("@" + known);
            std::string hint = did_you_mean(closest_names("@" + name, with_at));
            hint += hint.empty() ? "" : " ";
            hint +=
                "the directives are @voice, @rate, @lexicon, @face, @audio, @timing and @idle; "
                "to begin a line of text with '@', write \\@";
            error({d.name_span.begin - 1, d.name_span.end}, "unknown directive '@" + name + "'",
                  hint);
            return;
        }
        const auto first = first_seen_.find(name);
        if (first != first_seen_.end()) {
            error(d.span, "@" + name + " is given twice",
                  "a directive configures the whole script; keep one @" + name,
                  {{script_.file, first->second, "first given here"}});
            return;
        }
        first_seen_[name] = d.span;
        (this->*handler->second)(d);
    }

    // Reports a wrong number of arguments; true when the count is within [min, max].
    bool count(const Directive& d, std::size_t min, std::size_t max, std::string_view usage) {
        const std::size_t n = d.arguments.size();
        if (n < min) {
            error(d.span,
                  "@" + std::string(d.name) + " needs " +
                      (min == 1 ? std::string("an argument") : std::to_string(min) + " arguments"),
                  "write " + std::string(usage));
            return false;
        }
        if (n > max) {
            const Span extra{d.arguments[max].span.begin, d.arguments.back().span.end};
            error(extra,
                  "@" + std::string(d.name) + " takes " +
                      (max == 1 ? std::string("one argument")
                                : "at most " + std::to_string(max) + " arguments"),
                  "write " + std::string(usage) +
                      (d.name == "voice" || d.name == "rate" || d.name == "idle"
                           ? ""
                           : "; quote a path that contains blanks: \"my file.wav\""));
            return false;
        }
        return true;
    }

    // `160wpm` -> 160, reporting a missing unit or a rate espeak-ng cannot speak.
    std::optional<int> read_rate(const DirectiveArgument& a) {
        const std::string_view t = a.text;
        const bool has_unit = t.size() > 3 && lower(t.substr(t.size() - 3)) == "wpm";
        int value = 0;
        if (!has_unit) {
            if (parse_int(t, value)) {
                error(a.span, "missing unit in the speaking rate '" + std::string(t) + "'",
                      "write the rate in words per minute: " + std::string(t) + "wpm");
            } else {
                error(a.span, "expected a speaking rate, not '" + std::string(t) + "'",
                      "write the rate in words per minute, as in 160wpm");
            }
            return std::nullopt;
        }
        if (!parse_int(t.substr(0, t.size() - 3), value)) {
            error(a.span, "expected a whole number of words per minute in '" + std::string(t) + "'",
                  "write the rate as in 160wpm");
            return std::nullopt;
        }
        if (value < kMinRate || value > kMaxRate) {
            error(a.span,
                  "speaking rate " + std::to_string(value) + "wpm is outside " +
                      std::to_string(kMinRate) + "-" + std::to_string(kMaxRate) + "wpm",
                  "espeak-ng speaks from 80 to 450 words per minute; 160wpm is a calm pace");
            return std::nullopt;
        }
        return value;
    }

    void set_rate(int value, Span span) {
        if (settings_.rate_wpm) {
            error(span, "the speaking rate is set twice",
                  "give the rate either in @voice or in @rate, not both",
                  {{script_.file, settings_.rate_wpm->span, "first set here"}});
            return;
        }
        settings_.rate_wpm = Setting<int>{value, span};
    }

    void voice(const Directive& d) {
        constexpr std::string_view usage =
            "@voice NAME [RATE] [PITCH], as in @voice en-us 160wpm 50";
        if (!count(d, 1, 3, usage))
            return;
        const DirectiveArgument& name = d.arguments[0];
        const bool valid_name =
            !name.text.empty() && std::all_of(name.text.begin(), name.text.end(), [](char c) {
                return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                       c == '+' || c == '/';
            });
        if (!valid_name) {
            error(name.span, "'" + std::string(name.text) + "' is not a voice name",
                  "voice names are espeak-ng's, such as en, en-us or en+f3 (`espeak-ng "
                  "--voices` lists them)");
        } else {
            settings_.voice = Setting<std::string>{std::string(name.text), name.span};
        }
        bool pitch_seen = false;
        for (std::size_t i = 1; i < d.arguments.size(); ++i) {
            const DirectiveArgument& a = d.arguments[i];
            int value = 0;
            if (parse_int(a.text, value)) {
                if (pitch_seen) {
                    error(a.span, "the pitch is given twice", "write " + std::string(usage));
                } else if (value < 0 || value > kMaxPitch) {
                    error(a.span, "pitch " + std::to_string(value) + " is outside 0-99",
                          "espeak-ng's pitch goes from 0 to 99; 50 is the voice's own");
                } else {
                    settings_.pitch = Setting<int>{value, a.span};
                }
                pitch_seen = true;
            } else if (a.text.size() > 3 && lower(a.text.substr(a.text.size() - 3)) == "wpm") {
                if (const auto rate_value = read_rate(a))
                    set_rate(*rate_value, a.span);
            } else {
                error(a.span,
                      "expected a speaking rate or a pitch, not '" + std::string(a.text) + "'",
                      "write " + std::string(usage) +
                          ": the rate in words per minute, the pitch "
                          "from 0 to 99");
            }
        }
    }

    void rate(const Directive& d) {
        if (!count(d, 1, 1, "@rate RATE, as in @rate 160wpm"))
            return;
        if (const auto value = read_rate(d.arguments[0]))
            set_rate(*value, d.arguments[0].span);
    }

    std::string base_directory() const { return script_folder(script_, options_); }

    std::string resolve(std::string_view path) const {
        const fs::path p{std::string(path)};
        if (p.is_absolute())
            return p.string();
        const std::string base = base_directory();
        return base.empty() ? p.string() : (fs::path(base) / p).lexically_normal().string();
    }

    // Whether the script may read `path` (the argument `a`, resolved against the script's
    // folder): it resolves, the path policy allows it, and it is a regular file (or a folder).
    // Reports why not.
    bool readable_path(const DirectiveArgument& a, std::string_view what, const std::string& path,
                       bool directory) {
        const std::string named = std::string(what) + " '" + std::string(a.text) + "'";
        const ResolvedPath real = resolve_path(path);
        if (!real.ok()) {
            error(a.span, "cannot follow the path of the " + named + ": " + real.problem,
                  "paths are relative to the script's folder");
            return false;
        }
        if (!policy_.allows(real.path)) {
            std::string message = named + " is outside the folders this script may read";
            // Where the name leads without following links: if that is not where it resolves,
            // a link took it out, and the message says where to.
            const fs::path written{std::string(a.text)};
            const ResolvedPath folder =
                resolve_path(base_directory().empty() ? "." : base_directory());
            const fs::path lexical = written.is_absolute()
                                         ? written.lexically_normal()
                                         : (fs::path(folder.path) / written).lexically_normal();
            const bool through_link = lexical != fs::path(real.path);
            if (through_link)
                message += " (a symbolic link leads it to '" + real.path + "')";
            error(a.span, message,
                  "a script reads only under its own folder, its dictionary and mien's data; "
                  "to allow another folder, run mien with --allow-path DIR");
            return false;
        }
        const PathStatus status = path_status(real.path);
        switch (status.kind) {
            case PathKind::missing:
                error(a.span, named + " does not exist",
                      "paths are relative to the script's folder");
                return false;
            case PathKind::unresolved:
                error(a.span, "cannot read the " + named + ": " + status.problem,
                      "paths are relative to the script's folder");
                return false;
            case PathKind::file:
                if (!directory)
                    return true;
                error(a.span, named + " is not a folder",
                      "paths are relative to the script's folder");
                return false;
            case PathKind::folder:
                if (directory)
                    return true;
                error(a.span, named + " is not a file",
                      "paths are relative to the script's folder");
                return false;
            case PathKind::other:
                error(a.span,
                      named + " is not a " + (directory ? "folder" : "regular file") +
                          " (a FIFO, a device or a socket)",
                      "mien reads regular files only");
                return false;
        }
        return false;
    }

    // Checks a path argument's extension and existence; the resolved path, or nullopt.
    std::optional<Setting<std::string>> path_argument(const Directive& d, std::string_view what,
                                                      const std::vector<std::string>& extensions,
                                                      bool directory) {
        const DirectiveArgument& a = d.arguments[0];
        if (a.text.empty()) {
            error(a.span, "empty path", "name the " + std::string(what));
            return std::nullopt;
        }
        if (!extensions.empty()) {
            const std::string ext = lower(fs::path(std::string(a.text)).extension().string());
            if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
                std::string list;
                for (std::size_t i = 0; i < extensions.size(); ++i) {
                    list += (i ? (i + 1 == extensions.size() ? " or " : ", ") : "") + extensions[i];
                }
                error(a.span, "unsupported " + std::string(what) + " '" + std::string(a.text) + "'",
                      "@" + std::string(d.name) + " reads " + list + " files");
                return std::nullopt;
            }
        }
        const std::string resolved = resolve(a.text);
        if (options_.check_files && !readable_path(a, what, resolved, directory))
            return std::nullopt;
        return Setting<std::string>{resolved, a.span};
    }

    void lexicon(const Directive& d) {
        if (!count(d, 1, 1, "@lexicon FOLDER, as in @lexicon my-dictionary"))
            return;
        settings_.lexicon = path_argument(d, "dictionary folder", {}, true);
    }

    void face(const Directive& d) {
        if (!count(d, 1, 1, "@face FILE, as in @face heads/anna.obj, or @face default"))
            return;
        if (d.arguments[0].text == "default") {
            settings_.face = Setting<std::string>{"default", d.arguments[0].span};
            return;
        }
        settings_.face = path_argument(
            d, "face model",
            {".obj", ".ase", ".gltf", ".glb", ".fbx", ".dae", ".ply", ".stl", ".3ds"}, false);
    }

    void audio(const Directive& d) {
        if (!count(d, 1, 1, "@audio FILE, as in @audio take1.wav"))
            return;
        settings_.audio = path_argument(d, "audio file", {".wav"}, false);
    }

    void timing(const Directive& d) {
        if (!count(d, 1, 1, "@timing FILE, as in @timing take1.TextGrid"))
            return;
        settings_.timing = path_argument(d, "timing file", {".textgrid", ".srt", ".vtt"}, false);
    }

    void idle(const Directive& d) {
        if (!count(d, 1, 1, "@idle on or @idle off"))
            return;
        const DirectiveArgument& a = d.arguments[0];
        if (a.text == "on" || a.text == "off") {
            settings_.idle = Setting<bool>{a.text == "on", a.span};
        } else {
            error(a.span, "expected 'on' or 'off', not '" + std::string(a.text) + "'",
                  "@idle on keeps the face alive between expressions (blinks, breathing); "
                  "@idle off holds it still");
        }
    }

    const Script& script_;
    const DirectiveCheckOptions& options_;
    std::vector<Diagnostic>& diagnostics_;
    ScriptSettings settings_;
    std::map<std::string, Span> first_seen_;
    PathPolicy policy_;
};

}  // namespace

ScriptSettings check_directives(const Script& script, const DirectiveCheckOptions& options,
                                std::vector<Diagnostic>& diagnostics) {
    return DirectiveChecker(script, options, diagnostics).run();
}

PathPolicy script_path_policy(const Script& script, const DirectiveCheckOptions& options) {
    PathPolicy policy;
    const std::string folder = script_folder(script, options);
    policy.allow(folder.empty() ? "." : folder);
    if (!options.dictionary_directory.empty())
        policy.allow(options.dictionary_directory);
    policy.allow(default_lexicon_directory());
    for (const std::string& allowed : options.allowed_paths)
        policy.allow(allowed);
    return policy;
}

std::optional<std::string> usable_lexicon_directive(const Script& script,
                                                    const std::vector<std::string>& allowed_paths) {
    const std::optional<std::string> directive = lexicon_directive(script);
    if (!directive)
        return std::nullopt;
    DirectiveCheckOptions options;
    options.allowed_paths = allowed_paths;
    const ResolvedPath real = resolve_path(*directive);
    if (!real.ok() || !script_path_policy(script, options).allows(real.path) ||
        path_status(real.path).kind != PathKind::folder) {
        return std::nullopt;
    }
    return directive;
}

std::string resolve_script_path(const Script& script, std::string_view path) {
    const fs::path p{std::string(path)};
    if (p.is_absolute() || !script.file)
        return p.string();
    const fs::path base = fs::path(script.file->path()).parent_path();
    return base.empty() ? p.string() : (base / p).lexically_normal().string();
}

std::optional<std::string> lexicon_directive(const Script& script) {
    for (const Directive& d : script.directives) {
        if (d.name == "lexicon" && d.arguments.size() == 1) {
            return resolve_script_path(script, d.arguments[0].text);
        }
    }
    return std::nullopt;
}

const std::vector<std::string>& directive_names() {
    static const std::vector<std::string> names = {"voice", "rate",   "lexicon", "face",
                                                   "audio", "timing", "idle"};
    return names;
}

}  // namespace mien

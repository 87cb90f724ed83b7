#include "batch/stimulus_manifest.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

#include "batch/manifest_records.h"
#include "facs/facs_diagnostics.h"
#include "source/ascii_case.h"
#include "source/closest_names.h"
#include "source/data_file.h"
#include "source/limits.h"

namespace mien {
namespace {

std::string extension_of(const std::string& path) {
    return lower_ascii(std::filesystem::path(path).extension().string());
}

bool is_video_name(const std::string& path) {
    const std::string e = extension_of(path);
    return e == ".mp4" || e == ".mov" || e == ".mkv" || e == ".webm";
}

// A whole number, all of `text`.
bool whole_number(std::string_view text, int& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size();
}

bool decimal_number(std::string_view text, double& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size() && std::isfinite(value);
}

// "512x512", or "512" for a square.
bool read_size(std::string_view text, int& width, int& height) {
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string_view::npos) {
        if (!whole_number(text, width))
            return false;
        height = width;
    } else if (!whole_number(text.substr(0, x), width) ||
               !whole_number(text.substr(x + 1), height)) {
        return false;
    }
    return width >= 16 && width <= 8192 && height >= 16 && height <= 8192;
}

// "2", "2.5s", "2500ms" in seconds.
bool read_seconds(std::string_view text, double& seconds) {
    double scale = 1.0;
    if (text.size() > 2 && text.substr(text.size() - 2) == "ms") {
        scale = 0.001;
        text.remove_suffix(2);
    } else if (text.size() > 1 && text.back() == 's') {
        text.remove_suffix(1);
    }
    if (!decimal_number(text, seconds))
        return false;
    seconds *= scale;
    return true;
}

class RowReader {
  public:
    RowReader(const SourceFilePtr& file, const StimulusVocabulary& vocabulary,
              std::vector<Diagnostic>& diagnostics)
        : file_(file), vocabulary_(vocabulary), diagnostics_(diagnostics) {}

    bool read(const ManifestRecord& record, StimulusRow& row) {
        errors_ = 0;
        row.span = record.span;
        for (const ManifestCell& cell : record.cells) {
            const auto& known = stimulus_columns();
            if (std::find(known.begin(), known.end(), cell.column) == known.end())
                unknown_column(cell.column, cell.name);
        }
        const ManifestCell* expression = record.find("expression");
        const ManifestCell* script = record.find("script");
        if (expression && script) {
            error(script->span, "a row shows an expression or performs a script, not both",
                  "put the script in a row of its own");
        } else if (!expression && !script) {
            error({record.span.begin, record.span.begin + 1},
                  "this row has neither an expression nor a script",
                  "give a FACS code (6+12), a dictionary entry (smile) or 'neutral' in the "
                  "'expression' column, or a file in the 'script' column");
        }
        if (expression)
            read_expression(*expression, row);
        if (script) {
            row.script = script->text;
            row.script_span = script->span;
        }
        if (const ManifestCell* face = record.find("face")) {
            row.face = face->text;
            row.face_span = face->span;
        }
        if (const ManifestCell* view = record.find("view")) {
            row.view = lower_ascii(view->text);
            row.view_span = view->span;
            const auto& views = vocabulary_.views;
            if (!views.empty() && std::find(views.begin(), views.end(), row.view) == views.end()) {
                std::string names;
                for (const std::string& v : views)
                    names += (names.empty() ? "" : ", ") + v;
                error(view->span, "unknown view '" + view->text + "'",
                      with_suggestion(closest_names(view->text, views), "the views are " + names));
            }
        }
        if (const ManifestCell* size = record.find("size")) {
            if (!read_size(size->text, row.width, row.height))
                error(size->span, "'" + size->text + "' is not a size",
                      "WIDTHxHEIGHT in pixels, 16 to 8192 each, such as 512x512");
        }
        if (const ManifestCell* intensity = record.find("intensity"))
            read_intensity(*intensity, row);
        const ManifestCell* duration = record.find("duration");
        if (duration) {
            double seconds = 0.0;
            if (!read_seconds(duration->text, seconds) || seconds <= 0.0 ||
                seconds > kMaxStimulusSeconds)
                error(duration->span, "'" + duration->text + "' is not a duration",
                      "seconds, more than 0 and at most 3600: 2, 2.5s or 2500ms");
            else
                row.duration = seconds;
        }
        const ManifestCell* fps = record.find("fps");
        if (fps) {
            int whole = 0;
            if (!whole_number(fps->text, whole) || whole < 1 || whole > 240)
                error(fps->span, "'" + fps->text + "' is not a frame rate",
                      "a whole number of frames per second, 1 to 240");
            else
                row.fps = whole;
        }
        const ManifestCell* output = record.find("output");
        if (!output) {
            error({record.span.begin, record.span.begin + 1}, "this row has no output",
                  "name the file to write in the 'output' column: a .png for a still, or .mp4, "
                  ".mov, .mkv or .webm for a video");
        } else {
            row.output = output->text;
            row.output_span = output->span;
            if (extension_of(row.output) == ".png") {
                row.kind = StimulusKind::still;
                if (script)
                    error(output->span, "a script is performed as a video, not a still",
                          "end the output in .mp4, .mov, .mkv or .webm");
                if (duration)
                    error(duration->span, "a still has no duration",
                          "leave the cell empty, or end the output in .mp4 for a video");
                if (fps)
                    error(fps->span, "a still has no frame rate",
                          "leave the cell empty, or end the output in .mp4 for a video");
            } else if (is_video_name(row.output)) {
                row.kind = StimulusKind::video;
                if (row.width % 2 != 0 || row.height % 2 != 0)
                    error(record.find("size") ? record.find("size")->span : output->span,
                          "a video's size is even in both directions (yuv420p)", "such as 512x512");
            } else {
                error(output->span, "'" + row.output + "' is neither a still nor a video",
                      "end it in .png for a still, or .mp4, .mov, .mkv or .webm for a video");
            }
        }
        return errors_ == 0;
    }

    void unknown_column(const std::string& column, Span span) {
        error(span, "unknown column '" + column + "'",
              with_suggestion(closest_names(column, stimulus_columns()),
                              "the columns are expression, script, face, view, size, intensity, "
                              "duration, fps and output"));
    }

  private:
    static std::string with_suggestion(const std::vector<std::string>& close, std::string other) {
        const std::string suggestion = did_you_mean(close);
        return suggestion.empty() ? other : suggestion;
    }

    void error(Span span, std::string message, std::string hint = {}) {
        span.end = std::max(span.end, span.begin + 1);
        diagnostics_.push_back(make_error(file_, span, std::move(message), std::move(hint)));
        ++errors_;
    }

    void read_expression(const ManifestCell& cell, StimulusRow& row) {
        row.expression = cell.text;
        if (lower_ascii(cell.text) == "neutral") {
            row.expression_code = "neutral";
            return;
        }
        if (looks_like_facs_code(cell.text)) {
            const FacsCode code = parse_facs_code(cell.text);
            const std::size_t before = diagnostics_.size();
            append_facs_diagnostics(code, file_, cell.content.begin, diagnostics_);
            for (std::size_t i = before; i < diagnostics_.size(); ++i)
                errors_ += diagnostics_[i].severity == Severity::error ? 1 : 0;
            row.activations = code.activations;
            row.expression_code = format_facs_code(code.activations);
            return;
        }
        const LexiconEntry* entry =
            vocabulary_.lexicon ? vocabulary_.lexicon->find(cell.text) : nullptr;
        if (!entry) {
            std::vector<std::string> names;
            if (vocabulary_.lexicon)
                names = vocabulary_.lexicon->names();
            error(cell.span, "'" + cell.text + "' is neither a FACS code nor a dictionary entry",
                  with_suggestion(closest_names(cell.text, names),
                                  "'mien lexicon list' lists the entries, 'mien aus' the AUs"));
            return;
        }
        row.activations = entry->aus;
        row.expression_code = format_facs_code(entry->aus);
    }

    void read_intensity(const ManifestCell& cell, StimulusRow& row) {
        const std::string& text = cell.text;
        if (text.size() == 1 && std::string_view("ABCDEabcde").find(text[0]) != std::string::npos) {
            row.intensity = IntensityScale{}.of_letter(text[0]);
            return;
        }
        double value = 0.0;
        if (!decimal_number(text, value) || value < 0.0 || value > 1.0) {
            error(cell.span, "'" + text + "' is not an intensity",
                  "a factor from 0 to 1 (0.5), or a FACS letter A to E");
            return;
        }
        row.intensity = value;
    }

    const SourceFilePtr& file_;
    const StimulusVocabulary& vocabulary_;
    std::vector<Diagnostic>& diagnostics_;
    int errors_ = 0;
};

}  // namespace

const std::vector<std::string>& stimulus_columns() {
    static const std::vector<std::string> columns = {
        "expression", "script", "face", "view", "size", "intensity", "duration", "fps", "output"};
    return columns;
}

StimulusManifest read_stimulus_manifest(const SourceFilePtr& file,
                                        const StimulusVocabulary& vocabulary) {
    StimulusManifest manifest;
    manifest.file = file;
    manifest.readable = true;
    const bool json_lines = is_json_lines_manifest(*file);
    ManifestRecords records = json_lines ? read_json_lines_records(file) : read_csv_records(file);
    manifest.diagnostics = std::move(records.diagnostics);
    RowReader reader(file, vocabulary, manifest.diagnostics);
    // A CSV's unknown columns are reported once, at the header, not on every row.
    const auto& known = stimulus_columns();
    for (std::size_t i = 0; i < records.columns.size(); ++i) {
        if (!records.columns[i].empty() &&
            std::find(known.begin(), known.end(), records.columns[i]) == known.end())
            reader.unknown_column(records.columns[i], records.header[i]);
    }
    if (!json_lines && records.columns.empty()) {
        manifest.diagnostics.push_back(
            make_error(file, {0, 0}, "the manifest is empty",
                       "the first row names the columns: expression,view,size,output"));
    } else if (!json_lines && std::find(records.columns.begin(), records.columns.end(), "output") ==
                                  records.columns.end()) {
        manifest.diagnostics.push_back(make_error(file, records.header.front(),
                                                  "the header has no 'output' column",
                                                  "every row names the file it writes"));
        return manifest;
    }
    std::map<std::string, Span> outputs;
    int number = 0;
    for (ManifestRecord& record : records.records) {
        ++number;
        if (!json_lines) {
            // Known columns only: the unknown ones were reported at the header.
            std::erase_if(record.cells, [&](const ManifestCell& cell) {
                return std::find(known.begin(), known.end(), cell.column) == known.end();
            });
        }
        StimulusRow row;
        row.number = number;
        if (!reader.read(record, row))
            continue;
        const std::string key =
            std::filesystem::path(row.output).lexically_normal().generic_string();
        // Sidecars (OUT.json) need no check: an output ends in .png or a video's extension.
        const auto [earlier, fresh] = outputs.emplace(key, row.output_span);
        if (!fresh) {
            Diagnostic d = make_error(file, row.output_span,
                                      "'" + row.output + "' is written by an earlier row too",
                                      "each row writes its own file");
            d.related.push_back({file, earlier->second, "the earlier row"});
            manifest.diagnostics.push_back(std::move(d));
            continue;
        }
        manifest.rows.push_back(std::move(row));
    }
    manifest.rows_written = number;
    return manifest;
}

StimulusManifest read_stimulus_manifest(const std::string& path,
                                        const StimulusVocabulary& vocabulary) {
    StimulusManifest manifest;
    const SourceFilePtr file = read_data_file(path, kManifest, "manifest", manifest.diagnostics);
    return file ? read_stimulus_manifest(file, vocabulary) : manifest;
}

}  // namespace mien

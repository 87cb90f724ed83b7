#include "speech/subtitles.h"

#include <algorithm>
#include <cctype>

#include "source/limits.h"
#include "source/utf16.h"

namespace mien {
namespace {

bool blank(std::string_view line) {
    for (char c : line) {
        if (!std::isspace(static_cast<unsigned char>(c)))
            return false;
    }
    return true;
}

// [hh:]mm:ss[,.]mmm
bool parse_timestamp(std::string_view text, Seconds& out) {
    int parts[4] = {0, 0, 0, 0};
    int part_digits[3] = {0, 0, 0};  // nine digits at most, so that a part fits an int
    int count = 0;
    int digits = 0;
    int millis_digits = 0;
    bool in_millis = false;
    for (char c : text) {
        if (std::isdigit(static_cast<unsigned char>(c))) {
            if (in_millis) {
                if (millis_digits < 3)
                    parts[3] = parts[3] * 10 + (c - '0');
                ++millis_digits;
            } else {
                if (++part_digits[count] > 9)
                    return false;
                parts[count] = parts[count] * 10 + (c - '0');
            }
            ++digits;
        } else if (c == ':' && !in_millis && count < 2) {
            ++count;
        } else if ((c == ',' || c == '.') && !in_millis) {
            in_millis = true;
        } else {
            return false;
        }
    }
    if (!in_millis || digits == 0 || count < 1 || millis_digits == 0)
        return false;
    while (millis_digits < 3) {
        parts[3] *= 10;
        ++millis_digits;
    }
    const int hours = count == 2 ? parts[0] : 0;
    const int minutes = count == 2 ? parts[1] : parts[0];
    const int seconds = count == 2 ? parts[2] : parts[1];
    if (minutes > 59 || seconds > 59)
        return false;
    out = Seconds(hours * 3600.0 + minutes * 60.0 + seconds + parts[3] / 1000.0);
    return true;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

// Drops <i>, <b>, <v Speaker> and similar markup from cue text.
std::string strip_tags(std::string_view text) {
    std::string out;
    bool in_tag = false;
    for (char c : text) {
        if (c == '<')
            in_tag = true;
        else if (c == '>')
            in_tag = false;
        else if (!in_tag)
            out += c;
    }
    return out;
}

}  // namespace

SubtitleRead parse_subtitles(const SourceFilePtr& file) {
    SubtitleRead read;
    read.cues.name = "cues";
    const int lines = file->line_count();
    int line = 1;
    const bool vtt = trim(file->line(1)).substr(0, 6) == "WEBVTT";
    if (vtt) {
        // Skip the header block.
        while (line <= lines && !blank(file->line(line)))
            ++line;
    }
    while (line <= lines) {
        while (line <= lines && blank(file->line(line)))
            ++line;
        if (line > lines)
            break;
        std::string_view text = trim(file->line(line));
        if (vtt && (text.substr(0, 4) == "NOTE" || text.substr(0, 5) == "STYLE" ||
                    text.substr(0, 6) == "REGION")) {
            while (line <= lines && !blank(file->line(line)))
                ++line;
            continue;
        }
        if (text.find("-->") == std::string_view::npos)
            ++line;  // a cue number or identifier
        if (line > lines)
            break;
        const std::string_view timing = file->line(line);
        const std::size_t arrow = timing.find("-->");
        const std::size_t line_start = file->line_start(line);
        if (arrow == std::string_view::npos) {
            read.diagnostics.push_back(
                make_error(file, {line_start, line_start + timing.size()}, "expected a cue timing",
                           "a cue timing looks like 00:00:01,000 --> 00:00:02,500"));
            while (line <= lines && !blank(file->line(line)))
                ++line;
            continue;
        }
        std::string_view after = trim(timing.substr(arrow + 3));
        after = after.substr(0, after.find_first_of(" \t"));  // VTT cue settings follow
        AlignedInterval cue;
        if (!parse_timestamp(trim(timing.substr(0, arrow)), cue.start) ||
            !parse_timestamp(after, cue.end)) {
            read.diagnostics.push_back(
                make_error(file, {line_start, line_start + timing.size()}, "malformed cue time",
                           "times are hh:mm:ss,mmm (SRT) or [hh:]mm:ss.mmm (VTT)"));
        } else if (std::max(cue.start, cue.end).count() > kLongestPerformanceSeconds) {
            read.diagnostics.push_back(make_error(
                file, {line_start, line_start + timing.size()}, "cue time beyond 24 hours",
                "mien makes performances of at most 24 hours; times are hh:mm:ss,mmm"));
        } else if (cue.end < cue.start) {
            read.diagnostics.push_back(make_error(file, {line_start, line_start + timing.size()},
                                                  "cue ends before it starts"));
        }
        ++line;
        const std::size_t text_start = line <= lines ? file->line_start(line) : file->text().size();
        std::size_t text_end = text_start;
        std::string cue_text;
        while (line <= lines && !blank(file->line(line))) {
            if (!cue_text.empty())
                cue_text += ' ';
            cue_text += strip_tags(trim(file->line(line)));
            text_end = file->line_start(line) + file->line(line).size();
            ++line;
        }
        cue.text = cue_text;
        cue.span = {text_start, text_end};
        read.cues.intervals.push_back(std::move(cue));
    }
    return read;
}

SubtitleRead read_subtitles(const std::string& path) {
    std::string error;
    SourceFilePtr file = read_source_file(path, input_limits::kSubtitles, error);
    if (!file) {
        SubtitleRead read;
        read.diagnostics.push_back(make_error(nullptr, {}, "cannot read '" + path + "': " + error));
        return read;
    }
    if (auto utf8 = utf16_to_utf8_if_marked(file->text()))
        file = make_source(path, *utf8);
    return parse_subtitles(file);
}

}  // namespace mien

#include "blend/csv_line.h"

#include <cstdio>

namespace mien {
namespace {

bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

CsvLine split_csv_line(std::string_view line) {
    CsvLine out;
    std::size_t at = 0;
    while (true) {
        while (at < line.size() && is_blank(line[at]))
            ++at;
        std::size_t begin = at;
        std::size_t end = at;
        if (at < line.size() && line[at] == '"') {
            begin = ++at;
            while (true) {
                const std::size_t quote = line.find('"', at);
                if (quote == std::string_view::npos) {
                    out.unclosed_quote = true;
                    end = at = line.size();
                    break;
                }
                if (quote + 1 < line.size() && line[quote + 1] == '"') {
                    at = quote + 2;
                    continue;
                }
                end = quote;
                at = quote + 1;
                break;
            }
            // Whatever follows the closing quote up to the comma is dropped with the blanks.
            const std::size_t comma = line.find(',', at);
            at = comma == std::string_view::npos ? line.size() : comma;
        } else {
            const std::size_t comma = line.find(',', at);
            at = comma == std::string_view::npos ? line.size() : comma;
            end = at;
            while (end > begin && is_blank(line[end - 1]))
                --end;
        }
        out.cells.push_back({line.substr(begin, end - begin), begin});
        if (at >= line.size())
            break;
        ++at;  // past the comma
    }
    return out;
}

bool is_blank_csv_line(std::string_view line) {
    return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

std::vector<std::string_view> first_csv_lines(std::string_view text, std::size_t count) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    std::vector<std::string_view> lines;
    while (lines.size() < count && !text.empty()) {
        const std::size_t end = text.find_first_of("\r\n");
        const std::string_view line = text.substr(0, end);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        if (!is_blank_csv_line(line))
            lines.push_back(line);
    }
    return lines;
}

std::optional<CsvHeader> read_csv_header(const SourceFile& file) {
    for (int number = 1; number <= file.line_count(); ++number) {
        const std::string_view line = file.line(number);
        if (is_blank_csv_line(line))
            continue;
        CsvHeader header;
        static_cast<CsvLine&>(header) = split_csv_line(line);
        header.line = number;
        const std::size_t begin = file.line_start(number);
        header.span = {begin, begin + line.size()};
        return header;
    }
    return std::nullopt;
}

std::string csv_number_text(double value, int decimals) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string text = buffer;
    while (text.back() == '0')
        text.pop_back();
    if (text.back() == '.')
        text.pop_back();
    if (text == "-0")
        text = "0";
    return text;
}

}  // namespace mien

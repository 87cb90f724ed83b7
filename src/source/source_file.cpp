#include "source/source_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "files/run_inputs.h"

namespace mien {

SourceFile::SourceFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text_.size(); ++i) {
        if (text_[i] == '\n')
            line_starts_.push_back(i + 1);
    }
}

std::size_t SourceFile::line_start(int line) const {
    if (line < 1)
        return 0;
    if (line > line_count())
        return text_.size();
    return line_starts_[static_cast<std::size_t>(line - 1)];
}

LineColumn SourceFile::line_column(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const auto line_index = static_cast<std::size_t>(after - line_starts_.begin()) - 1;
    const std::size_t start = line_starts_[line_index];
    const std::string_view before(text_.data() + start, offset - start);
    return {static_cast<int>(line_index) + 1, count_code_points(before) + 1};
}

std::string_view SourceFile::line(int line) const {
    if (line < 1 || line > line_count())
        return {};
    std::size_t start = line_start(line);
    std::size_t end = line < line_count() ? line_start(line + 1) : text_.size();
    std::string_view view(text_.data() + start, end - start);
    while (!view.empty() && (view.back() == '\n' || view.back() == '\r'))
        view.remove_suffix(1);
    return view;
}

std::string_view SourceFile::line_containing(std::size_t offset) const {
    return line(line_column(offset).line);
}

SourceFilePtr make_source(std::string path, std::string text) {
    return std::make_shared<const SourceFile>(std::move(path), std::move(text));
}

SourceFilePtr read_source_file(const std::string& path, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = std::strerror(errno);
        return nullptr;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) {
        error = "read error";
        return nullptr;
    }
    remember_input(path);  // no output of this run may replace it (files/run_inputs.h)
    return make_source(path, std::move(buffer).str());
}

int count_code_points(std::string_view utf8) {
    int count = 0;
    for (unsigned char c : utf8) {
        // Continuation bytes (10xxxxxx) belong to the code point before them.
        if ((c & 0xC0) != 0x80)
            ++count;
    }
    return count;
}

}  // namespace mien

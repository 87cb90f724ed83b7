#include "source/source_file.h"

#include <algorithm>

namespace mien {

SourceFile::SourceFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
    line_starts_.push_back(0);
    const std::size_t n = text_.size();
    for (std::size_t i = 0; i < n; ++i) {
        const char c = text_[i];
        if (c == '\n' || (c == '\r' && (i + 1 == n || text_[i + 1] != '\n')))
            line_starts_.push_back(i + 1);
    }
    code_points_before_block_.reserve(n / kBlockBytes + 1);
    std::size_t count = 0;
    for (std::size_t block = 0; block < n; block += kBlockBytes) {
        code_points_before_block_.push_back(count);
        count += static_cast<std::size_t>(
            count_code_points(std::string_view(text_).substr(block, kBlockBytes)));
    }
}

std::size_t SourceFile::code_points_before(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    if (code_points_before_block_.empty())
        return 0;
    const std::size_t block = std::min(offset / kBlockBytes, code_points_before_block_.size() - 1);
    const std::size_t start = block * kBlockBytes;
    return code_points_before_block_[block] +
           static_cast<std::size_t>(
               count_code_points(std::string_view(text_).substr(start, offset - start)));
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
    const std::size_t column = code_points_before(offset) - code_points_before(start);
    return {static_cast<int>(line_index) + 1, static_cast<int>(column) + 1};
}

std::string_view SourceFile::line(int line) const {
    if (line < 1 || line > line_count())
        return {};
    std::size_t start = line_start(line);
    std::size_t end = line < line_count() ? line_start(line + 1) : text_.size();
    std::string_view view(text_.data() + start, end - start);
    // One terminator: "\r\n", "\n" or "\r" (the last line may have none).
    if (!view.empty() && view.back() == '\n')
        view.remove_suffix(1);
    if (!view.empty() && view.back() == '\r')
        view.remove_suffix(1);
    return view;
}

std::string_view SourceFile::line_containing(std::size_t offset) const {
    return line(line_column(offset).line);
}

SourceFilePtr make_source(std::string path, std::string text) {
    return std::make_shared<const SourceFile>(std::move(path), std::move(text));
}

SourceFilePtr read_source_file(const std::string& path, InputLimit limit, std::string& error) {
    std::optional<std::string> text = read_input_file(path, limit, error);
    if (!text)
        return nullptr;
    return make_source(path, std::move(*text));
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

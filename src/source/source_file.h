#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "source/input_file.h"
#include "source/span.h"

namespace mien {

// The text of one input (a script, a dictionary entry, a rules file) with the path it came from.
// Diagnostics point into it by byte offset and turn offsets into line:column on demand.
//
// A line ends at "\n", "\r\n" or a lone "\r" (old Mac files): every part of mien that counts
// lines asks this class, so a file with CR-only endings is as many lines as an editor shows.
// line_column is O(log n) whatever the lengths of the lines: the code points before every
// kBlockBytes-th byte are counted once here, so a column costs at most one block of counting.
class SourceFile {
  public:
    SourceFile(std::string path, std::string text);

    const std::string& path() const { return path_; }
    std::string_view text() const { return text_; }

    LineColumn line_column(std::size_t offset) const;
    // The line containing `offset`, without its line terminator.
    std::string_view line_containing(std::size_t offset) const;
    // The text of 1-based line `line`, without its terminator; empty past the end.
    std::string_view line(int line) const;
    int line_count() const { return static_cast<int>(line_starts_.size()); }
    std::size_t line_start(int line) const;
    // Code points in the text before byte `offset`.
    std::size_t code_points_before(std::size_t offset) const;

  private:
    static constexpr std::size_t kBlockBytes = 256;

    std::string path_;
    std::string text_;
    std::vector<std::size_t> line_starts_;
    std::vector<std::size_t> code_points_before_block_;  // one per kBlockBytes bytes
};

using SourceFilePtr = std::shared_ptr<const SourceFile>;

SourceFilePtr make_source(std::string path, std::string text);

// Reads a whole input through read_input_file (a regular file, at most `limit`); nullptr with
// `error` set to a readable reason when it cannot.
SourceFilePtr read_source_file(const std::string& path, InputLimit limit, std::string& error);

// Number of code points in a UTF-8 byte range (invalid bytes count as one each).
int count_code_points(std::string_view utf8);

}  // namespace mien

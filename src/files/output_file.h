#pragma once

#include <sys/types.h>

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "files/temporary_file.h"

// One output file, written so that nothing is lost (docs/limits.md, "What mien promises about
// files"):
// - the bytes go to a temporary file beside the output (temporary_file.h: unpredictable name,
//   created with O_EXCL | O_NOFOLLOW), every write, the fsync and the close checked, and only a
//   complete file is renamed over the output; the folder is synced after the rename;
// - an existing output is replaced only if it is a regular file, and never when it is one of the
//   files this run read (run_inputs.h), compared by device and inode; a symbolic link named as
//   the output is followed when this user owns it (the file it points to is replaced, under the
//   same rules, and the link stays); a link owned by someone else, or pointing nowhere, is
//   refused;
// - with `no_clobber`, an existing output is never replaced (checked again at the rename, which
//   then refuses to replace atomically);
// - until the rename, the old file is untouched; if the writer fails, is destroyed or a signal
//   ends the process, the temporary file is removed (after a kill, the next run sweeps it).
namespace mien {

struct OutputOptions {
    bool no_clobber = false;  // refuse to replace an existing file (batch work)
    // An editor saving the file it opened (the lexicon editor, the player's script): that file
    // is an input of this run and replacing it is the point.
    bool replaces_its_input = false;
};

class OutputFile {
  public:
    // Checks `path` and creates the temporary file beside it. nullptr with `error` (a sentence
    // naming `path`) when the output may not or cannot be written.
    static std::unique_ptr<OutputFile> create(const std::string& path, const OutputOptions& options,
                                              std::string& error);
    ~OutputFile();  // without commit(): the temporary file is removed, the output untouched
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Appends bytes; false once any write has failed (commit() then says why).
    bool write(std::string_view bytes);
    // A stream over the same file, for writers that take a std::ostream (CSV rows, SVG, .anim).
    std::ostream& stream();

    // Where the bytes go before the rename, for a program that writes the file itself (ffmpeg):
    // it must open this path, which exists, for writing (and may truncate it).
    const std::string& temporary_path() const { return temporary_; }
    // The output as named.
    const std::string& path() const { return named_; }

    // Flushes, syncs and closes the temporary file, checks the output again and renames the
    // temporary file over it. nullopt on success, else why (the output is then untouched and
    // the temporary file gone). Call once.
    std::optional<std::string> commit();

  private:
    OutputFile() = default;
    class Buffer;
    std::string named_;      // as the caller named it
    std::string target_;     // where the rename goes (a link followed)
    std::string temporary_;  // beside target_
    OutputOptions options_;
    int fd_ = -1;
    dev_t device_ = 0;  // of the temporary file, to see that it is still ours at the rename
    ino_t inode_ = 0;
    std::optional<std::string> failure_;
    bool committed_ = false;
    std::unique_ptr<TemporaryRegistration> registration_;
    std::unique_ptr<Buffer> buffer_;
    std::unique_ptr<std::ostream> stream_;
};

// Whether `path` may be written as an output under `options`, as OutputFile::create checks it,
// without creating anything: for a command that writes its output only at the end of long work
// (the player's screenshot), so that a refusal comes before the work. nullopt, or why not.
std::optional<std::string> check_output_path(const std::string& path, const OutputOptions& options);

// The whole of `content` into `path`, as OutputFile does. nullopt on success, else why; on
// failure `path` is untouched and no temporary file is left.
std::optional<std::string> write_file_atomically(const std::string& path, std::string_view content,
                                                 const OutputOptions& options = {});

}  // namespace mien

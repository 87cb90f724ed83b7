#pragma once

#include <chrono>
#include <functional>
#include <string>

#include "face/model_import.h"

// Model import runs in a child process (docs/limits.md, "The path policy"): Assimp reads files
// made anywhere, and some of them crash it (a glTF of a million nested brackets overflows its
// JSON parser's stack) or keep it busy for hours. A crash or a timeout in the child is an error
// of the import, never the end of mien. The child sends its ModelImport back serialised.
namespace mien {

struct IsolationLimits {
    std::chrono::milliseconds timeout{std::chrono::seconds(60)};
    // The child's address space (RLIMIT_AS); 0 leaves it unlimited. Not applied under
    // AddressSanitizer, which reserves terabytes of address space up front.
    std::size_t address_space_bytes = std::size_t(8) << 30;
};

// Runs `import` in a forked child and returns what it returned. When the child crashes, runs out
// of time or memory, or its answer does not arrive whole, the result has no model and one error
// that says so, naming `path`. `model_text` is the model file's content: diagnostics the child
// located in it (a span, see ModelImport) get it back as their file's text.
ModelImport import_in_child(const std::string& path, const std::string& model_text,
                            const std::function<ModelImport()>& import,
                            const IsolationLimits& limits = {});

// The byte form in which a ModelImport crosses from the child to the parent, and back. A
// diagnostic's file becomes `path` with `model_text` when its span is not empty, else `path`
// alone. deserialise returns false for bytes that are not a whole ModelImport.
std::string serialise_import(const ModelImport& import);
bool deserialise_import(const std::string& bytes, const std::string& path,
                        const std::string& model_text, ModelImport& import);

}  // namespace mien

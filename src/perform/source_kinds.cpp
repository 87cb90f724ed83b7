#include "perform/source_kinds.h"

#include <filesystem>

namespace mien {

std::span<const SourceKind> source_kinds() {
    static constexpr SourceKind kinds[] = {
        {"animation", ".anim", input_limits::kAnimation, draft_animation},
        {"BML", ".xml", input_limits::kBml, draft_bml},
        {"BML", ".bml", input_limits::kBml, draft_bml},
        {"capture", ".csv", input_limits::kOpenFaceCsv, draft_capture},
        {"capture", ".json", input_limits::kOpenFaceCsv, draft_capture},  // an ARKit take
        {"script", "", input_limits::kScript, draft_script},
    };
    return kinds;
}

const SourceKind& source_kind_for(const std::string& path) {
    const std::string extension = std::filesystem::path(path).extension().string();
    for (const SourceKind& kind : source_kinds()) {
        if (kind.extension.empty() || kind.extension == extension)
            return kind;
    }
    return source_kinds().back();
}

bool is_animation_path(const std::string& path) {
    return source_kind_for(path).draft == draft_animation;
}

}  // namespace mien

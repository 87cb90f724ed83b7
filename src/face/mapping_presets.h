#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "face/shape_mapping.h"

// The AU → shape mappings mien ships (assets/mappings/), compiled in like the default rig so that
// mien needs no asset folder at run time, and the choice of one for a face from its shapes' names.
namespace mien {

struct MappingPresetText {
    std::string_view name;  // "arkit"
    std::string_view path;  // where the text comes from, for messages: "assets/mappings/arkit.txt"
    std::string_view text;
};

std::span<const MappingPresetText> mapping_preset_texts();

// The preset `name` parsed ("arkit", "makehuman"); nullopt for a name mien does not ship.
std::optional<ShapeMapping> mapping_preset(std::string_view name);

// How well a preset fits a face's shapes.
struct PresetMatch {
    std::string name;                    // the preset's
    std::size_t matched = 0, total = 0;  // of its distinct shape names, how many the face has
};

// Every preset's match against `shape_names`, best first (most names matched, then the larger
// share; ties by the preset's order).
std::vector<PresetMatch> match_mapping_presets(const std::vector<std::string>& shape_names);

// The preset a face with these shapes is driven by: the best match when the face has at least half
// of its names, else nullopt (the shapes are named otherwise: give --mapping FILE).
std::optional<PresetMatch> choose_mapping_preset(const std::vector<std::string>& shape_names);

}  // namespace mien

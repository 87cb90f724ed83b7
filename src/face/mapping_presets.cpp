#include "face/mapping_presets.h"

#include <algorithm>
#include <set>

namespace mien {

std::optional<ShapeMapping> mapping_preset(std::string_view name) {
    for (const MappingPresetText& preset : mapping_preset_texts()) {
        if (preset.name != name)
            continue;
        ShapeMappingResult parsed =
            parse_shape_mapping(make_source(std::string(preset.path), std::string(preset.text)));
        // The presets are mien's own files, checked by the tests; one that does not parse is
        // mien's bug, not the user's, and there is no mapping to give.
        if (!parsed.ok())
            return std::nullopt;
        return std::move(parsed.mapping);
    }
    return std::nullopt;
}

std::vector<PresetMatch> match_mapping_presets(const std::vector<std::string>& shape_names) {
    std::vector<PresetMatch> out;
    for (const MappingPresetText& preset : mapping_preset_texts()) {
        const std::optional<ShapeMapping> mapping = mapping_preset(preset.name);
        if (!mapping)
            continue;
        const std::vector<std::string> resolved = resolve_shape_names(*mapping, shape_names);
        std::set<std::string> names, found;
        for (std::size_t i = 0; i < mapping->links.size(); ++i) {
            names.insert(mapping->links[i].shape);
            if (!resolved[i].empty())
                found.insert(mapping->links[i].shape);
        }
        out.push_back({std::string(preset.name), found.size(), names.size()});
    }
    std::stable_sort(out.begin(), out.end(), [](const PresetMatch& a, const PresetMatch& b) {
        if (a.matched != b.matched)
            return a.matched > b.matched;
        return a.matched * b.total > b.matched * a.total;
    });
    return out;
}

std::optional<PresetMatch> choose_mapping_preset(const std::vector<std::string>& shape_names) {
    const std::vector<PresetMatch> matches = match_mapping_presets(shape_names);
    if (matches.empty() || matches.front().total == 0 ||
        matches.front().matched * 2 < matches.front().total)
        return std::nullopt;
    return matches.front();
}

}  // namespace mien

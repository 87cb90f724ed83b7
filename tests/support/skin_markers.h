#pragma once

#include <cstddef>

#include "face/displacement_target.h"
#include "face/marker_file.h"

namespace mien::test {

// Markers of `field`'s AU at every `every`-th of its points that lies on the skin (as a capture
// would put them), at rest and moved.
inline MarkerFile skin_markers(const DisplacementTarget& field, std::size_t every) {
    MarkerFile markers;
    markers.au = field.au;
    for (std::size_t i = 0; i < field.rest.size(); i += every) {
        if (field.kinds[i] != PartKind::skin)
            continue;
        markers.rest.push_back(field.rest[i]);
        markers.moved.push_back(field.rest[i] + field.displacement[i]);
    }
    return markers;
}

}  // namespace mien::test

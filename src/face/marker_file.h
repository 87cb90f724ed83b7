#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "face/displacement_target.h"
#include "source/diagnostic.h"

// The seed's measurement method (section 3.2.6.3 of the 2004 report): markers on a subject's face,
// measured at rest and with one AU shown. The file (docs/rigging.md):
//
//   mien-markers 1
//   au 12 both            # the AU shown and its side: left, right or both
//   units mm              # m, cm or mm
//   # name   x y z at rest   x y z with the AU
//   m01  31.5 -41.2 81.0   33.9 -38.8 79.9
//
// Positions are in the model coordinates of the head the rig is fitted on (mien's axes: +X the
// subject's left, +Y up, +Z out of the face), so markers taken on a scan registered to that head,
// or written by mien from a rig (write_marker_file), can be read directly.
namespace mien {

struct MarkerFile {
    int au = 0;
    bool left = true, right = true;
    float metres_per_unit = 0.001f;
    std::vector<std::string> names;
    std::vector<glm::vec3> rest, moved;  // metres
};

struct MarkerFileResult {
    MarkerFile markers;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !has_errors(diagnostics); }
};

MarkerFileResult parse_marker_file(const SourceFilePtr& source);
MarkerFileResult load_marker_file(const std::string& path);

// Writes markers (metres) in the file's format, in `metres_per_unit` units.
void write_marker_file(std::ostream& out, const MarkerFile& markers, const std::string& comment);

// The markers as a (sparse) target.
DisplacementTarget marker_target(const MarkerFile& markers, const std::string& name);

}  // namespace mien

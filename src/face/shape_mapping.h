#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "facs/au_frame.h"
#include "source/diagnostic.h"

// Which of a head's own sculpted shapes (blend shapes, morph targets) make up which AU: data, not
// code, because public mappings disagree (ICT FaceKit's README gives jawOpen as AU27, others as
// AU26). Many-to-many, per side, weighted:
//
//   mien-shape-mapping 1
//   # AU [L|R]: SHAPE [WEIGHT] [SHAPE [WEIGHT] ...]
//   12 L: mouthSmile_L 1.0
//   12 R: mouthSmile_R 1.0
//   28: mouthRollLower 1.0 mouthRollUpper 1.0
//   6 L: cheekSquint_L 1.0 eyeSquint_L 0.3
//
// A line's AU on its side (L: the subject's left, R: the right, none: both, for midline shapes) is
// the weighted sum of its shapes' displacements. A shape may serve several AUs. The same table
// read the other way (shape_weights) drives a head by its own shapes from an AuFrame.
namespace mien {

enum class MappingSide { both, left, right };

struct ShapeLink {
    int au = 0;
    MappingSide side = MappingSide::both;
    std::string shape;
    float weight = 1.0f;
    Span shape_span;  // where the shape's name is written, for messages
    int line = 0;
};

struct ShapeMapping {
    SourceFilePtr source;
    std::vector<ShapeLink> links;  // in file order

    // The AUs the mapping names, ascending, each once.
    std::vector<int> aus() const;
    // The links of one AU, in file order.
    std::vector<const ShapeLink*> links_of(int au) const;
};

struct ShapeMappingResult {
    ShapeMapping mapping;
    std::vector<Diagnostic> diagnostics;  // errors make `mapping` incomplete
    bool ok() const { return !has_errors(diagnostics); }
};

// Parses mapping text; every problem is a Diagnostic located at the offending word.
ShapeMappingResult parse_shape_mapping(const SourceFilePtr& source);
// Reads and parses a mapping file; a missing file is one error naming the path.
ShapeMappingResult load_shape_mapping(const std::string& path);

// The shapes the mapping names that are not among `available`: an error when one of them is a
// near spelling ("did you mean", a typo), else a warning (a preset names shapes a face may lack:
// ICT has no tongueOut), the AUs of such a shape moving without it. `where` says where the shapes
// were looked for ("../shared/faces/ict-facekit/shapes").
std::vector<Diagnostic> check_shape_names(const ShapeMapping& mapping,
                                          const std::vector<std::string>& available,
                                          const std::string& where);

// The key two spellings of one shape name share, so that a mapping written with ICT's and Apple's
// raw names (mouthSmile_L) finds the same shape in a file that spells it as ARKit's API and Live
// Link Face do (mouthSmileLeft, MouthSmileLeft): lower case, without '_', '-', '.' and spaces, a
// final "left"/"right" written "l"/"r".
std::string shape_name_key(std::string_view name);

// For each of the mapping's links, the name among `available` with the same key (the exact name
// first), or "" when none has it.
std::vector<std::string> resolve_shape_names(const ShapeMapping& mapping,
                                             const std::vector<std::string>& available);

// The weight of each shape for a frame: Σ over links of the AU's intensity on the link's side
// (`both`: the larger side) × the link's weight. Shapes that no active AU names are absent.
std::map<std::string, float> shape_weights(const ShapeMapping& mapping, const AuFrame& frame);

}  // namespace mien

#pragma once

#include <span>
#include <string>
#include <string_view>

#include "face/rig_data.h"

// Rig statements written back as text, in the format parse_rig_data() reads (docs/face.md), so a
// fitted rig is a file a person can read, diff and edit like the hand-made one.
namespace mien {

// The word a term's side is written with: left, right, both, or mirror (the left term of a
// mirrored pair).
const char* rig_side_word(const LinearTerm& term);
// A term's radii as `radii RX RY RZ` writes them: one over the root of its precision's diagonal.
glm::vec3 term_radii(const LinearTerm& term);

// One statement, without a newline. A term written `mirror` (LinearTerm::mirrored) prints as one
// `mirror` line; its copy (mirror_copy) prints nothing (an empty string).
std::string rig_statement(const LinearTerm& term);
std::string rig_statement(const JawMotion& motion);
std::string rig_statement(const LidMotion& motion);
std::string rig_statement(const EyeMotion& motion);
std::string rig_statement(const HeadMotion& motion);
std::string rig_statement(const TongueMotion& motion);

// `text` (the file `original` was parsed from) with the statements of `aus` rewritten from
// `fitted`: the k-th statement of an AU in the file takes the numbers of the k-th statement of
// that AU in `fitted` (a fit changes numbers, never the rig's structure, so the order holds).
// Comments, blank lines and every other AU are kept as written. AUs whose statements do not
// correspond one to one are left as they were.
std::string replace_au_statements(std::string_view text, const RigData& original,
                                  const RigData& fitted, std::span<const int> aus);

}  // namespace mien

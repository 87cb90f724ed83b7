#pragma once

#include <future>
#include <optional>
#include <string>
#include <string_view>

#include "cli/arguments.h"
#include "cli/verb.h"
#include "face/face_model.h"
#include "face/face_rig.h"
#include "face/own_shapes.h"
#include "facs/au_frame.h"

// The face a rendering verb shows: mien's default head, or the model given with `--face FILE`
// with the AU rig carried to it by its landmarks (a sidecar file, `--landmarks FILE`, or the
// landmark fit). One place for it, so that every verb that renders takes the same options and
// says the same things about a face it cannot fully move.
namespace mien::cli {

struct ChosenFace {
    FaceModel model;
    std::optional<FaceRig> rig;    // nullopt: no landmarks, the face stays at rest
    std::string name;              // "mien's default head" or the file
    std::string lacking;           // what the rig cannot move on it: "eyeballs, teeth"
    float metres_per_unit = 1.0f;  // of the model's file (1 for the default head)
    // The face's own shapes (its glTF morph targets, or --shapes DIR) bound through a mapping:
    // they move the AUs the mapping covers, the rig the rest (face/own_shapes.h). Only with a rig.
    std::optional<OwnShapes> shapes;

    // The face showing `frame` (at rest without a rig). `pose` is reused between calls.
    void pose_for(const AuFrame& frame, Pose& pose) const;

    // A coarser shadow caster for videos (Renderer::set_shadow_caster): for mien's default head,
    // its light version (HeadDetail::light) and that version's rig, given by
    // HeadsMadeAhead::give_light_caster (only `mien render` asks: it costs a head and a rig).
    // Empty for another head.
    std::optional<FaceModel> caster;
    std::optional<FaceRig> caster_rig;
    // The caster showing `frame`, positions only. `pose` is reused between calls.
    void caster_pose_for(const AuFrame& frame, Pose& pose) const;
};

// mien's default head made ahead on another thread while a verb reads and speaks its script and
// opens its renderer, so that choose_face finds it made (default_head makes it once per
// process); with `light_caster`, its light version and that version's rig too, on a third. Nothing
// is started when the arguments name another face. Destroying it waits for the threads.
class HeadsMadeAhead {
  public:
    HeadsMadeAhead(const Arguments& args, bool light_caster);
    ~HeadsMadeAhead();
    HeadsMadeAhead(const HeadsMadeAhead&) = delete;
    HeadsMadeAhead& operator=(const HeadsMadeAhead&) = delete;

    // Waits for the light version and gives it to `face` as its shadow caster; nothing when it
    // was not asked for (or another face was chosen).
    void give_light_caster(ChosenFace& face);

  private:
    std::future<void> full_, light_;
    std::optional<FaceModel> light_model_;
    std::optional<FaceRig> light_rig_;
};

// The options' help text, for the verbs' usage.
inline constexpr std::string_view kFaceOptionsUsage =
    "  --face FILE         a face model read with Assimp (.ase .obj .gltf .glb .fbx .dae .ply\n"
    "                      ...) instead of mien's default head; the AU rig is carried to it\n"
    "  --landmarks FILE    its landmarks (name x y z per line, docs/face.md) instead of the\n"
    "                      sidecar beside it or the fit\n"
    "  --save-landmarks FILE  write the landmarks used, in the sidecar format\n";

// A verb's usage text with its "%FACE%" line replaced by kFaceOptionsUsage.
std::string with_face_options(std::string_view usage);

// Whether a verb drives the face by its own shapes (every verb that shows a performance) or only
// wants its rig (`mien rig fit`, whose --shapes are the fit's targets).
enum class OwnShapesUse { drive, ignore };

// Reads --face, --landmarks and --save-landmarks, and --shapes and --mapping. Reports what it found
// on context.out and problems with context.report(); nullopt with `exit_code` set when the face
// cannot be had. `expression_shown` says whether the pictures show an expression at all (notes
// about a rig that cannot move are left out of neutral pictures).
std::optional<ChosenFace> choose_face(const Arguments& args, VerbContext& context,
                                      bool expression_shown, int& exit_code,
                                      OwnShapesUse own_shapes = OwnShapesUse::drive);

// The face's own shapes as they load: from its glTF morph targets, or `shapes_dir` beside a
// neutral OBJ; nullopt with no diagnostic for a face that has none (a glTF without targets, an
// OBJ without --shapes), with `note` saying so.
struct FaceShapeSource {
    std::optional<SculptedShapes> shapes;
    std::vector<Diagnostic> diagnostics;
    std::string note;
};
FaceShapeSource load_face_shapes(const std::string& face,
                                 const std::optional<std::string>& shapes_dir,
                                 float metres_per_unit);

}  // namespace mien::cli

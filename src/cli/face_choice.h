#pragma once

#include <future>
#include <optional>
#include <string>
#include <string_view>

#include "cli/arguments.h"
#include "cli/verb.h"
#include "face/face_model.h"
#include "face/face_rig.h"
#include "facs/au_frame.h"

// The face a rendering verb shows: mien's default head, or the model given with `--face FILE`
// with the AU rig carried to it by its landmarks (a sidecar file, `--landmarks FILE`, or the
// landmark fit). One place for it, so that every verb that renders takes the same options and
// says the same things about a face it cannot fully move.
namespace mien::cli {

struct ChosenFace {
    FaceModel model;
    std::optional<FaceRig> rig;  // nullopt: no landmarks, the face stays at rest
    std::string name;            // "mien's default head" or the file
    std::string lacking;         // what the rig cannot move on it: "eyeballs, teeth"

    // The face showing `frame` (at rest without a rig). `pose` is reused between calls.
    void pose_for(const AuFrame& frame, Pose& pose) const;

    bool is_default_head = false;
    // A coarser shadow caster for videos (Renderer::set_shadow_caster): for mien's default head,
    // its light version (HeadDetail::light) and that version's rig, made by add_light_caster()
    // (only `mien render` asks: it costs a head and a rig). Empty for another head.
    std::optional<FaceModel> caster;
    std::optional<FaceRig> caster_rig;
    void add_light_caster();
    // The caster showing `frame`, positions only. `pose` is reused between calls.
    void caster_pose_for(const AuFrame& frame, Pose& pose) const;
};

// mien's default head, and with `light_version` its light one too, made ahead on other threads
// while a verb reads and speaks its script and opens its renderer, so that choose_face and
// add_light_caster find them made (they are made once per process: default_head). Nothing is
// started when the arguments name another face. Destroying it waits for the threads.
class HeadsMadeAhead {
  public:
    HeadsMadeAhead(const Arguments& args, bool light_version);
    ~HeadsMadeAhead();
    HeadsMadeAhead(const HeadsMadeAhead&) = delete;
    HeadsMadeAhead& operator=(const HeadsMadeAhead&) = delete;

  private:
    std::future<void> full_, light_;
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

// Reads --face, --landmarks and --save-landmarks. Reports what it found on context.out and
// problems on context.err (prefixed with "mien VERB: "); nullopt with `exit_code` set when the
// face cannot be had. `expression_shown` says whether the pictures show an expression at all
// (notes about a rig that cannot move are left out of neutral pictures).
std::optional<ChosenFace> choose_face(const Arguments& args, VerbContext& context,
                                      std::string_view verb, bool expression_shown, int& exit_code);

}  // namespace mien::cli

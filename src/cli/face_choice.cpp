#include "cli/face_choice.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <glm/geometric.hpp>

#include "cli/output_option.h"
#include "face/default_head.h"
#include "face/face_rig_deform.h"
#include "face/gltf_shapes.h"
#include "face/landmark_file.h"
#include "face/landmark_fit.h"
#include "face/mapping_presets.h"
#include "face/model_import.h"
#include "face/painted_brows.h"
#include "face/rig_data.h"
#include "source/path_policy.h"

namespace mien::cli {

std::string with_face_options(std::string_view usage) {
    std::string text(usage);
    const std::size_t at = text.find("%FACE%\n");
    if (at != std::string::npos)
        text.replace(at, 7, kFaceOptionsUsage);
    return text;
}

void ChosenFace::pose_for(const AuFrame& frame, Pose& pose) const {
    if (!rig) {
        if (pose.positions.size() != model.parts.size())
            pose = rest_pose(model);
        return;
    }
    if (pose.positions.size() != rig->rest_positions.size())
        pose = make_pose(*rig);
    if (shapes)
        deform_with_own_shapes(*rig, *shapes, frame, pose);
    else
        deform(*rig, frame, pose);
}

FaceShapeSource load_face_shapes(const std::string& face,
                                 const std::optional<std::string>& shapes_dir,
                                 float metres_per_unit) {
    FaceShapeSource out;
    SculptedShapesLoad load;
    if (shapes_dir) {
        load = load_sculpted_shapes(face, *shapes_dir, metres_per_unit);
    } else if (is_gltf_path(face)) {
        load = load_gltf_shapes(face, metres_per_unit);
        // A glTF without targets is a face like any other: the rig moves it.
        if (!load.ok() && load.diagnostics.size() == 1 &&
            load.diagnostics[0].message == "the face model has no morph targets") {
            out.note = "it has no morph targets of its own";
            return out;
        }
    } else {
        return out;
    }
    out.diagnostics = std::move(load.diagnostics);
    out.shapes = std::move(load.shapes);
    return out;
}

namespace {

// Binds the face's own shapes through --mapping or the preset their names match; false when the
// verb must stop (an error was reported).
bool bind_face_shapes(const Arguments& args, VerbContext& context, ChosenFace& chosen,
                      int& exit_code) {
    const std::string& face = chosen.name;
    const auto mapping_file = args.value("--mapping");
    FaceShapeSource source = load_face_shapes(face, args.value("--shapes"), chosen.metres_per_unit);
    context.err << format_diagnostics(source.diagnostics, {context.colour, true});
    if (has_errors(source.diagnostics)) {
        exit_code = kExitInputErrors;
        return false;
    }
    if (!source.shapes) {
        if (mapping_file) {
            context.report() << "--mapping drives a face's own shapes, and " << face << " has none"
                             << (source.note.empty() ? "" : " (" + source.note + ")")
                             << "; give a glTF with morph targets, or --shapes DIR\n";
            exit_code = kExitUsage;
            return false;
        }
        return true;
    }
    const std::vector<std::string> names = source.shapes->names();
    ShapeMapping mapping;
    std::string mapping_name;
    if (mapping_file) {
        ShapeMappingResult loaded = load_shape_mapping(*mapping_file);
        context.err << format_diagnostics(loaded.diagnostics, {context.colour, true});
        if (!loaded.ok()) {
            exit_code = kExitInputErrors;
            return false;
        }
        mapping = std::move(loaded.mapping);
        mapping_name = *mapping_file;
    } else {
        const std::optional<PresetMatch> preset = choose_mapping_preset(names);
        if (!preset) {
            const std::vector<PresetMatch> all = match_mapping_presets(names);
            context.report() << "note: the " << names.size() << " shapes of " << face
                             << " match no mapping preset";
            if (!all.empty())
                context.err << " (best: " << all.front().name << ", " << all.front().matched
                            << " of its " << all.front().total << " names)";
            context.err << "; give --mapping FILE to drive the face by them. The rig moves it.\n";
            return true;
        }
        mapping = *mapping_preset(preset->name);
        mapping_name = preset->name + " (" + std::to_string(preset->matched) + " of its " +
                       std::to_string(preset->total) + " names)";
    }
    if (!chosen.rig)
        return true;  // the face stays at rest, as the note said
    OwnShapesBinding bound = bind_own_shapes(chosen.model, *source.shapes, mapping, mapping_name,
                                             mapping_file.has_value());
    context.err << format_diagnostics(bound.diagnostics, {context.colour, true});
    if (!bound.ok()) {
        exit_code = kExitInputErrors;
        return false;
    }
    chosen.shapes = std::move(bound.shapes);
    context.out << "shapes: " << names.size() << " of its own, mapping " << mapping_name << "; "
                << describe_au_drivers(au_drivers(&*chosen.rig, &*chosen.shapes)) << "\n";
    return true;
}

}  // namespace

HeadsMadeAhead::HeadsMadeAhead(const Arguments& args, bool light_caster) {
    if (args.value("--face"))
        return;
    full_ = std::async(std::launch::async, [] {
        default_rig_data();
        default_head();
    });
    if (light_caster) {
        light_ = std::async(std::launch::async, [this] {
            const DefaultHead& light = default_head(HeadDetail::light);
            light_model_ = light.model;
            light_rig_ = FaceRig::build(light.model, light.landmarks, default_rig_data().data);
        });
    }
}

HeadsMadeAhead::~HeadsMadeAhead() {
    if (full_.valid())
        full_.wait();
    if (light_.valid())
        light_.wait();
}

void HeadsMadeAhead::give_light_caster(ChosenFace& face) {
    if (!light_.valid())
        return;
    light_.get();
    face.caster = std::move(light_model_);
    face.caster_rig = std::move(light_rig_);
}

void ChosenFace::caster_pose_for(const AuFrame& frame, Pose& pose) const {
    if (!caster_rig)
        return;
    if (pose.positions.size() != caster_rig->rest_positions.size())
        pose = make_pose(*caster_rig);
    deform_positions(*caster_rig, frame, pose);
}

std::optional<ChosenFace> choose_face(const Arguments& args, VerbContext& context,
                                      bool expression_shown, int& exit_code,
                                      OwnShapesUse own_shapes) {
    const RigDataResult& rig_data = default_rig_data();
    if (!rig_data.ok()) {
        context.err << format_diagnostics(rig_data.diagnostics, {context.colour, true});
        exit_code = kExitInputErrors;
        return std::nullopt;
    }
    ChosenFace chosen;
    const auto face = args.value("--face");
    if (own_shapes == OwnShapesUse::drive && !face &&
        (args.value("--shapes") || args.value("--mapping"))) {
        context.report() << "--shapes and --mapping drive an imported face by its own shapes; "
                            "give the face with --face FILE\n";
        exit_code = kExitUsage;
        return std::nullopt;
    }
    if (!face) {
        const DefaultHead& head = default_head();
        chosen.model = head.model;
        chosen.rig = FaceRig::build(head.model, head.landmarks, rig_data.data);
        chosen.name = "mien's default head";
        return chosen;
    }

    ModelImport import = import_face_model(*face);
    context.err << format_diagnostics(import.diagnostics, {context.colour, false});
    if (!import.ok()) {
        // A file that was read but is no face is an input error; one that could not be read is not.
        exit_code = path_status(*face).kind == PathKind::file ? kExitInputErrors : kExitIo;
        return std::nullopt;
    }
    chosen.model = std::move(*import.model);
    chosen.name = *face;
    chosen.metres_per_unit = import.report.metres_per_unit;
    context.out << "face: " << *face << ": " << chosen.model.parts.size() << " parts, "
                << chosen.model.triangle_count()
                << " triangles, 1 unit = " << import.report.metres_per_unit << " m ("
                << unit_source_name(import.report.unit_source) << ")\n";
    const FaceLandmarkSource found = landmarks_for_face(
        chosen.model, *face, import.report.metres_per_unit, args.value("--landmarks"));
    context.err << format_diagnostics(found.diagnostics, {context.colour, true});
    if (found.sidecar_failed) {
        exit_code = kExitInputErrors;
        return std::nullopt;
    }
    if (!found.landmarks) {
        // Without landmarks the rig has nowhere to go: the face is shown as modelled, and we
        // say so instead of pretending.
        if (expression_shown) {
            context.report() << "note: no landmarks for this face, so the AU rig cannot be carried "
                                "to it (nor its own shapes driven); it is shown at rest\n";
        }
        // Its shapes and mapping are still read, so that their mistakes are told.
        if (own_shapes == OwnShapesUse::drive &&
            !bind_face_shapes(args, context, chosen, exit_code))
            return std::nullopt;
        return chosen;
    }
    context.out << "landmarks: ";
    if (found.from_sidecar > 0) {
        context.out << found.from_sidecar << " from " << found.sidecar_path
                    << (found.fit ? ", the rest " : "");
    }
    if (found.fit) {
        context.out << "fitted (mien's head on this one: " << std::fixed << std::setprecision(1)
                    << found.fit->rms_distance * 1000.0f << " mm rms over " << std::setprecision(0)
                    << found.fit->inlier_share * 100.0f << " % of the face)" << std::defaultfloat
                    << std::setprecision(6);
    }
    context.out << "\n";
    if (const auto save = args.value("--save-landmarks")) {
        std::ostringstream text;
        write_landmark_file(text, *found.landmarks, import.report.metres_per_unit,
                            "landmarks of " + *face + " for mien");
        if (auto failure = write_file_atomically(*save, text.str(), read_output_options(args))) {
            context.report() << *failure << '\n';
            exit_code = kExitIo;
            return std::nullopt;
        }
        context.out << "wrote " << *save << " (" << kLandmarkCount << " landmarks)\n";
    }
    // mien reads no textures, so an imported head shows no brows of its own: mien paints its
    // brows where the landmarks put them (mien's drawing, not the model's), or AU1, AU2 and AU4
    // would hardly show.
    const FaceLandmarks& l = *found.landmarks;
    chosen.model.brows = painted_brows(
        l, glm::distance(l[Landmark::eye_centre_left], l[Landmark::eye_centre_right]));
    chosen.rig = FaceRig::build(chosen.model, *found.landmarks, rig_data.data);
    // The rig moves what the model has; say what it lacks, so a shut mouth without teeth or
    // eyes that do not turn are not taken for faults.
    auto lacks = [&](bool absent, const char* what) {
        if (absent)
            chosen.lacking += std::string(chosen.lacking.empty() ? "" : ", ") + what;
    };
    lacks(chosen.rig->eyes[0].part < 0 || chosen.rig->eyes[1].part < 0, "eyeballs");
    lacks(std::none_of(chosen.model.parts.begin(), chosen.model.parts.end(),
                       [](const MeshPart& p) {
                           return p.kind == PartKind::teeth_upper ||
                                  p.kind == PartKind::teeth_lower;
                       }),
          "teeth");
    lacks(chosen.rig->tongue_part < 0, "tongue");
    if (!chosen.lacking.empty() && expression_shown) {
        context.report() << "note: this face has no " << chosen.lacking
                         << "; the rig moves its skin only (and what it has)\n";
    }
    if (own_shapes == OwnShapesUse::drive && !bind_face_shapes(args, context, chosen, exit_code))
        return std::nullopt;
    return chosen;
}

}  // namespace mien::cli

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

#include "cli/arguments.h"
#include "cli/face_choice.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/verb_list.h"
#include "face/data_file.h"
#include "face/displacement_target.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/landmark_fit.h"
#include "face/marker_file.h"
#include "face/model_import.h"
#include "face/point_grid.h"
#include "face/rig_data.h"
#include "face/rig_fit.h"
#include "face/rig_fit_report.h"
#include "face/rig_lint.h"
#include "face/rig_writer.h"
#include "face/sculpted_shapes.h"
#include "face/shape_mapping.h"
#include "facs/action_unit.h"
#include "files/output_file.h"
#include "source/limits.h"

#if MIEN_HAVE_GRAPHICS
#include "render/camera.h"
#include "render/headless_renderer.h"
#include "render/image.h"
#include "render/lights.h"
#endif

namespace mien::cli {
namespace {

const VerbCommandLine& rig_fit_command_line() {
    static const VerbCommandLine command{VerbOptions{
        "rig fit",
        "TARGET",
        option_names({"--shapes", "--mapping", "--shapes-face", "--markers", "--target-rig",
                      "--face", "--landmarks", "--save-landmarks", "--rig", "--aus", "--output",
                      "--report", "--pictures", "--no-gradient", "--robust", "--no-clobber"},
                     {}),
        "Fits the AU rig's parameters per AU (psi: angles and their gradient; phi: centre, radii,\n"
        "scale; the jaw's, lids' and eyes' amounts) to a measured displacement field, by least\n"
        "squares (Ceres), and writes the fitted rig (docs/rigging.md). TARGET is one of\n"
        "--shapes DIR --mapping FILE, --markers FILE or --target-rig FILE.",
    }};
    return command;
}

const VerbCommandLine& rig_check_command_line() {
    static const VerbCommandLine command{VerbOptions{
        "rig check",
        "RIG.txt",
        option_names({"--json"}, {}),
        "Reads a rig file and reports every bad line with file:line:col and a hint, then what\n"
        "parses but is probably not meant (a term that moves nothing, a centre outside the face,\n"
        "a one-sided term on the other side, two motions of one kind for an AU, which add) and\n"
        "the AUs it leaves unmoved. Exit 0 without errors, 1 with errors, 3 when the file cannot\n"
        "be read.",
    }};
    return command;
}

const std::string& usage() {
    static const std::string text =
        rig_fit_command_line().help + "\n" + rig_check_command_line().help;
    return text;
}

bool parse_au_list(const std::string& text, std::vector<int>& aus) {
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ',')) {
        int au = 0;
        if (!parse_count(item, 1, 99, au) || !find_au(au))
            return false;
        aus.push_back(au);
    }
    return !aus.empty();
}

struct Targets {
    std::vector<DisplacementTarget> list;
};

// The head a shape set belongs to, with a rig on it for its landmarks' frame.
struct SourceHead {
    FaceModel model;
    FaceRig rig;
    float metres_per_unit = 1.0f;
};

std::optional<SourceHead> source_head(const std::string& path, VerbContext& context) {
    ModelImport import = import_face_model(path);
    context.err << format_diagnostics(import.diagnostics, {context.colour, false});
    if (!import.ok())
        return std::nullopt;
    const FaceLandmarkSource found =
        landmarks_for_face(*import.model, path, import.report.metres_per_unit, std::nullopt);
    context.err << format_diagnostics(found.diagnostics, {context.colour, true});
    if (!found.landmarks) {
        context.report() << "no landmarks for '" << path << "', so its shapes cannot be carried\n";
        return std::nullopt;
    }
    SourceHead head{std::move(*import.model), {}, import.report.metres_per_unit};
    head.rig = FaceRig::build(head.model, *found.landmarks, default_rig_data().data);
    return head;
}

#if MIEN_HAVE_GRAPHICS
// The target laid on the head's own vertices (the points that coincide with one), for a picture.
Pose target_pose(const FaceRig& rig, const DisplacementTarget& target) {
    Pose pose = make_pose(rig);
    std::vector<glm::vec3> points;
    std::vector<std::pair<std::size_t, std::size_t>> where;
    for (std::size_t p = 0; p < rig.rest_positions.size(); ++p)
        for (std::size_t i = 0; i < rig.rest_positions[p].size(); ++i) {
            points.push_back(rig.rest_positions[p][i]);
            where.emplace_back(p, i);
        }
    const PointGrid grid(std::move(points));
    for (std::size_t k = 0; k < target.rest.size(); ++k) {
        const std::int64_t v = grid.nearest(target.rest[k], 1e-4f);
        if (v < 0)
            continue;
        const auto [p, i] = where[static_cast<std::size_t>(v)];
        pose.positions[p][i] = rig.rest_positions[p][i] + target.displacement[k];
    }
    update_normals(rig, pose);
    return pose;
}

Image beside(const Image& a, const Image& b) {
    Image out(a.width + b.width, std::max(a.height, b.height));
    for (int y = 0; y < a.height; ++y)
        std::copy(a.pixel(0, y), a.pixel(0, y) + a.width * 4, out.pixel(0, y));
    for (int y = 0; y < b.height; ++y)
        std::copy(b.pixel(0, y), b.pixel(0, y) + b.width * 4, out.pixel(a.width, y));
    return out;
}
#endif

int run_fit(VerbContext& context, const Arguments& args) {
    const int given = static_cast<int>(args.value("--shapes").has_value()) +
                      static_cast<int>(args.value("--markers").has_value()) +
                      static_cast<int>(args.value("--target-rig").has_value());
    if (given != 1) {
        context.report() << "give one target: --shapes DIR --mapping FILE, --markers FILE "
                            "or --target-rig FILE\n";
        return kExitUsage;
    }
    if (args.value("--shapes") && !args.value("--mapping")) {
        context.report() << "--shapes needs --mapping FILE (presets: assets/mappings/)\n";
        return kExitUsage;
    }
    std::vector<int> only;
    if (const auto list = args.value("--aus"); list && !parse_au_list(*list, only)) {
        context.report() << "--aus wants AU numbers separated by commas (12,6,4), not '" << *list
                         << "'\n";
        return kExitUsage;
    }
    auto wanted = [&](int au) {
        return only.empty() || std::find(only.begin(), only.end(), au) != only.end();
    };

    // The start rig: its data and its text, which the output keeps apart from the numbers.
    RigDataResult start = default_rig_data();
    std::string start_text(default_rig_text());
    if (const auto path = args.value("--rig")) {
        // Read once: the parse and the text the output keeps come from the same bytes.
        start = {};
        if (const SourceFilePtr source =
                read_data_file(*path, input_limits::kRig, "rig file", start.diagnostics)) {
            start = parse_rig_data(source);
            start_text = std::string(source->text());
        }
    }
    context.err << format_diagnostics(start.diagnostics, {context.colour, true});
    if (!start.ok())
        return kExitInputErrors;

    int exit_code = kExitOk;
    std::optional<ChosenFace> face =
        choose_face(args, context, true, exit_code, OwnShapesUse::ignore);
    if (!face)
        return exit_code;
    if (!face->rig) {
        context.report() << "'" << face->name << "' has no landmarks; give them with "
                         << "--landmarks FILE\n";
        return kExitInputErrors;
    }
    const FaceRig rig = FaceRig::build(face->model, face->rig->landmarks, start.data);

    Targets targets;
    const auto t0 = std::chrono::steady_clock::now();
    if (const auto dir = args.value("--shapes")) {
        const ShapeMappingResult mapping = load_shape_mapping(*args.value("--mapping"));
        context.err << format_diagnostics(mapping.diagnostics, {context.colour, true});
        if (!mapping.ok())
            return kExitInputErrors;
        const std::string shapes_face =
            args.value("--shapes-face").value_or(args.value("--face").value_or(std::string()));
        if (shapes_face.empty()) {
            context.report() << "whose shapes are these? give --shapes-face FILE (the "
                                "neutral mesh the shapes displace)\n";
            return kExitUsage;
        }
        const bool same_head = shapes_face == args.value("--face").value_or(std::string());
        std::optional<SourceHead> source;
        float metres_per_unit = face->metres_per_unit;
        if (!same_head) {
            source = source_head(shapes_face, context);
            if (!source)
                return kExitInputErrors;
            metres_per_unit = source->metres_per_unit;
        }
        const SculptedShapesLoad shapes = load_sculpted_shapes(shapes_face, *dir, metres_per_unit);
        context.err << format_diagnostics(shapes.diagnostics, {context.colour, true});
        if (!shapes.ok())
            return kExitInputErrors;
        const std::vector<Diagnostic> names =
            check_shape_names(mapping.mapping, shapes.shapes->names(), *dir);
        context.err << format_diagnostics(names, {context.colour, true});
        if (has_errors(names))
            return kExitInputErrors;
        for (int au : mapping.mapping.aus()) {
            if (!wanted(au))
                continue;
            const auto links = mapping.mapping.links_of(au);
            if (std::none_of(links.begin(), links.end(), [&](const ShapeLink* l) {
                    return shapes.shapes->shapes.count(l->shape) > 0;
                })) {
                context.out << "AU" << au << ": none of its shapes is here, not fitted\n";
                continue;
            }
            DisplacementTarget target = shapes_target(mapping.mapping, *shapes.shapes, au);
            if (source) {
                match_target_kinds(target, source->rig, 5e-4f);
                target = carry_target(target, source->rig, rig);
            }
            targets.list.push_back(std::move(target));
        }
        context.out << "targets: " << targets.list.size() << " AUs from "
                    << shapes.shapes->shapes.size() << " shapes of " << shapes_face
                    << (same_head ? "" : ", carried to " + face->name) << "\n";
    } else if (const auto path = args.value("--markers")) {
        const MarkerFileResult markers = load_marker_file(*path);
        context.err << format_diagnostics(markers.diagnostics, {context.colour, true});
        if (!markers.ok())
            return kExitInputErrors;
        targets.list.push_back(marker_target(markers.markers, *path));
    } else if (const auto rig_path = args.value("--target-rig")) {
        const RigDataResult other = load_rig_data(*rig_path);
        context.err << format_diagnostics(other.diagnostics, {context.colour, true});
        if (!other.ok())
            return kExitInputErrors;
        const FaceRig other_rig = FaceRig::build(face->model, face->rig->landmarks, other.data);
        for (const ActionUnit& au : au_catalogue()) {
            if (!wanted(au.number))
                continue;
            DisplacementTarget t = rig_target(rig, other_rig, au.number);
            t.source = *rig_path;
            targets.list.push_back(std::move(t));
        }
    }
    const auto t1 = std::chrono::steady_clock::now();

    RigFitOptions fit_options;
    fit_options.fit_gradient = !args.has("--no-gradient");
    if (const auto k = args.value("--robust")) {
        if (!finite_float(*k, fit_options.robust_scale) || !(fit_options.robust_scale >= 0.0f)) {
            context.report() << "--robust wants a number, 0 or more, not '" << *k << "'\n";
            return kExitUsage;
        }
    }
    RigData fitted = start.data;
    std::vector<FitReportRow> rows;
    std::vector<const DisplacementTarget*> row_targets;  // rows[k]'s target (some are skipped)
    std::vector<int> fitted_aus;
    for (const DisplacementTarget& target : targets.list) {
        const auto a = std::chrono::steady_clock::now();
        AuFit fit = fit_au(rig, target, fit_options);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
        const AuFitReport& r = fit.report;
        if (r.moving == 0 && targets.list.size() > 1 && args.value("--target-rig"))
            continue;  // another rig's AUs that do not move this head: nothing to say
        context.out << "AU" << r.au << ": ";
        if (r.fitted_anything) {
            context.out << std::fixed << std::setprecision(2) << "cos " << r.start.direction_cosine
                        << " -> " << r.fitted.direction_cosine << ", magnitude "
                        << r.start.magnitude_ratio << " -> " << r.fitted.magnitude_ratio
                        << ", residual " << r.fitted.residual_rms_mm << " mm of " << r.target_rms_mm
                        << ", " << r.points << " points, " << r.iterations << " iterations"
                        << (r.converged ? "" : " (not converged)") << ", " << std::setprecision(1)
                        << seconds << " s" << std::defaultfloat << std::setprecision(6) << "\n";
            fitted = with_au_from(fitted, fit.data, r.au);
            fitted_aus.push_back(r.au);
        } else {
            context.out << "not fitted: " << r.note << "\n";
        }
        rows.push_back({r, {}});
        row_targets.push_back(&target);
    }
    const auto t2 = std::chrono::steady_clock::now();
    context.out << std::fixed << std::setprecision(1) << "fitted " << fitted_aus.size()
                << " AUs in " << std::chrono::duration<double>(t2 - t1).count()
                << " s (targets read in " << std::chrono::duration<double>(t1 - t0).count()
                << " s)\n"
                << std::defaultfloat << std::setprecision(6);

    if (const auto out_path = args.value("--output")) {
        if (const auto failure = write_file_atomically(
                *out_path, replace_au_statements(start_text, start.data, fitted, fitted_aus),
                read_output_options(args))) {
            context.report() << "cannot write '" << *out_path << "': " << *failure << "\n";
            return kExitIo;
        }
        context.out << "wrote " << *out_path << "\n";
    }
    if (const auto report_path = args.value("--report")) {
        const std::filesystem::path report(*report_path);
        std::string pictures_dir =
            args.value("--pictures").value_or((report.parent_path() / "fit-images").string());
#if MIEN_HAVE_GRAPHICS
        if (pictures_dir != "none") {
            std::vector<Diagnostic> diagnostics;
            auto renderer = HeadlessRenderer::create(diagnostics);
            if (!renderer) {
                context.report() << "no offscreen OpenGL context: the report has no "
                                    "pictures\n";
            } else if (std::error_code made;
                       !std::filesystem::create_directories(pictures_dir, made) && made) {
                context.report() << "cannot make '" << pictures_dir << "': " << made.message()
                                 << "; the report has no pictures\n";
            } else {
                renderer->set_model(face->model);
                const FaceRig fitted_rig =
                    FaceRig::build(face->model, face->rig->landmarks, fitted);
                // A close-up of the face, from the brows to the chin: what AUs move.
                Bounds bounds;
                for (std::size_t l = 0; l < kLandmarkCount; ++l) {
                    const auto which = static_cast<Landmark>(l);
                    if (which != Landmark::jaw_pivot && which != Landmark::head_pivot)
                        bounds.add(rig.landmarks[which]);
                }
                const float reach = 0.45f * rig.frame.scale;
                bounds.min -= glm::vec3(reach, reach, 0.0f);
                bounds.max += glm::vec3(reach, 0.6f * reach, 0.0f);
                const Camera camera = frame_view(bounds, ViewPreset::front, 1.0f, 0.02f);
                StillOptions still;
                still.width = still.height = 400;
                for (std::size_t k = 0; k < rows.size(); ++k) {
                    const DisplacementTarget& target = *row_targets[k];
                    if (!rows[k].fit.fitted_anything || !target.dense)
                        continue;
                    renderer->set_pose(target_pose(rig, target));
                    const Image left = renderer->render(still, camera, studio_lights(camera));
                    AuFrame frame;
                    if (target.left)
                        frame.set(target.au, Side::left, 1.0f);
                    if (target.right)
                        frame.set(target.au, Side::right, 1.0f);
                    if (!find_au(target.au)->can_be_unilateral)
                        frame.set(target.au, Side::both, 1.0f);
                    Pose pose = make_pose(fitted_rig);
                    deform(fitted_rig, frame, pose);
                    renderer->set_pose(pose);
                    const Image right = renderer->render(still, camera, studio_lights(camera));
                    const std::string name = "au" + std::to_string(target.au) + ".png";
                    std::string error;
                    if (!left.empty() && !right.empty() &&
                        write_png(beside(left, right), pictures_dir + "/" + name, error)) {
                        rows[k].picture =
                            (std::filesystem::path(pictures_dir)
                                 .lexically_relative(
                                     report.parent_path().empty() ? "." : report.parent_path()) /
                             name)
                                .string();
                    }
                }
            }
        }
#else
        (void)pictures_dir;
#endif
        std::ostringstream report_text;
        write_fit_report(report_text, "Rig fit: " + face->name, rows);
        if (const auto failure = write_file_atomically(*report_path, std::move(report_text).str(),
                                                       read_output_options(args))) {
            context.report() << "cannot write '" << *report_path << "': " << *failure << "\n";
            return kExitIo;
        }
        context.out << "wrote " << *report_path << "\n";
    }
    return kExitOk;
}

// `rig check`: the parser's errors, then the linter's warnings and note, as `lexicon check`
// prints them.
int run_check(VerbContext& context, const Arguments& args) {
    if (args.positional.size() != 1) {
        context.report() << "give one rig file\n" << rig_check_command_line().help;
        return kExitUsage;
    }
    const std::string& path = args.positional[0];
    std::vector<Diagnostic> diagnostics;
    const SourceFilePtr source = read_data_file(path, input_limits::kRig, "rig file", diagnostics);
    RigDataResult parsed;
    if (source) {
        parsed = parse_rig_data(source);
        diagnostics = parsed.diagnostics;
        if (parsed.ok()) {
            for (Diagnostic& d : lint_rig_data(parsed.data, source))
                diagnostics.push_back(std::move(d));
        }
    }
    const int errors = count_severity(diagnostics, Severity::error);
    const int warnings = count_severity(diagnostics, Severity::warning);
    if (args.has("--json")) {
        context.out << diagnostics_to_json(diagnostics) << '\n';
    } else {
        context.err << format_diagnostics(diagnostics, {context.colour, true});
        if (source) {
            std::size_t motions = parsed.data.jaw.size() + parsed.data.lids.size() +
                                  parsed.data.eyes.size() + parsed.data.head.size() +
                                  parsed.data.tongue.size();
            const std::size_t terms = parsed.data.terms.size();
            context.out << path << ": " << terms
                        << (terms == 1 ? " linear term, " : " linear terms, ") << motions
                        << (motions == 1 ? " non-linear motion; " : " non-linear motions; ");
        }
        context.out << errors << (errors == 1 ? " error, " : " errors, ") << warnings
                    << (warnings == 1 ? " warning" : " warnings") << '\n';
    }
    if (!source)
        return kExitIo;
    return errors > 0 ? kExitInputErrors : kExitOk;
}

int run_rig(VerbContext& context) {
    if (context.args.empty() || (context.args[0] != "fit" && context.args[0] != "check")) {
        context.report() << "the subcommands are 'fit' and 'check'\n" << usage();
        return kExitUsage;
    }
    const bool check = context.args[0] == "check";
    context.verb = check ? "rig check" : "rig fit";
    std::string error;
    const std::vector<std::string> rest(context.args.begin() + 1, context.args.end());
    const auto args = parse_arguments(
        rest, check ? rig_check_command_line().specs : rig_fit_command_line().specs, error);
    if (!args) {
        context.report() << error << '\n';
        return kExitUsage;
    }
    return check ? run_check(context, *args) : run_fit(context, *args);
}

}  // namespace

const Verb& rig_verb() {
    static const VerbOptions* const sub_commands[] = {&rig_fit_command_line().options,
                                                      &rig_check_command_line().options};
    static const Verb verb{"rig",
                           "fit the AU rig to measured displacements (sculpted shapes, "
                           "markers, another rig); check a rig file",
                           usage(),
                           run_rig,
                           nullptr,
                           sub_commands};
    return verb;
}

}  // namespace mien::cli

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <string>

#include "cli/arguments.h"
#include "cli/face_choice.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/verb_arguments.h"
#include "cli/verb_list.h"
#include "cli/view_option.h"
#include "face/default_head.h"
#include "face/face_model.h"
#include "face/face_rig.h"
#include "face/gaze.h"
#include "face/landmark_fit.h"
#include "face/model_import.h"
#include "face/rig_data.h"
#include "facs/au_frame.h"
#include "facs/facs_code.h"
#include "facs/facs_diagnostics.h"
#include "lexicon/lexicon.h"
#include "source/closest_names.h"

#if MIEN_HAVE_GRAPHICS
#include "render/camera.h"
#include "render/headless_renderer.h"
#include "render/image.h"
#endif

namespace mien::cli {

const VerbCommandLine& pose_command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "pose",
        "CODE|NAME",
        option_names({"--output", "--size", "--samples", "--supersample", "--gaze"},
                     {OptionGroup::view, OptionGroup::face, OptionGroup::output}),
        "Renders a still of the face showing an expression, without a display (offscreen EGL).\n"
        "CODE is a FACS code (6+12, 1+2+5B+26, R12A); NAME is a dictionary entry (smile) or one "
        "of\n"
        "its symbols. 'neutral' shows the face at rest.\n",
    }};
    return verb;
}

namespace {

// The AU frame the words ask for: a FACS code, "neutral", or a dictionary entry's AUs.
bool frame_for(const std::string& text, VerbContext& context, AuFrame& frame,
               std::string& description) {
    if (text == "neutral") {
        description = "neutral";
        return true;
    }
    if (looks_like_facs_code(text)) {
        const FacsCode code = parse_facs_code(text);
        std::vector<Diagnostic> diagnostics;
        append_facs_diagnostics(code, make_source("<code>", text), 0, diagnostics);
        context.err << format_diagnostics(diagnostics, {context.colour, true});
        if (!code.ok())
            return false;
        frame = frame_from_activations(code.activations);
        description = format_facs_code(code.activations);
        return true;
    }
    const LexiconLoad load = load_lexicon_directory(default_lexicon_directory());
    const LexiconEntry* entry = load.lexicon.find(text);
    if (!entry) {
        context.err << format_diagnostics(load.diagnostics, {context.colour, true});
        context.report() << "'" << text << "' is neither a FACS code nor a dictionary entry";
        const std::string suggestion = did_you_mean(closest_names(text, load.lexicon.names()));
        if (!suggestion.empty())
            context.err << "; " << suggestion;
        context.err << "\nRun 'mien aus' for the action units";
        context.err << (load.lexicon.entries().empty() ? ".\n"
                                                       : " or 'mien lexicon' for the entries.\n");
        return false;
    }
    frame = frame_from_activations(entry->aus);
    description = entry->name + " (" + format_facs_code(entry->aus) + ")";
    return true;
}

}  // namespace

int run_pose(VerbContext& context) {
    const auto args = read_arguments(context, pose_command_line());
    if (!args)
        return kExitUsage;
    if (args->positional.empty())
        return usage_problem(context, pose_command_line(),
                             "give a FACS code or a dictionary name (or 'neutral')");
    const std::string text = joined_operands(*args);

    const std::string output = args->value("--output").value_or("pose.png");
    int width = 800, height = 800, samples = 4, supersample = 2;
    if (!read_picture_size(*args, context, width, height) ||
        !read_count_option(*args, context, "--samples", 1, 64, samples) ||
        !read_count_option(*args, context, "--supersample", 1, 4, supersample))
        return kExitUsage;
#if MIEN_HAVE_GRAPHICS
    ViewPreset view = ViewPreset::front;
    if (!read_view_option(*args, context, view))
        return kExitUsage;
#endif
    const std::string gaze = args->value("--gaze").value_or("camera");
    if (gaze != "camera" && gaze != "ahead") {
        context.report() << "--gaze wants camera or ahead, not '" << gaze << "'\n";
        return kExitUsage;
    }

    AuFrame frame;
    std::string description;
    if (!frame_for(text, context, frame, description))
        return kExitInputErrors;
#if !MIEN_HAVE_GRAPHICS
    context.report() << "this mien was built without graphics (MIEN_BUILD_RENDERER=OFF), so "
                        "it cannot render; configure with -DMIEN_BUILD_RENDERER=ON\n";
    return kExitUnavailable;
#else

    int exit_code = kExitOk;
    const std::optional<ChosenFace> face =
        choose_face(*args, context, !frame.is_neutral(), exit_code);
    if (!face)
        return exit_code;
    const FaceModel* model = &face->model;
    const std::string& face_name = face->name;
    Pose pose;
    AuFrame shown = frame;
    if (face->rig && gaze == "camera")
        look_toward(*face->rig, towards_camera(view), shown);
    face->pose_for(shown, pose);

    std::vector<Diagnostic> diagnostics;
    auto renderer = HeadlessRenderer::create(diagnostics);
    if (!renderer) {
        context.err << format_diagnostics(diagnostics, {context.colour, false});
        return kExitUnavailable;
    }
    renderer->set_model(*model);
    renderer->renderer().set_wrinkles(!args->has("--no-wrinkles"));
    renderer->set_pose(pose);
    StillOptions still;
    still.width = width;
    still.height = height;
    still.view = view;
    still.samples = samples;
    still.supersample = supersample;
    const Image image = renderer->render(still);
    if (image.empty()) {
        context.report() << "the OpenGL driver cannot make a " << width * supersample << "x"
                         << height * supersample
                         << " picture; try a smaller --size or --supersample\n";
        return kExitUnavailable;
    }
    std::string error;
    if (!write_png(image, output, error, read_output_options(*args))) {
        context.report() << error << '\n';
        return kExitIo;
    }
    context.out << "wrote " << output << " (" << width << "x" << height << ", "
                << view_preset_name(view) << ", " << description << ", " << face_name << ")\n";
    return kExitOk;
#endif
}

}  // namespace mien::cli

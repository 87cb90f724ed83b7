#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/head_stills.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/verb_arguments.h"
#include "cli/verb_list.h"
#include "facs/action_unit.h"
#include "facs/au_frame.h"
#include "facs/facs_code.h"
#include "facs/facs_diagnostics.h"
#include "source/closest_names.h"

#if MIEN_HAVE_GRAPHICS
#include <glm/geometric.hpp>
#endif

namespace mien::cli {

const VerbCommandLine& aus_command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "aus",
        "[CODE]",
        {"--gallery", "--size", "--face", "--landmarks", "--save-landmarks", "--markdown",
         "--no-clobber"},
        "Without CODE, lists every FACS action unit mien knows: number, name, region, the seed's\n"
        "slider group, whether it may be one-sided (L/R) and whether it moves a rigid part.\n"
        "With CODE (such as 1+2+5B+26 or R12A+R14A), decodes it term by term.\n",
        "The face options and --no-clobber go with --gallery.\n",
        {{"[CODE]", {}},
         {"--gallery DIR", {"--size", "--face", "--landmarks", "--save-landmarks", "--no-clobber"}},
         {"--markdown", {}}},
    }};
    return verb;
}

namespace {

// The part of the face a gallery picture is a close-up of.
enum class Framing { upper, middle, lower, cheeks, neck, head };

constexpr std::string_view framing_name(Framing framing) {
    switch (framing) {
        case Framing::upper:
            return "upper";
        case Framing::middle:
            return "middle";
        case Framing::lower:
            return "lower";
        case Framing::cheeks:
            return "cheeks";
        case Framing::neck:
            return "neck";
        case Framing::head:
            return "head";
    }
    return "head";
}

enum class GalleryView { front, three_quarter, profile };

constexpr std::string_view gallery_view_name(GalleryView view) {
    switch (view) {
        case GalleryView::front:
            return "front";
        case GalleryView::three_quarter:
            return "3q";
        case GalleryView::profile:
            return "profile";
    }
    return "front";
}

// How the gallery shows one AU: the close-up and view that show its motion best (a jaw thrust
// or a head moving forward is seen in profile, a cheek blown out from three-quarters), the side
// (a wink or a sideways jaw is one-sided by nature; the subject's left is on the right of the
// picture) and what FACS says it does, to judge the picture by.
struct GalleryShot {
    int au;
    Framing framing;
    GalleryView view;
    Side side;
    std::string_view what;
};

using F = Framing;
using V = GalleryView;
constexpr GalleryShot kShots[] = {
    {1, F::upper, V::front, Side::both,
     "inner ends of the brows up; the forehead wrinkles in the middle"},
    {2, F::upper, V::front, Side::both, "outer ends of the brows up, arching them"},
    {4, F::upper, V::front, Side::both, "brows down and drawn together; a bulge between them"},
    {5, F::upper, V::front, Side::both, "upper lids up: more of the iris and white above it shows"},
    {6, F::middle, V::front, Side::both,
     "cheeks up, skin below the eyes bagged; the eyes narrowed from below"},
    {7, F::upper, V::front, Side::both,
     "lids tightened: the lower lid raised and straightened, the opening narrowed"},
    {8, F::lower, V::front, Side::both,
     "lips pressed toward each other, vermilions rolled in (mouth closed)"},
    {9, F::middle, V::front, Side::both,
     "skin along the nose wrinkled and pulled up; wings and upper lip up; inner brows down"},
    {10, F::middle, V::front, Side::both,
     "upper lip raised, its centre most; the wings of the nose up"},
    {11, F::middle, V::front, Side::both,
     "skin beside the nose wings pulled up and out: the nasolabial furrow deepened"},
    {12, F::lower, V::front, Side::both, "lip corners pulled up and back: the smile"},
    {13, F::lower, V::front, Side::both,
     "lip corners pulled sharply up into narrow points; cheeks puffed"},
    {14, F::lower, V::front, Side::both,
     "lip corners tightened and drawn inward: dimples beside them"},
    {15, F::lower, V::front, Side::both, "lip corners pulled down"},
    {16, F::lower, V::front, Side::both,
     "lower lip pulled down (and out), showing the lower teeth"},
    {17, F::lower, V::three_quarter, Side::both,
     "chin boss pushed up, the lower lip with it: pouting"},
    {18, F::lower, V::three_quarter, Side::both,
     "lips pushed forward and drawn toward the midline (pucker)"},
    {19, F::lower, V::front, Side::both, "tongue shown between the parted lips"},
    {20, F::lower, V::front, Side::both, "lips stretched sideways; the mouth elongated"},
    {21, F::neck, V::three_quarter, Side::both,
     "neck skin tightened: the platysma stands out below the jaw"},
    {22, F::lower, V::three_quarter, Side::both, "lips funnelled outward, both lips turned out"},
    {23, F::lower, V::front, Side::both, "lips tightened: the vermilions narrowed, the mouth firm"},
    {24, F::lower, V::front, Side::both, "lips pressed together, without pushing up the chin"},
    {25, F::lower, V::front, Side::both, "lips part; the teeth may show"},
    {26, F::lower, V::front, Side::both, "jaw lowered: the lips part over the opened jaw"},
    {27, F::lower, V::front, Side::both, "jaw pulled far down, the mouth stretched open"},
    {28, F::lower, V::front, Side::both, "lips sucked into the mouth over the teeth"},
    {29, F::lower, V::profile, Side::both,
     "jaw pushed forward: the lower teeth ahead of the upper"},
    {30, F::lower, V::front, Side::left,
     "jaw moved sideways (here toward the subject's left, L30)"},
    {31, F::cheeks, V::front, Side::both, "jaw clenched: the masseter bulges in front of the ear"},
    {32, F::lower, V::front, Side::both, "lower lip bitten, drawn in under the upper teeth"},
    {33, F::cheeks, V::front, Side::both, "cheeks blown out with air, lips pushed forward"},
    {34, F::cheeks, V::front, Side::both, "cheeks puffed with air held in, lips closed"},
    {35, F::cheeks, V::front, Side::both, "cheeks sucked in between the teeth"},
    {36, F::lower, V::three_quarter, Side::both, "tongue bulges the skin below the lower lip"},
    {37, F::lower, V::front, Side::both, "tongue wipes over the lips"},
    {38, F::middle, V::front, Side::both, "nostrils flared: the wings of the nose widen"},
    {39, F::middle, V::front, Side::both, "nostrils compressed: the wings drawn in"},
    {41, F::upper, V::front, Side::both, "upper lids droop a little"},
    {42, F::upper, V::front, Side::both, "eyes narrowed to a slit"},
    {43, F::upper, V::front, Side::both, "eyes closed (relaxed)"},
    {44, F::upper, V::front, Side::both, "squint: the lids narrowed hard, the lower lid most"},
    {45, F::upper, V::front, Side::both, "blink: the eyes close for a moment"},
    {46, F::upper, V::front, Side::left, "wink: one eye closed (here the subject's left, L46)"},
    {51, F::head, V::front, Side::both, "head turned toward the subject's left"},
    {52, F::head, V::front, Side::both, "head turned toward the subject's right"},
    {53, F::head, V::front, Side::both, "head tilted up"},
    {54, F::head, V::front, Side::both, "head tilted down"},
    {55, F::head, V::front, Side::both, "head tilted toward the subject's left shoulder"},
    {56, F::head, V::front, Side::both, "head tilted toward the subject's right shoulder"},
    {57, F::head, V::profile, Side::both, "head thrust forward"},
    {58, F::head, V::profile, Side::both, "head pulled back"},
    {61, F::upper, V::front, Side::both, "eyes turned toward the subject's left"},
    {62, F::upper, V::front, Side::both, "eyes turned toward the subject's right"},
    {63, F::upper, V::front, Side::both, "eyes turned up"},
    {64, F::upper, V::front, Side::both, "eyes turned down"},
};
static_assert(std::size(kShots) == kAuCount, "the gallery shows every AU of the catalogue");

std::string au_picture(const GalleryShot& shot) {
    return "au" + std::to_string(shot.au) + ".png";
}

std::string neutral_picture(const GalleryShot& shot) {
    return "neutral-" + std::string(framing_name(shot.framing)) + "-" +
           std::string(gallery_view_name(shot.view)) + ".png";
}

const char* side_name(Side side) {
    switch (side) {
        case Side::both:
            return "both";
        case Side::left:
            return "left";
        case Side::right:
            return "right";
    }
    return "both";
}

void list_catalogue(std::ostream& out) {
    out << std::left << std::setw(6) << "AU" << std::setw(26) << "name" << std::setw(12) << "region"
        << std::setw(20) << "slider group" << std::setw(6) << "L/R"
        << "rigid\n";
    for (const ActionUnit& au : au_catalogue()) {
        out << std::left << std::setw(6) << au.number << std::setw(26) << au.name << std::setw(12)
            << region_name(au.region) << std::setw(20) << slider_group_name(au.group)
            << std::setw(6) << (au.can_be_unilateral ? "yes" : "no")
            << (au.is_rotation ? "yes" : "no") << '\n';
    }
}

std::string shot_code(const GalleryShot& shot) {
    return std::string(shot.side == Side::left    ? "L"
                       : shot.side == Side::right ? "R"
                                                  : "") +
           std::to_string(shot.au);
}

void print_gallery_page(std::ostream& out) {
    out << "# The action units\n\n"
           "Every FACS action unit of mien's catalogue (`mien aus`) at full intensity on mien's\n"
           "default head, beside the same view at rest. Each picture is a close-up of the part of\n"
           "the face the AU moves, from the view that shows its motion best (three-quarter for\n"
           "what bulges, profile for what moves forward or back); the subject's left is on the\n"
           "right of a picture. The motion comes from the AU rig (`assets/rig/default_rig.txt`,\n"
           "described in [face.md](face.md)); the column \"FACS\" says what the FACS manual\n"
           "describes, so each picture can be judged by it. The expressions of the dictionary are\n"
           "in [lexicon.md](lexicon.md).\n\n"
           "This page and its pictures are generated by mien:\n\n"
           "    mien aus --gallery docs/images/au     # 180x180 PNGs, about a second each\n"
           "    mien aus --markdown > docs/au-gallery.md\n\n"
           "| AU | name | at rest | full intensity | FACS |\n"
           "|---|---|---|---|---|\n";
    for (const GalleryShot& shot : kShots) {
        const ActionUnit* au = find_au(shot.au);
        out << "| " << shot_code(shot) << " | " << (au ? au->name : "?")
            << " | <img src=\"images/au/" << neutral_picture(shot)
            << "\" width=\"160\" alt=\"at rest\"> | <img src=\"images/au/" << au_picture(shot)
            << "\" width=\"160\" alt=\"AU" << shot.au << "\"> | " << shot.what << " |\n";
    }
    out << "\n" << std::size(kShots) << " action units.\n";
}

#if MIEN_HAVE_GRAPHICS

// The box a close-up frames, from the head's landmarks at rest (model units), so the picture at
// rest and the one with the AU are taken by the same camera.
Bounds framing_bounds(Framing framing, GalleryView view, const HeadStills& stills) {
    using L = Landmark;
    const FaceLandmarks& l = stills.landmarks();
    const float iod = glm::length(l[L::eye_centre_left] - l[L::eye_centre_right]);
    const glm::vec3 eyes = (l[L::eye_centre_left] + l[L::eye_centre_right]) * 0.5f;
    const float front = l[L::nose_tip].z;
    const float back = eyes.z - 0.2f * iod;
    const float mouth_y = l[L::stomion].y;
    Bounds box;
    auto span = [&](float half_width, float bottom, float top) {
        box.add({eyes.x - half_width, bottom, back});
        box.add({eyes.x + half_width, top, front});
    };
    switch (framing) {
        case Framing::upper:
            span(0.7f * iod, eyes.y - 0.45f * iod, l[L::brow_mid_left].y + 0.4f * iod);
            break;
        case Framing::middle:
            span(0.7f * iod, mouth_y - 0.15f * iod, eyes.y + 0.2f * iod);
            break;
        case Framing::lower:
            span(0.62f * iod, l[L::chin].y - 0.2f * iod, l[L::nose_tip].y + 0.15f * iod);
            // From three-quarters the cheek the camera sees matters more than the far one.
            if (view == GalleryView::three_quarter)
                box.add({eyes.x + 1.3f * iod, box.min.y, eyes.z - 0.3f * iod});
            break;
        case Framing::cheeks:
            span(1.25f * iod, l[L::chin].y - 0.2f * iod, eyes.y - 0.1f * iod);
            break;
        case Framing::neck:
            span(1.0f * iod, l[L::chin].y - 1.6f * iod, l[L::nose_tip].y);
            break;
        case Framing::head:
            return stills.rest_bounds();
    }
    return box;
}

ViewPreset preset_of(GalleryView view) {
    switch (view) {
        case GalleryView::front:
            return ViewPreset::front;
        case GalleryView::three_quarter:
            return ViewPreset::three_quarter_left;
        case GalleryView::profile:
            return ViewPreset::profile_left;
    }
    return ViewPreset::front;
}

#endif

int render_gallery(const Arguments& args, VerbContext& context) {
    int width = 180, height = 180;
    if (!read_picture_size(args, context, width, height))
        return kExitUsage;
#if !MIEN_HAVE_GRAPHICS
    context.report() << "this mien was built without graphics (MIEN_BUILD_RENDERER=OFF), so "
                        "it cannot render the gallery; configure with -DMIEN_BUILD_RENDERER=ON\n";
    return kExitUnavailable;
#else
    namespace fs = std::filesystem;
    const fs::path folder = *args.value("--gallery");
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) {
        context.report() << "cannot make the folder '" << folder.string()
                         << "': " << error.message() << '\n';
        return kExitIo;
    }
    int code = kExitOk;
    auto stills = HeadStills::create(args, context, code);
    if (!stills)
        return code;
    StillOptions options;
    options.width = width;
    options.height = height;
    const float aspect = float(width) / float(height);

    struct Picture {
        std::string file;
        AuFrame frame;
        const GalleryShot* shot;
    };
    std::vector<Picture> pictures;
    for (const GalleryShot& shot : kShots) {
        const std::string neutral = neutral_picture(shot);
        if (std::none_of(pictures.begin(), pictures.end(),
                         [&](const Picture& p) { return p.file == neutral; })) {
            pictures.push_back({neutral, AuFrame{}, &shot});
        }
    }
    for (const GalleryShot& shot : kShots) {
        AuFrame frame;
        frame.set(shot.au, shot.side, 1.0f);
        pictures.push_back({au_picture(shot), frame, &shot});
    }
    std::uintmax_t bytes = 0;
    for (std::size_t i = 0; i < pictures.size(); ++i) {
        const Picture& p = pictures[i];
        const fs::path path = folder / p.file;
        char counter[32];
        std::snprintf(counter, sizeof counter, "[%2zu/%zu] ", i + 1, pictures.size());
        context.err << counter << path.string() << '\n' << std::flush;
        const Camera camera = frame_view(framing_bounds(p.shot->framing, p.shot->view, *stills),
                                         preset_of(p.shot->view), aspect, 0.02f);
        const Image image = stills->render(p.frame, options, camera);
        if (image.empty()) {
            context.report() << "the OpenGL driver cannot make a " << width << "x" << height
                             << " picture; try a smaller --size\n";
            return kExitUnavailable;
        }
        std::string write_error;
        if (!write_png(image, path.string(), write_error, read_output_options(args))) {
            context.report() << write_error << '\n';
            return kExitIo;
        }
        bytes += fs::file_size(path, error);
    }
    context.out << "wrote " << pictures.size() << " pictures (" << width << "x" << height << ", "
                << (bytes + 512) / 1024 << " KiB) to " << folder.string() << '\n';
    return kExitOk;
#endif
}

}  // namespace

int run_aus(VerbContext& context) {
    const auto args = read_arguments(context, aus_command_line());
    if (!args)
        return kExitUsage;
    if ((args->has("--gallery") || args->has("--markdown")) && !args->positional.empty())
        return usage_problem(context, aus_command_line(), "--gallery and --markdown take no CODE");
    if (args->has("--markdown")) {
        print_gallery_page(context.out);
        return kExitOk;
    }
    if (args->has("--gallery"))
        return render_gallery(*args, context);
    if (args->positional.empty()) {
        list_catalogue(context.out);
        return kExitOk;
    }
    const std::string text = joined_operands(*args);
    const FacsCode code = parse_facs_code(text);
    std::vector<Diagnostic> diagnostics;
    append_facs_diagnostics(code, make_source("<code>", text), 0, diagnostics);
    context.err << format_diagnostics(diagnostics, {context.colour, true});
    if (!code.ok())
        return kExitInputErrors;
    for (const AuActivation& a : code.activations) {
        const ActionUnit* au = find_au(a.au);
        context.out << "AU" << std::left << std::setw(4) << a.au << std::setw(26) << au->name
                    << std::setw(7) << side_name(a.side) << std::right << std::setw(5)
                    << static_cast<int>(a.intensity * 100.0 + 0.5) << "%";
        if (a.letter)
            context.out << "  (" << *a.letter << ")";
        context.out << '\n';
    }
    context.out << "canonical: " << format_facs_code(code.activations) << '\n';
    return kExitOk;
}

}  // namespace mien::cli

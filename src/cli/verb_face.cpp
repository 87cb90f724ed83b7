#include <iomanip>
#include <ostream>
#include <string>

#include "cli/arguments.h"
#include "cli/face_choice.h"
#include "cli/option_table.h"
#include "cli/verb_list.h"
#include "face/mapping_presets.h"
#include "face/own_shapes.h"

// `mien face info FILE`: what mien makes of a face model before it plays anything on it.
namespace mien::cli {
namespace {

const VerbCommandLine& command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "face info",
        "FILE",
        {"--shapes", "--mapping", "--landmarks"},
        "Tells what mien makes of a face model (any file --face takes): its parts with their "
        "kinds\n"
        "and sizes, the landmarks the rig is carried by, its own shapes (a glTF's morph targets,\n"
        "or --shapes DIR beside a neutral OBJ), how well each mapping preset's names match them,\n"
        "and which AUs its shapes drive, which the carried rig, and which neither.\n",
    }};
    return verb;
}

int run_info(VerbContext& context, const Arguments& parsed) {
    if (parsed.positional.size() != 1) {
        context.report() << "give one face model: mien face info FILE\n";
        return kExitUsage;
    }
    const std::string& file = parsed.positional[0];
    Arguments args = parsed;
    args.values["--face"] = file;
    int exit_code = kExitOk;
    const std::optional<ChosenFace> face = choose_face(args, context, false, exit_code);
    if (!face)
        return exit_code;
    std::ostream& out = context.out;
    out << "parts (" << face->model.parts.size() << "):\n";
    for (const MeshPart& part : face->model.parts) {
        out << "  " << std::left << std::setw(28) << part.name << " " << std::setw(13)
            << part_kind_name(part.kind) << std::right << std::setw(7) << part.positions.size()
            << " vertices " << std::setw(7) << part.indices.size() / 3 << " triangles\n";
    }
    out << "in all " << face->model.vertex_count() << " vertices, " << face->model.triangle_count()
        << " triangles\n";

    // The shapes again, for their names (the binding keeps only those the mapping uses).
    const FaceShapeSource source =
        load_face_shapes(file, args.value("--shapes"), face->metres_per_unit);
    if (!source.shapes) {
        out << "own shapes: none" << (source.note.empty() ? "" : " (" + source.note + ")") << "\n";
    } else {
        const std::vector<std::string> names = source.shapes->names();
        const std::string heading = "own shapes (" + std::to_string(names.size()) + "):";
        out << heading;
        std::size_t column = heading.size();
        for (const std::string& name : names) {
            if (column + name.size() + 1 > 96) {
                out << "\n ";
                column = 1;
            }
            out << ' ' << name;
            column += name.size() + 1;
        }
        out << "\nmapping presets:";
        const std::optional<PresetMatch> chosen = choose_mapping_preset(names);
        for (const PresetMatch& m : match_mapping_presets(names)) {
            out << "\n  " << m.name << ": " << m.matched << " of its " << m.total << " names";
            if (args.value("--mapping"))
                continue;
            if (chosen && chosen->name == m.name)
                out << " (used)";
        }
        if (const auto mapping = args.value("--mapping"))
            out << "\n  used: " << *mapping;
        else if (!chosen)
            out << "\n  none matches half its names: give --mapping FILE";
        out << "\n";
    }
    // With shapes, choose_face has said it on its "shapes:" line.
    if (!face->shapes)
        out << describe_au_drivers(au_drivers(face->rig ? &*face->rig : nullptr, nullptr)) << "\n";
    return kExitOk;
}

int run_face(VerbContext& context) {
    if (context.args.empty() || context.args[0] != "info") {
        context.report() << "the one subcommand is 'info'\n" << command_line().help;
        return kExitUsage;
    }
    context.verb = "face info";
    std::string error;
    const std::vector<std::string> rest(context.args.begin() + 1, context.args.end());
    const auto args = parse_arguments(rest, command_line().specs, error);
    if (!args) {
        context.report() << error << '\n';
        return kExitUsage;
    }
    return run_info(context, *args);
}

}  // namespace

const Verb& face_verb() {
    static const VerbOptions* const sub_commands[] = {&command_line().options};
    static const Verb verb{"face",
                           "tell what mien makes of a face model: parts, shapes, AUs",
                           command_line().help,
                           run_face,
                           nullptr,
                           sub_commands};
    return verb;
}

}  // namespace mien::cli

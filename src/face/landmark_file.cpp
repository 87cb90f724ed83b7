#include "face/landmark_file.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "face/data_file.h"
#include "source/closest_names.h"
#include "source/line_words.h"

namespace mien {
namespace {

using glm::vec3;
using L = Landmark;
using Word = LineWord;

std::vector<std::string> landmark_names() {
    std::vector<std::string> names;
    for (std::size_t l = 0; l < kLandmarkCount; ++l)
        names.emplace_back(landmark_name(static_cast<L>(l)));
    return names;
}

}  // namespace

std::size_t LandmarkFile::count() const {
    return static_cast<std::size_t>(
        std::count_if(given.begin(), given.end(), [](const auto& g) { return g.has_value(); }));
}

LandmarkFile parse_landmark_file(const SourceFilePtr& source, float metres_per_unit) {
    LandmarkFile file;
    const std::vector<std::string> names = landmark_names();
    auto error = [&](const Word& w, std::string message, std::string hint = {}) {
        file.diagnostics.push_back(make_error(source, {w.offset, w.offset + w.text.size()},
                                              std::move(message), std::move(hint)));
    };
    bool header = false;
    for (int line = 1; line <= source->line_count(); ++line) {
        const std::vector<Word> words =
            split_line_words(source->line(line), source->line_start(line));
        if (words.empty())
            continue;
        if (!header) {
            if (words[0].text != "mien-landmarks" || words.size() != 2 || words[1].text != "1") {
                error(words[0], "a landmarks file starts with 'mien-landmarks 1'");
                return file;
            }
            header = true;
            continue;
        }
        const auto it = std::find(names.begin(), names.end(), words[0].text);
        if (it == names.end()) {
            error(words[0], "unknown landmark '" + std::string(words[0].text) + "'",
                  did_you_mean(closest_names(words[0].text, names)));
            continue;
        }
        const auto index = static_cast<std::size_t>(it - names.begin());
        if (words.size() != 4) {
            error(words[0], "'" + *it + "' wants three numbers, x y z",
                  "in the model file's units, +Y up, +Z out of the face");
            continue;
        }
        vec3 p;
        bool good = true;
        for (int k = 0; k < 3; ++k) {
            float v = 0.0f;
            if (!finite_float(words[static_cast<std::size_t>(k) + 1].text, v)) {
                error(words[static_cast<std::size_t>(k) + 1],
                      "'" + std::string(words[static_cast<std::size_t>(k) + 1].text) +
                          "' is not a number");
                good = false;
                break;
            }
            p[k] = v * metres_per_unit;
        }
        if (!good)
            continue;
        if (file.given[index]) {
            error(words[0], "'" + *it + "' is given twice");
            continue;
        }
        file.given[index] = p;
    }
    if (!header) {
        file.diagnostics.push_back(make_error(source, {}, "the landmarks file is empty",
                                              "it starts with 'mien-landmarks 1'"));
    }
    return file;
}

void write_landmark_file(std::ostream& out, const FaceLandmarks& landmarks, float metres_per_unit,
                         const std::string& comment) {
    out << "mien-landmarks 1\n";
    std::istringstream lines(comment);
    std::string line;
    while (std::getline(lines, line))
        out << "# " << line << '\n';
    out << "# name x y z, in the model file's units (+Y up, +Z out of the face)\n";
    const float unit = metres_per_unit > 0.0f ? metres_per_unit : 1.0f;
    for (std::size_t l = 0; l < kLandmarkCount; ++l) {
        const vec3 p = landmarks.position[l] / unit;
        out << landmark_name(static_cast<L>(l)) << ' ' << std::setprecision(7) << p.x << ' ' << p.y
            << ' ' << p.z << '\n';
    }
}

std::string sidecar_landmark_path(const std::string& model_path) {
    return std::filesystem::path(model_path).replace_extension(".landmarks").string();
}

FaceLandmarks apply_landmark_file(const FaceLandmarks& fitted, const LandmarkFile& file) {
    FaceLandmarks out = fitted;
    for (std::size_t l = 0; l < kLandmarkCount; ++l) {
        if (file.given[l])
            out.position[l] = *file.given[l];
    }
    return out;
}

}  // namespace mien

#include "face/model_import.h"

#include "face/import_tidy.h"
#include "face/isolated_import.h"
#include "source/input_file.h"
#include "source/path_policy.h"
#include "source/utf16.h"

#include <assimp/commonMetaData.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/DefaultLogger.hpp>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>

namespace mien {

using namespace import_tidy;

namespace {

// ---------------------------------------------------------------------------------------------
// Assimp's log, captured for the duration of one import

class CaptureStream : public Assimp::LogStream {
  public:
    explicit CaptureStream(std::vector<std::string>& into) : into_(into) {}
    void write(const char* message) override {
        std::string text = message ? message : "";
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
            text.pop_back();
        // Assimp prefixes "Error, T0: "; the thread id means nothing to a user.
        if (const std::size_t colon = text.find(": ");
            colon != std::string::npos && text.compare(0, 5, "Error") == 0) {
            text.erase(0, colon + 2);
        }
        if (!text.empty() && std::find(into_.begin(), into_.end(), text) == into_.end()) {
            into_.push_back(text);
        }
    }

  private:
    std::vector<std::string>& into_;
};

// Messages Assimp logs when it repairs a broken file and carries on: the file is damaged and we
// say so rather than render a guess. Other logged errors are about features Assimp does not
// support in an otherwise valid file ("unexpected illumination model") and become warnings.
constexpr std::array<std::string_view, 1> kDamageMessages = {
    "Ignoring empty face",  // OBJ: an `f` line without vertices
};

bool is_damage(const std::string& message) {
    return std::any_of(kDamageMessages.begin(), kDamageMessages.end(),
                       [&](std::string_view d) { return contains(message, d); });
}

// ---------------------------------------------------------------------------------------------
// Files

// What a model may make mien read (docs/limits.md): the model file and each file it refers to
// (an .mtl, a glTF buffer) up to input_limits::kModel, all of them together up to
// input_limits::kModelTotalBytes, each read by read_input_file (regular files only, opened
// without blocking, remembered as an input of the run).

// ---------------------------------------------------------------------------------------------
// The files a model refers to

// A file Assimp asked for and mien refused, with why.
struct Refusal {
    std::string requested;  // the name as Assimp built it (the model's folder + the reference)
    std::string problem;
};

// An Assimp stream over bytes already read.
class BytesStream : public Assimp::IOStream {
  public:
    explicit BytesStream(std::string bytes) : bytes_(std::move(bytes)) {}
    size_t Read(void* buffer, size_t size, size_t count) override {
        if (size == 0)
            return 0;
        const std::size_t items = std::min(count, (bytes_.size() - at_) / size);
        std::memcpy(buffer, bytes_.data() + at_, items * size);
        at_ += items * size;
        return items;
    }
    size_t Write(const void*, size_t, size_t) override { return 0; }
    aiReturn Seek(size_t offset, aiOrigin origin) override {
        std::size_t to = 0;
        switch (origin) {
            case aiOrigin_SET:
                to = offset;
                break;
            case aiOrigin_CUR:
                to = at_ + offset;
                break;
            case aiOrigin_END:
                if (offset > bytes_.size())
                    return aiReturn_FAILURE;
                to = bytes_.size() - offset;
                break;
            default:
                return aiReturn_FAILURE;
        }
        if (to > bytes_.size())
            return aiReturn_FAILURE;
        at_ = to;
        return aiReturn_SUCCESS;
    }
    size_t Tell() const override { return at_; }
    size_t FileSize() const override { return bytes_.size(); }
    void Flush() override {}

  private:
    std::string bytes_;
    std::size_t at_ = 0;
};

// Every file Assimp reads goes through here: only regular files inside the model's folder (every
// symbolic link followed), read whole and within the size limits, never written. A refused file
// is remembered, and the import fails with it: a model that names /etc/passwd as its material
// library, or a FIFO as its buffer, is not a model to show.
class ConfinedIOSystem : public Assimp::IOSystem {
  public:
    ConfinedIOSystem(std::string model_path, std::string model_bytes)
        : model_path_(std::move(model_path)), model_bytes_(std::move(model_bytes)) {
        const ResolvedPath model = resolve_path(model_path_);
        if (model.ok()) {
            model_resolved_ = model.path;
            folder_ = std::filesystem::path(model.path).parent_path().string();
        }
        total_ = model_bytes_.size();
    }

    bool Exists(const char* file) const override {
        const std::string resolved = allowed(file);
        return !resolved.empty() && path_status(resolved).kind == PathKind::file;
    }

    char getOsSeparator() const override { return '/'; }

    Assimp::IOStream* Open(const char* file, const char* mode) override {
        const std::string_view m = mode ? mode : "rb";
        if (m.find_first_of("wa+") != std::string_view::npos) {
            refuse(file, "a model import writes nothing");
            return nullptr;
        }
        const std::string resolved = allowed(file);
        if (resolved.empty())
            return nullptr;
        if (resolved == model_resolved_)
            return new BytesStream(model_bytes_);
        using input_limits::kModel;
        using input_limits::kModelTotalBytes;
        static_assert(kModelTotalBytes == 512 * input_limits::kMiB, "the message below says so");
        const std::size_t left = kModelTotalBytes - std::min(total_, kModelTotalBytes);
        const InputLimit room = left >= kModel.bytes
                                    ? kModel
                                    : InputLimit{left,
                                                 "what is left of the 512 MiB mien reads "
                                                 "for all the files of one model"};
        std::string problem;
        std::optional<std::string> bytes = read_input_file(resolved, room, problem);
        if (!bytes) {
            if (path_status(resolved).kind != PathKind::missing)
                refuse(file, problem);
            return nullptr;
        }
        total_ += bytes->size();
        return new BytesStream(std::move(*bytes));
    }

    void Close(Assimp::IOStream* stream) override { delete stream; }

    const std::vector<Refusal>& refusals() const { return refusals_; }

  private:
    // `file` resolved, when it lies inside the model's folder and is not something mien refuses
    // to read; else empty (a refusal is remembered, unless the file simply does not exist).
    std::string allowed(const char* file) const {
        const std::string name = file ? file : "";
        const ResolvedPath resolved = resolve_path(name);
        if (!resolved.ok()) {
            refuse(name, resolved.problem);
            return {};
        }
        if (folder_.empty() || !is_within(resolved.path, folder_)) {
            refuse(name,
                   "it is outside the model's folder" +
                       (resolved.path != name ? " ('" + resolved.path + "')" : std::string()));
            return {};
        }
        const PathStatus status = path_status(resolved.path);
        if (status.kind == PathKind::other) {
            refuse(name, "it is not a regular file (a FIFO, a device or a socket)");
            return {};
        }
        if (status.kind == PathKind::unresolved) {
            refuse(name, status.problem);
            return {};
        }
        return resolved.path;
    }

    void refuse(const std::string& requested, std::string problem) const {
        for (const Refusal& r : refusals_) {
            if (r.requested == requested)
                return;
        }
        refusals_.push_back({requested, std::move(problem)});
    }

    std::string model_path_;
    std::string model_bytes_;
    std::string model_resolved_;
    std::string folder_;  // the model's folder, resolved
    std::size_t total_ = 0;
    mutable std::vector<Refusal> refusals_;
};

// The span of a refused file's name in the model's text, so that the error points at the
// `mtllib` line or the buffer's `uri`: the name as the model wrote it is the end of what Assimp
// asked for. Empty for names not found, and in binary files, whose "lines" mean nothing.
Span reference_span(const std::string& text, const std::string& requested,
                    const std::string& model_path) {
    std::string written = requested;
    const std::string folder = std::filesystem::path(model_path).parent_path().string();
    if (!folder.empty() && written.compare(0, folder.size(), folder) == 0)
        written.erase(0, folder.size());
    while (!written.empty() && written.front() == '/')
        written.erase(0, 1);
    for (const std::string& needle :
         {written, std::filesystem::path(requested).filename().string()}) {
        if (needle.empty())
            continue;
        const std::size_t at = text.find(needle);
        if (at == std::string::npos)
            continue;
        const std::size_t line_begin =
            text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
        const std::size_t line_end = std::min(text.find('\n', at), text.size());
        const bool printable =
            std::none_of(text.begin() + static_cast<std::ptrdiff_t>(line_begin),
                         text.begin() + static_cast<std::ptrdiff_t>(line_end), [](char c) {
                             const auto u = static_cast<unsigned char>(c);
                             return u < 0x20 && c != '\t' && c != '\r';
                         });
        if (printable && line_end - line_begin < 4096)
            return {at, at + needle.size()};
        return {};
    }
    return {};
}

}  // namespace

std::optional<std::size_t> too_deep_json(std::string_view json) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < json.size(); ++i) {
        const char c = json[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth)
                return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

namespace {

// OFF and PLY headers declare how many vertices and faces follow, and Assimp 5.2 reserves memory
// for them before reading any: a damaged count (assimp-testmodels' invalid/OutOfMemory.off
// declares 353,535,235,358 vertices in 309 bytes) takes minutes and many gigabytes before it fails.
// Every element takes at least one byte, so a count larger than the file is damage we can name
// up front.
// The size of one PLY value of `type` in a binary file (0 for a type PLY does not know).
std::size_t ply_type_bytes(const std::string& type) {
    static const std::map<std::string, std::size_t> sizes = {
        {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
        {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
        {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
    const auto it = sizes.find(type);
    return it == sizes.end() ? 0 : it->second;
}

// A PLY header declares each element's count and properties, and Assimp 5.2's reader takes time
// quadratic in a declared count that the data does not hold (10^7 vertices over a few megabytes
// take minutes). Every element takes at least a known number of bytes (in text, one digit and a
// blank per value; in binary, the sizes of its values, a list at least its count), so counts the
// data cannot hold are damage, found in the header alone.
std::optional<std::string> impossible_ply_count(const std::string& bytes) {
    const std::size_t end = bytes.find("end_header");
    if (end == std::string::npos || end > (std::size_t(1) << 20))
        return std::nullopt;  // Assimp says what is wrong with it
    const std::size_t data_begin = std::min(bytes.size(), bytes.find('\n', end) + 1);
    const std::size_t data_bytes = bytes.size() - data_begin;
    std::istringstream header(bytes.substr(0, end));
    struct Element {
        std::string name, count;
        std::size_t min_bytes = 0;
    };
    std::vector<Element> elements;
    bool binary = false;
    std::string line;
    while (std::getline(header, line)) {
        std::istringstream in(line);
        std::string keyword;
        in >> keyword;
        if (keyword == "format") {
            std::string format;
            in >> format;
            binary = format.rfind("binary", 0) == 0;
        } else if (keyword == "element") {
            Element e;
            in >> e.name >> e.count;
            elements.push_back(e);
        } else if (keyword == "property" && !elements.empty()) {
            std::string type, count_type;
            in >> type;
            if (type == "list")
                in >> count_type;
            const std::size_t size = ply_type_bytes(type == "list" ? count_type : type);
            elements.back().min_bytes += binary ? size : 2;
        }
    }
    std::size_t needed = 0;
    for (const Element& e : elements) {
        if (e.count.empty() || e.count.find_first_not_of("0123456789") != std::string::npos)
            continue;
        const std::size_t per = std::max<std::size_t>(e.min_bytes, 1);
        if (e.count.size() > 18 || std::stoull(e.count) > data_bytes / per ||
            needed + std::stoull(e.count) * per > data_bytes) {
            return "the header declares " + e.count + " " + e.name +
                   " elements, more than the file's " + std::to_string(data_bytes) +
                   " bytes of data could hold";
        }
        needed += std::stoull(e.count) * per;
    }
    return std::nullopt;
}

std::optional<std::string> impossible_count(const std::string& bytes,
                                            const std::string& extension) {
    const std::size_t header_end = std::min<std::size_t>(bytes.size(), 4096);
    std::istringstream header(bytes.substr(0, header_end));
    auto too_many = [&](const std::string& what,
                        const std::string& count) -> std::optional<std::string> {
        if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos) {
            return std::nullopt;
        }
        if (count.size() > 18 || std::stoull(count) > bytes.size()) {
            return "the header declares " + count + " " + what + ", more than the file's " +
                   std::to_string(bytes.size()) + " bytes could hold";
        }
        return std::nullopt;
    };
    std::string word;
    if (extension == ".off") {
        std::vector<std::string> words;
        std::string line;
        while (std::getline(header, line) && words.size() < 4) {
            if (const std::size_t hash = line.find('#'); hash != std::string::npos)
                line.erase(hash);
            std::istringstream in(line);
            while (in >> word && words.size() < 4)
                words.push_back(word);
        }
        if (words.size() == 4 && words[0].size() >= 3 &&
            words[0].compare(words[0].size() - 3, 3, "OFF") == 0) {
            if (auto e = too_many("vertices", words[1]))
                return e;
            if (auto e = too_many("faces", words[2]))
                return e;
        }
    } else if (extension == ".ply" || bytes.compare(0, 4, "ply\n") == 0 ||
               bytes.compare(0, 5, "ply\r\n") == 0) {
        return impossible_ply_count(bytes);
    }
    return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Scene metadata

std::optional<double> metadata_number(const aiScene& scene, const char* key) {
    if (!scene.mMetaData)
        return std::nullopt;
    const aiMetadata& meta = *scene.mMetaData;
    for (unsigned i = 0; i < meta.mNumProperties; ++i) {
        if (std::string_view(meta.mKeys[i].C_Str()) != key)
            continue;
        const aiMetadataEntry& e = meta.mValues[i];
        switch (e.mType) {
            case AI_INT32:
                return *static_cast<const std::int32_t*>(e.mData);
            case AI_UINT64:
                return static_cast<double>(*static_cast<const std::uint64_t*>(e.mData));
            case AI_FLOAT:
                return *static_cast<const float*>(e.mData);
            case AI_DOUBLE:
                return *static_cast<const double*>(e.mData);
            default:
                return std::nullopt;
        }
    }
    return std::nullopt;
}

std::string metadata_text(const aiScene& scene, const char* key) {
    aiString value;
    if (scene.mMetaData && scene.mMetaData->Get(key, value))
        return value.C_Str();
    return {};
}

// FBX files say which of their axes is up, front and right (Assimp passes that on as metadata
// and leaves the coordinates alone). Returns the matrix taking file coordinates to +Y up, +Z
// front, +X right.
glm::mat3 fbx_axes(const aiScene& scene) {
    const auto up = metadata_number(scene, "UpAxis");
    const auto front = metadata_number(scene, "FrontAxis");
    const auto coord = metadata_number(scene, "CoordAxis");
    if (!up || !front || !coord)
        return glm::mat3(1.0f);
    const int axes[3] = {static_cast<int>(*coord), static_cast<int>(*up), static_cast<int>(*front)};
    const double signs[3] = {metadata_number(scene, "CoordAxisSign").value_or(1.0),
                             metadata_number(scene, "UpAxisSign").value_or(1.0),
                             metadata_number(scene, "FrontAxisSign").value_or(1.0)};
    glm::mat3 m(0.0f);
    for (int row = 0; row < 3; ++row) {
        if (axes[row] < 0 || axes[row] > 2)
            return glm::mat3(1.0f);
        m[axes[row]][row] = signs[row] < 0 ? -1.0f : 1.0f;  // glm is column-major: m[col][row]
    }
    return m;
}

// ---------------------------------------------------------------------------------------------
// Scene to parts

glm::mat4 to_glm(const aiMatrix4x4& m) {
    // aiMatrix4x4 is row-major (a1..a4 is the first row); glm is column-major.
    return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                     m.b4, m.c4, m.d4);
}

std::string part_name(const aiMesh& mesh, const aiNode& node, const std::string& material) {
    const std::string mesh_name = mesh.mName.C_Str();
    const std::string node_name = node.mName.C_Str();
    // OBJ objects split by material come back as meshes named after the object (or the
    // material); the material is the more telling name then.
    if (!mesh_name.empty() && !(mesh_name == node_name && node.mNumMeshes > 1))
        return mesh_name;
    if (!node_name.empty() && node.mNumMeshes == 1)
        return node_name;
    if (!material.empty() && material != AI_DEFAULT_MATERIAL_NAME)
        return material;
    if (!node_name.empty())
        return node_name;
    return mesh_name;
}

void collect_parts(const aiScene& scene, const aiNode& node, const glm::mat4& parent,
                   bool linear_colours, std::vector<RawPart>& parts) {
    const glm::mat4 world = parent * to_glm(node.mTransformation);
    const bool mirrored = glm::determinant(glm::mat3(world)) < 0.0f;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || mesh.mNumVertices == 0)
            continue;
        RawPart raw;
        std::string material_name;
        // A PBR material's base colour (glTF's baseColorFactor) multiplies the vertex colours
        // (COLOR_0); a diffuse colour beside vertex colours (PLY, OBJ) is only a fallback.
        bool base_colour_factor = false;
        if (mesh.mMaterialIndex < scene.mNumMaterials) {
            const aiMaterial& material = *scene.mMaterials[mesh.mMaterialIndex];
            aiString name;
            if (material.Get(AI_MATKEY_NAME, name) == AI_SUCCESS)
                material_name = name.C_Str();
            aiColor4D diffuse;
            base_colour_factor = material.Get(AI_MATKEY_BASE_COLOR, diffuse) == AI_SUCCESS;
            if (base_colour_factor ||
                material.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS) {
                const glm::vec3 c(diffuse.r, diffuse.g, diffuse.b);
                raw.file_colour = linear_colours ? glm::clamp(c, 0.0f, 1.0f) : srgb_to_linear(c);
            }
            raw.has_texture = material.GetTextureCount(aiTextureType_DIFFUSE) > 0 ||
                              material.GetTextureCount(aiTextureType_BASE_COLOR) > 0;
        }
        raw.part.name = part_name(mesh, node, material_name);
        raw.names =
            std::string(mesh.mName.C_Str()) + " " + material_name + " " + node.mName.C_Str();
        raw.part.positions.reserve(mesh.mNumVertices);
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& p = mesh.mVertices[v];
            raw.part.positions.emplace_back(world * glm::vec4(p.x, p.y, p.z, 1.0f));
        }
        if (mesh.HasVertexColors(0)) {
            raw.part.colours.reserve(mesh.mNumVertices);
            for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
                const aiColor4D& c = mesh.mColors[0][v];
                const glm::vec3 rgb(c.r, c.g, c.b);
                glm::vec3 colour =
                    linear_colours ? glm::clamp(rgb, 0.0f, 1.0f) : srgb_to_linear(rgb);
                if (base_colour_factor)
                    colour *= raw.file_colour;
                raw.part.colours.push_back(colour);
            }
        }
        raw.part.indices.reserve(static_cast<std::size_t>(mesh.mNumFaces) * 3);
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3)
                continue;
            raw.part.indices.push_back(face.mIndices[0]);
            raw.part.indices.push_back(face.mIndices[mirrored ? 2 : 1]);
            raw.part.indices.push_back(face.mIndices[mirrored ? 1 : 2]);
        }
        if (!raw.part.indices.empty())
            parts.push_back(std::move(raw));
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) {
        collect_parts(scene, *node.mChildren[c], world, linear_colours, parts);
    }
}

float power_of_ten_towards(float length, float expected) {
    return std::pow(10.0f, std::round(std::log10(expected / length)));
}

Diagnostic file_error(const std::string& path, std::string message, std::string hint = {}) {
    return make_error(make_source(path, ""), {}, std::move(message), std::move(hint));
}

Diagnostic file_warning(const std::string& path, std::string message, std::string hint = {}) {
    return make_warning(make_source(path, ""), {}, std::move(message), std::move(hint));
}

std::string extension_of(const std::string& path) {
    return lower(std::filesystem::path(path).extension().string());
}

void build_model(const std::string& path, const aiScene& scene, const ImportOptions& options,
                 ModelImport& result) {
    result.report.format = metadata_text(scene, AI_METADATA_SOURCE_FORMAT);
    const bool gltf = contains(result.report.format, "glTF");
    const bool collada = contains(result.report.format, "Collada");
    const bool fbx = contains(result.report.format, "FBX");

    std::vector<RawPart> raw;
    // glTF colours are linear by its specification; other formats store display (sRGB) values.
    collect_parts(scene, *scene.mRootNode, glm::mat4(1.0f), gltf, raw);

    const glm::mat3 axes = fbx ? fbx_axes(scene) : glm::mat3(1.0f);
    const bool axes_mirror = glm::determinant(axes) < 0.0f;
    for (RawPart& r : raw) {
        for (glm::vec3& p : r.part.positions)
            p = axes * p;
        if (axes_mirror) {
            for (std::size_t t = 0; t + 2 < r.part.indices.size(); t += 3) {
                std::swap(r.part.indices[t + 1], r.part.indices[t + 2]);
            }
        }
    }

    for (const RawPart& r : raw) {
        for (const glm::vec3& p : r.part.positions) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                result.diagnostics.push_back(
                    file_error(path, "mesh '" + r.part.name +
                                         "' has vertex positions that are not finite "
                                         "numbers (infinite or NaN)"));
                return;
            }
        }
    }

    std::vector<RawPart> kept = kinds_from_names(raw, result.report.skipped_parts);
    if (kept.empty()) {
        result.diagnostics.push_back(
            file_error(path, "the file has no triangle meshes to show",
                       raw.empty() ? "it holds only points, lines, cameras, lights or bones"
                                   : "every mesh in it is a helper or overlay mien leaves out"));
        return;
    }
    open_corneas(kept);
    choose_skin(kept);

    // Units.
    Box all;
    Box eyes[2];
    for (const RawPart& r : kept) {
        for (const glm::vec3& p : r.part.positions) {
            all.add(p);
            if (r.part.kind == PartKind::eye_left)
                eyes[0].add(p);
            if (r.part.kind == PartKind::eye_right)
                eyes[1].add(p);
        }
    }
    if (glm::length(all.size()) <= 0.0f) {
        result.diagnostics.push_back(
            file_error(path, "every vertex of the model is at the same point"));
        return;
    }
    ImportReport& report = result.report;
    if (options.metres_per_unit) {
        report.metres_per_unit = *options.metres_per_unit;
        report.unit_source = UnitSource::caller;
    } else if (gltf || collada) {
        // glTF is in metres by definition; Assimp applies COLLADA's <unit meter=...>.
        report.metres_per_unit = 1.0f;
        report.unit_source = UnitSource::format;
    } else if (const auto cm = metadata_number(scene, "UnitScaleFactor"); fbx && cm && *cm > 0) {
        report.metres_per_unit = static_cast<float>(*cm / 100.0);  // FBX: centimetres per unit
        report.unit_source = UnitSource::format;
    } else if (const float eye_distance = glm::length(eyes[0].centre() - eyes[1].centre());
               !eyes[0].empty() && !eyes[1].empty() && eye_distance > 0.0f) {
        report.metres_per_unit = power_of_ten_towards(eye_distance, 0.063f);
        report.unit_source = UnitSource::eye_distance;
    } else {
        report.metres_per_unit = power_of_ten_towards(
            all.size().y > 0.0f ? all.size().y : glm::length(all.size()), 0.25f);
        report.unit_source = UnitSource::head_height;
    }

    FaceModel model;
    model.name = std::filesystem::path(path).stem().string();
    model.parts = finish_parts(kept, report.metres_per_unit, options.face_palette);
    result.model = std::move(model);
}

}  // namespace

const char* unit_source_name(UnitSource source) {
    switch (source) {
        case UnitSource::caller:
            return "given";
        case UnitSource::format:
            return "declared by the format";
        case UnitSource::eye_distance:
            return "guessed from the distance between the eyes";
        case UnitSource::head_height:
            return "guessed from the model's height";
    }
    return "given";
}

std::vector<std::string> importable_extensions() {
    Assimp::Importer importer;
    std::string list;
    importer.GetExtensionList(list);  // "*.3ds;*.obj;..."
    std::vector<std::string> out;
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ';')) {
        if (item.size() > 1 && item[0] == '*')
            out.push_back(lower(item.substr(1)));
    }
    return out;
}

namespace {

// The JSON of a glTF: the whole file, or a binary glTF's first chunk.
std::string_view gltf_json(const std::string& bytes, const std::string& extension) {
    if (extension == ".gltf")
        return bytes;
    if (extension != ".glb" || bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0)
        return {};
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, sizeof length);
    return std::string_view(bytes).substr(20, length);
}

// Assimp's part of the import, run in the child process: the scene through ConfinedIOSystem,
// then the FaceModel.
ModelImport import_with_assimp(const std::string& path, const std::string& bytes,
                               const ImportOptions& options) {
    ModelImport result;
    std::vector<std::string> logged_errors;
    Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0);
    Assimp::DefaultLogger::get()->attachStream(new CaptureStream(logged_errors),
                                               Assimp::Logger::Err);
    struct LoggerGuard {
        ~LoggerGuard() { Assimp::DefaultLogger::kill(); }
    } logger_guard;

    try {
        Assimp::Importer importer;
        auto* files = new ConfinedIOSystem(path, bytes);
        importer.SetIOHandler(files);  // the importer owns it
        // mien shades with smooth normals recomputed from the triangles and does not texture, so
        // normals, texture coordinates and the rest go before vertices are joined: what is left
        // joins by position into the modeller's own vertices (no seams at UV borders).
        importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                                    aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                        aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS |
                                        aiComponent_ANIMATIONS | aiComponent_TEXTURES |
                                        aiComponent_LIGHTS | aiComponent_CAMERAS);
        importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                    aiPrimitiveType_POINT | aiPrimitiveType_LINE);
        const unsigned flags = aiProcess_RemoveComponent | aiProcess_Triangulate |
                               aiProcess_SortByPType | aiProcess_JoinIdenticalVertices |
                               aiProcess_ValidateDataStructure;
        const aiScene* scene = nullptr;
        // Text saved as UTF-16 (3ds Max writes .ase that way on request): Assimp 5.2's own
        // conversion leaves such files empty, so they are converted to UTF-8 first.
        if (const std::optional<std::string> utf8 = utf16_to_utf8(bytes)) {
            std::string hint = extension_of(path);
            if (!hint.empty())
                hint.erase(0, 1);
            scene = importer.ReadFileFromMemory(utf8->data(), utf8->size(), flags, hint.c_str());
        } else {
            scene = importer.ReadFile(path, flags);
        }
        const auto damage = std::find_if(logged_errors.begin(), logged_errors.end(), is_damage);
        if (!files->refusals().empty()) {
            // Whatever Assimp made of the rest, a model that names files mien may not read is
            // refused as a whole. Assimp tries a name in several spellings (an .mtl beside the
            // model, in its parent...): the first refusal is the one the user wrote.
            const Refusal& refused = files->refusals().front();
            const std::size_t others = files->refusals().size() - 1;
            result.diagnostics.push_back(make_error(
                make_source(path, ""), reference_span(bytes, refused.requested, path),
                "the face model refers to '" + refused.requested +
                    "', which mien does not read: " + refused.problem,
                "a model may refer only to regular files inside its own folder (docs/limits.md, "
                "\"The path policy\")" +
                    (others ? "; " + std::to_string(others) + " more name" +
                                  (others == 1 ? " was" : "s were") + " refused"
                            : std::string())));
        } else if (!scene || !scene->mRootNode) {
            std::string reason = importer.GetErrorString();
            if (reason.empty())
                reason = "Assimp returned no scene";
            std::string hint;
            if (contains(reason, "No suitable reader")) {
                hint =
                    "mien reads what Assimp reads: .ase, .obj, .gltf, .glb, .fbx, .dae, "
                    ".ply and more";
            } else if (contains(reason, "No meshes remaining") || contains(reason, "no faces")) {
                hint =
                    "mien draws triangles; the meshes in this file seem to be only points or "
                    "lines";
            }
            result.diagnostics.push_back(
                file_error(path, "cannot import the face model: " + reason, hint));
        } else if (damage != logged_errors.end()) {
            result.diagnostics.push_back(
                file_error(path, "the face model is damaged: " + *damage,
                           "Assimp would carry on without the damaged part; mien does not guess"));
        } else {
            for (const std::string& message : logged_errors) {
                result.diagnostics.push_back(file_warning(path, "Assimp: " + message));
            }
            build_model(path, *scene, options, result);
        }
    } catch (const std::exception& e) {
        result.diagnostics.push_back(
            file_error(path, std::string("cannot import the face model: ") + e.what()));
        result.model.reset();
    }
    if (has_errors(result.diagnostics))
        result.model.reset();
    return result;
}

}  // namespace

ModelImport import_face_model(const std::string& path, const ImportOptions& options) {
    ModelImport result;
    const PathStatus status = path_status(path);
    std::string unreadable;
    switch (status.kind) {
        case PathKind::missing:
            unreadable = "no such file";
            break;
        case PathKind::unresolved:
            unreadable = status.problem;
            break;
        case PathKind::folder:
            unreadable = "this is a folder, not a file";
            break;
        case PathKind::other:
            unreadable = "not a regular file (a FIFO, a device or a socket)";
            break;
        case PathKind::file:
            break;
    }
    std::optional<std::string> read;
    if (unreadable.empty())
        read = read_input_file(path, input_limits::kModel, unreadable);
    if (!read) {
        result.diagnostics.push_back(file_error(path, "cannot read the face model: " + unreadable));
        return result;
    }
    const std::string& bytes = *read;
    const std::string extension = extension_of(path);

    if (const auto damage = impossible_count(bytes, extension)) {
        result.diagnostics.push_back(file_error(path, "the face model is damaged: " + *damage));
        return result;
    }
    if (const auto at = too_deep_json(gltf_json(bytes, extension))) {
        const bool text = extension == ".gltf";
        result.diagnostics.push_back(make_error(
            make_source(path, text ? bytes : std::string()), text ? Span{*at, *at + 1} : Span{},
            "the face model's JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels",
            "no real glTF nests so deep, and Assimp's JSON reader cannot survive it"));
        return result;
    }
    return import_in_child(path, bytes, [&] { return import_with_assimp(path, bytes, options); });
}

}  // namespace mien

#include "face/model_import.h"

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
namespace {

// ---------------------------------------------------------------------------------------------
// Names

std::string lower(std::string_view text) {
    std::string out(text);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool contains(std::string_view haystack, std::string_view needle) {
    return haystack.find(needle) != std::string_view::npos;
}

// Words of a name: split at non-letters and at lower-to-upper changes, so "M_ScleraLeft",
// "helper-l-eye" and "teeth_lower" all give their parts.
std::vector<std::string> words_of(std::string_view names) {
    std::vector<std::string> words;
    std::string word;
    char previous = 0;
    for (const char c : names) {
        const bool letter = std::isalnum(static_cast<unsigned char>(c)) != 0;
        const bool camel_break = letter && std::isupper(static_cast<unsigned char>(c)) &&
                                 std::islower(static_cast<unsigned char>(previous));
        if ((!letter || camel_break) && !word.empty()) {
            words.push_back(lower(word));
            word.clear();
        }
        if (letter)
            word += c;
        previous = c;
    }
    if (!word.empty())
        words.push_back(lower(word));
    return words;
}

bool has_word(const std::vector<std::string>& words, std::initializer_list<std::string_view> any) {
    for (const std::string& w : words) {
        for (std::string_view a : any) {
            if (w == a)
                return true;
        }
    }
    return false;
}

// ---------------------------------------------------------------------------------------------
// Colours

float srgb_to_linear(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 srgb_to_linear(glm::vec3 c) {
    return {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
}

// mien's face colours (linear RGB), used for recognised parts whose file colour is a neutral
// grey: an untextured grey skin would read as a clay bust, not as a face.
struct Palette {
    glm::vec3 skin = srgb_to_linear(glm::vec3(0.84f, 0.66f, 0.58f));
    glm::vec3 sclera = srgb_to_linear(glm::vec3(0.93f, 0.91f, 0.88f));
    glm::vec3 iris = srgb_to_linear(glm::vec3(0.38f, 0.27f, 0.17f));
    glm::vec3 limbus = srgb_to_linear(glm::vec3(0.16f, 0.11f, 0.08f));
    glm::vec3 pupil = glm::vec3(0.008f);
    glm::vec3 teeth = srgb_to_linear(glm::vec3(0.93f, 0.90f, 0.83f));
    glm::vec3 tongue = srgb_to_linear(glm::vec3(0.76f, 0.40f, 0.42f));
    glm::vec3 cavity = srgb_to_linear(glm::vec3(0.22f, 0.07f, 0.07f));
};

// Shading parameters per kind (see the renderer: specular 0.5 is a reflectance of 4 %).
Material material_for(PartKind kind, glm::vec3 colour) {
    Material m;
    m.base_colour = colour;
    switch (kind) {
        case PartKind::skin:
            m.roughness = 0.5f;
            m.specular = 0.35f;
            break;
        case PartKind::eye_left:
        case PartKind::eye_right:
            m.roughness = 0.06f;
            m.specular = 0.6f;
            break;
        case PartKind::teeth_upper:
        case PartKind::teeth_lower:
            m.roughness = 0.3f;
            m.specular = 0.5f;
            break;
        case PartKind::tongue:
            m.roughness = 0.3f;
            m.specular = 0.45f;
            break;
        case PartKind::mouth_cavity:
            m.roughness = 0.8f;
            m.specular = 0.2f;
            break;
        case PartKind::other:
            break;
    }
    return m;
}

bool is_neutral_grey(glm::vec3 c) {
    const float spread = std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b});
    return spread < 0.02f;
}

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

struct RawPart {
    MeshPart part;
    std::string names;            // mesh, material and node names, for guessing the kind
    glm::vec3 file_colour{0.6f};  // linear
    bool has_texture = false;
    bool kind_from_names = false;
};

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

struct Box {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{std::numeric_limits<float>::lowest()};
    void add(glm::vec3 p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    bool empty() const { return min.x > max.x; }
    glm::vec3 centre() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return max - min; }
};

Box box_of(const std::vector<glm::vec3>& positions) {
    Box box;
    for (const glm::vec3& p : positions)
        box.add(p);
    return box;
}

// Connected components of a part's triangles (vertices sharing triangles), as vertex labels.
std::vector<std::uint32_t> vertex_components(const MeshPart& part, std::uint32_t& count) {
    std::vector<std::uint32_t> parent(part.positions.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t v) {
        while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
        return v;
    };
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
        const std::uint32_t a = find(part.indices[t]);
        for (int k = 1; k < 3; ++k) {
            const std::uint32_t b = find(part.indices[t + k]);
            if (a != b)
                parent[b] = a;
        }
    }
    std::map<std::uint32_t, std::uint32_t> label;
    std::vector<std::uint32_t> out(part.positions.size());
    for (std::size_t v = 0; v < out.size(); ++v) {
        const auto [it, inserted] = label.emplace(find(static_cast<std::uint32_t>(v)),
                                                  static_cast<std::uint32_t>(label.size()));
        out[v] = it->second;
    }
    count = static_cast<std::uint32_t>(label.size());
    return out;
}

// The sub-part of `part` made of the vertices with keep[v]; indices renumbered.
MeshPart sub_part(const MeshPart& part, const std::vector<bool>& keep) {
    MeshPart out;
    out.name = part.name;
    out.kind = part.kind;
    out.material = part.material;
    std::vector<std::uint32_t> remap(part.positions.size(), UINT32_MAX);
    for (std::size_t v = 0; v < part.positions.size(); ++v) {
        if (!keep[v])
            continue;
        remap[v] = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(part.positions[v]);
        if (!part.colours.empty())
            out.colours.push_back(part.colours[v]);
    }
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
        if (!keep[part.indices[t]])
            continue;
        for (int k = 0; k < 3; ++k)
            out.indices.push_back(remap[part.indices[t + k]]);
    }
    return out;
}

// A teeth mesh that holds both rows (ICT's) is split, tooth by tooth, at the widest vertical gap
// between the teeth: the rig moves the lower row with the jaw.
std::vector<MeshPart> split_teeth_rows(const MeshPart& part) {
    std::uint32_t count = 0;
    const std::vector<std::uint32_t> component = vertex_components(part, count);
    if (count < 2)
        return {part};
    std::vector<Box> boxes(count);
    for (std::size_t v = 0; v < part.positions.size(); ++v)
        boxes[component[v]].add(part.positions[v]);
    std::vector<float> heights;
    for (const Box& b : boxes)
        heights.push_back(b.centre().y);
    std::vector<float> sorted = heights;
    std::sort(sorted.begin(), sorted.end());
    float best_gap = 0.0f, split = 0.0f;
    for (std::size_t i = 1; i < sorted.size(); ++i) {
        if (sorted[i] - sorted[i - 1] > best_gap) {
            best_gap = sorted[i] - sorted[i - 1];
            split = (sorted[i] + sorted[i - 1]) * 0.5f;
        }
    }
    std::vector<bool> upper(part.positions.size());
    for (std::size_t v = 0; v < upper.size(); ++v)
        upper[v] = heights[component[v]] > split;
    std::vector<bool> lower(upper.size());
    std::transform(upper.begin(), upper.end(), lower.begin(), [](bool u) { return !u; });
    MeshPart top = sub_part(part, upper);
    MeshPart bottom = sub_part(part, lower);
    if (top.indices.empty() || bottom.indices.empty())
        return {part};
    top.kind = PartKind::teeth_upper;
    bottom.kind = PartKind::teeth_lower;
    top.name += " (upper)";
    bottom.name += " (lower)";
    return {std::move(top), std::move(bottom)};
}

// An eyeball looks down +Z; its front may bulge (the cornea), so its centre is found from its
// width and its back rather than from the middle of its box.
struct Eyeball {
    glm::vec3 centre;
    float radius;
};

Eyeball eyeball_of(const std::vector<glm::vec3>& positions) {
    const Box box = box_of(positions);
    const float radius = std::max(box.size().x, box.size().y) * 0.5f;
    const glm::vec3 middle = box.centre();
    return {glm::vec3(middle.x, middle.y, box.min.z + radius), radius};
}

// Eyes without their own colours get a sclera, an iris and a pupil painted on the vertices,
// by the angle from the eye's forward axis (+Z, where the face looks): the iris spans about 29
// degrees (11.7 mm on a 24 mm ball), the pupil a third of that. A part named as the sclera stays
// white all over (its iris is another part); one named as the pupil is black.
void paint_eye(MeshPart& part, const std::string& names, const Palette& palette) {
    const std::vector<std::string> words = words_of(names);
    part.colours.resize(part.positions.size());
    if (has_word(words, {"sclera", "white"})) {
        std::fill(part.colours.begin(), part.colours.end(), palette.sclera);
        return;
    }
    if (has_word(words, {"pupil"})) {
        std::fill(part.colours.begin(), part.colours.end(), palette.pupil);
        return;
    }
    const Eyeball ball = eyeball_of(part.positions);
    for (std::size_t v = 0; v < part.positions.size(); ++v) {
        const glm::vec3 d = part.positions[v] - ball.centre;
        const float length = glm::length(d);
        const float angle = length > 0.0f ? std::acos(std::clamp(d.z / length, -1.0f, 1.0f)) : 3.0f;
        const float r = angle / glm::radians(29.0f);
        glm::vec3 c = palette.sclera;
        if (r < 0.36f) {
            c = palette.pupil;
        } else if (r < 0.86f) {
            c = palette.iris;
        } else if (r < 1.0f) {
            c = palette.limbus;
        }
        part.colours[v] = c;
    }
}

// Eyes modelled as a sclera ball around a separate iris ball (ICT's) have the sclera's front cap,
// the cornea, bulging in front of the iris; it needs a transparent shader, so mien opens it: the
// sclera triangles that stand out of the ball go (their vertices stay, so vertex counts are the
// modeller's).
void open_corneas(std::vector<RawPart>& parts) {
    for (const PartKind side : {PartKind::eye_left, PartKind::eye_right}) {
        RawPart* sclera = nullptr;
        bool has_iris = false;
        for (RawPart& r : parts) {
            if (r.part.kind != side)
                continue;
            const std::vector<std::string> words = words_of(r.names);
            if (has_word(words, {"sclera"}))
                sclera = &r;
            if (has_word(words, {"iris"}))
                has_iris = true;
        }
        if (!sclera || !has_iris)
            continue;
        const Eyeball ball = eyeball_of(sclera->part.positions);
        std::vector<std::uint32_t> kept;
        const std::vector<std::uint32_t>& indices = sclera->part.indices;
        const std::vector<glm::vec3>& positions = sclera->part.positions;
        for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
            const glm::vec3 c =
                (positions[indices[t]] + positions[indices[t + 1]] + positions[indices[t + 2]]) /
                3.0f;
            const bool cornea =
                c.z > ball.centre.z && glm::length(c - ball.centre) > ball.radius * 1.03f;
            if (!cornea)
                kept.insert(kept.end(), indices.begin() + t, indices.begin() + t + 3);
        }
        if (!kept.empty() && kept.size() < indices.size())
            sclera->part.indices = std::move(kept);
    }
}

// Parts that share a name, a kind and a colour (a mesh Assimp split, or instances of one mesh
// under a node) become one.
std::vector<MeshPart> merge_alike(std::vector<MeshPart> parts) {
    std::vector<MeshPart> out;
    for (MeshPart& part : parts) {
        auto same = std::find_if(out.begin(), out.end(), [&](const MeshPart& o) {
            return o.name == part.name && o.kind == part.kind &&
                   o.material.base_colour == part.material.base_colour &&
                   o.colours.empty() == part.colours.empty();
        });
        if (same == out.end()) {
            out.push_back(std::move(part));
            continue;
        }
        const auto base = static_cast<std::uint32_t>(same->positions.size());
        same->positions.insert(same->positions.end(), part.positions.begin(), part.positions.end());
        same->colours.insert(same->colours.end(), part.colours.begin(), part.colours.end());
        for (std::uint32_t i : part.indices)
            same->indices.push_back(base + i);
    }
    return out;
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

    // Kinds, and helpers left out.
    std::vector<RawPart> kept;
    for (RawPart& r : raw) {
        if (is_helper_part(r.names)) {
            if (std::find(result.report.skipped_parts.begin(), result.report.skipped_parts.end(),
                          r.part.name) == result.report.skipped_parts.end()) {
                result.report.skipped_parts.push_back(r.part.name);
            }
            continue;
        }
        const std::optional<PartKind> kind = guess_part_kind(r.names);
        r.kind_from_names = kind.has_value();
        r.part.kind = kind.value_or(PartKind::other);
        if (r.part.kind == PartKind::eye_left || r.part.kind == PartKind::eye_right) {
            // The subject's left is +X in the face frame.
            r.part.kind = box_of(r.part.positions).centre().x >= 0.0f ? PartKind::eye_left
                                                                      : PartKind::eye_right;
        }
        kept.push_back(std::move(r));
    }
    if (kept.empty()) {
        result.diagnostics.push_back(
            file_error(path, "the file has no triangle meshes to show",
                       raw.empty() ? "it holds only points, lines, cameras, lights or bones"
                                   : "every mesh in it is a helper or overlay mien leaves out"));
        return;
    }
    open_corneas(kept);
    // A face is mostly skin: with no part named as skin, the biggest unnamed part is.
    if (std::none_of(kept.begin(), kept.end(),
                     [](const RawPart& r) { return r.part.kind == PartKind::skin; })) {
        RawPart* biggest = nullptr;
        for (RawPart& r : kept) {
            if (r.kind_from_names)
                continue;
            if (!biggest || r.part.indices.size() > biggest->part.indices.size())
                biggest = &r;
        }
        if (biggest)
            biggest->part.kind = PartKind::skin;
    }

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

    // Parts: scale, split, colour, normals.
    const Palette palette;
    std::vector<MeshPart> parts;
    for (RawPart& r : kept) {
        for (glm::vec3& p : r.part.positions)
            p *= report.metres_per_unit;
        const bool recognised = r.part.kind != PartKind::other;
        const bool use_palette = options.face_palette && recognised && r.part.colours.empty() &&
                                 (r.has_texture || is_neutral_grey(r.file_colour));
        glm::vec3 colour = r.file_colour;
        if (use_palette) {
            switch (r.part.kind) {
                case PartKind::skin:
                    colour = palette.skin;
                    break;
                case PartKind::eye_left:
                case PartKind::eye_right:
                    colour = palette.sclera;
                    break;
                case PartKind::teeth_upper:
                case PartKind::teeth_lower:
                    colour = palette.teeth;
                    break;
                case PartKind::tongue:
                    colour = palette.tongue;
                    break;
                case PartKind::mouth_cavity:
                    colour = palette.cavity;
                    break;
                case PartKind::other:
                    break;
            }
        }
        r.part.material = material_for(r.part.kind, colour);
        const bool eye = r.part.kind == PartKind::eye_left || r.part.kind == PartKind::eye_right;
        if (eye && use_palette)
            paint_eye(r.part, r.names, palette);
        const std::vector<std::string> words = words_of(r.names);
        const bool row_named = has_word(words, {"upper", "lower", "top", "bottom", "bot"});
        if (r.part.kind == PartKind::teeth_upper && !row_named) {
            for (MeshPart& row : split_teeth_rows(r.part))
                parts.push_back(std::move(row));
        } else {
            parts.push_back(std::move(r.part));
        }
    }
    FaceModel model;
    model.name = std::filesystem::path(path).stem().string();
    model.parts = merge_alike(std::move(parts));
    for (MeshPart& part : model.parts)
        compute_normals(part.positions, part.indices, part.normals);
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

std::optional<PartKind> guess_part_kind(std::string_view names) {
    const std::vector<std::string> words = words_of(names);
    const std::string all = lower(names);
    // Order matters: "eyelashes" and "eyebrow" are not eyes, "mouth socket" is not skin.
    if (contains(all, "lash") || contains(all, "brow") || contains(all, "hair"))
        return std::nullopt;
    if (contains(all, "eyelid") || (has_word(words, {"lid", "lids"})))
        return PartKind::skin;
    if (contains(all, "tongue"))
        return PartKind::tongue;
    if (contains(all, "teeth") || contains(all, "tooth") || contains(all, "dental")) {
        if (has_word(words, {"lower", "bottom", "bot", "mandibular"}))
            return PartKind::teeth_lower;
        return PartKind::teeth_upper;
    }
    if (has_word(words, {"gum", "gums", "gingiva"}))
        return PartKind::tongue;
    if ((contains(all, "mouth") &&
         has_word(words, {"cavity", "socket", "inside", "interior", "inner", "bag"})) ||
        has_word(words, {"oral", "throat", "pharynx"})) {
        return PartKind::mouth_cavity;
    }
    if (contains(all, "sclera") || contains(all, "iris") || contains(all, "pupil") ||
        contains(all, "eyeball") || has_word(words, {"eye", "eyes", "eyel", "eyer"})) {
        return PartKind::eye_left;
    }
    if (has_word(words, {"skin", "face", "head", "body", "neck", "ear", "ears", "lip", "lips",
                         "backhead", "scalp", "nose"})) {
        return PartKind::skin;
    }
    return std::nullopt;
}

bool is_helper_part(std::string_view names) {
    const std::vector<std::string> words = words_of(names);
    const std::string all = lower(names);
    if (has_word(words, {"joint"}))
        return true;  // MakeHuman's joint marker cubes
    if (has_word(words, {"helper"}) && has_word(words, {"tights", "skirt", "hair", "genital"})) {
        return true;  // MakeHuman's clothing and hair proxies
    }
    // Eyelashes are strips that need an alpha texture; opaque they read as thick black liner.
    if (contains(all, "lash"))
        return true;
    return contains(all, "occlusion") || contains(all, "eyeblend") ||
           (has_word(words, {"eye"}) && has_word(words, {"blend"})) || contains(all, "lacrimal") ||
           contains(all, "tearline") || contains(all, "cornea");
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

#include "render/renderer.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <limits>
#include <string>

#include "render/gl.h"
#include "render/shaders.h"

namespace mien {

struct Renderer::GpuPart {
    GLuint vertex_array = 0;
    GLuint positions = 0, normals = 0, colours = 0, indices = 0;
    GLuint rest = 0;  // the skin's positions at rest, where wrinkles are placed (0: not skin)
    GLsizei index_count = 0;
    bool has_colours = false;
    int shading = shaders::kShadingPlain;
    glm::vec3 base_colour{0.8f};
    float roughness = 0.6f;
    float f0 = 0.04f;
    // Back faces are skipped where they cannot be seen: a consistently wound part whose front
    // faces point outwards (skin, eyes, teeth). Seen from inside (the mouth cavity) or wound
    // any old way (many imported models), both sides are drawn.
    bool cull_back_faces = false;
};

namespace {

GLuint compile(GLenum type, const char* source, const char* name, std::string& error) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        error = std::string(name) + ": " + log;
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

GLuint link(const char* vertex, const char* fragment, const char* name, std::string& error) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name, error);
    if (!vs)
        return 0;
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, name, error);
    if (!fs) {
        glDeleteShader(vs);
        return 0;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program, length, nullptr, log.data());
        error = std::string(name) + " (link): " + log;
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

GLint location(GLuint program, const char* name) {
    return glGetUniformLocation(program, name);
}

int shading_for(PartKind kind) {
    switch (kind) {
        case PartKind::skin:
            return shaders::kShadingSkin;
        case PartKind::eye_left:
        case PartKind::eye_right:
            return shaders::kShadingEye;
        case PartKind::teeth_upper:
        case PartKind::teeth_lower:
            return shaders::kShadingTeeth;
        case PartKind::tongue:
            return shaders::kShadingTongue;
        case PartKind::mouth_cavity:
            return shaders::kShadingCavity;
        case PartKind::other:
            return shaders::kShadingPlain;
    }
    return shaders::kShadingPlain;
}

void set_culling(bool cull) {
    if (cull) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
}

bool is_interior(PartKind kind) {
    return kind == PartKind::teeth_upper || kind == PartKind::teeth_lower ||
           kind == PartKind::tongue || kind == PartKind::mouth_cavity;
}

// True when every edge is used at most once in each direction (the triangles agree on their
// orientation) and the enclosed volume is positive (their fronts face outwards).
bool outward_and_consistent(const std::vector<glm::vec3>& positions,
                            const std::vector<std::uint32_t>& indices) {
    std::vector<std::uint64_t> edges;
    edges.reserve(indices.size());
    double volume = 0.0;
    glm::dvec3 centre(0.0);
    for (const glm::vec3& p : positions)
        centre += glm::dvec3(p);
    centre /= double(std::max<std::size_t>(positions.size(), 1));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            const std::uint64_t a = indices[t + k], b = indices[t + (k + 1) % 3];
            edges.push_back(a << 32 | b);
        }
        const glm::dvec3 a = glm::dvec3(positions[indices[t]]) - centre;
        const glm::dvec3 b = glm::dvec3(positions[indices[t + 1]]) - centre;
        const glm::dvec3 c = glm::dvec3(positions[indices[t + 2]]) - centre;
        volume += glm::dot(a, glm::cross(b, c));
    }
    std::sort(edges.begin(), edges.end());
    return std::adjacent_find(edges.begin(), edges.end()) == edges.end() && volume > 0.0;
}

// Back faces are skipped where its maker says they cannot be seen or its winding proves it.
bool culls_back_faces(const MeshPart& part) {
    return part.seen_from_outside || outward_and_consistent(part.positions, part.indices);
}

// A vertex attribute of three floats per vertex, in a buffer of its own bound to the vertex
// array being made; `data` may be null (storage only).
GLuint attribute_buffer(GLuint location, const glm::vec3* data, std::size_t count, GLenum usage) {
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * sizeof(glm::vec3)), data, usage);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    return buffer;
}

// The triangles' indices, bound to the vertex array being made.
GLuint index_buffer(const std::vector<std::uint32_t>& indices) {
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    return buffer;
}

}  // namespace

std::unique_ptr<Renderer> Renderer::create(std::vector<Diagnostic>& diagnostics) {
    std::unique_ptr<Renderer> r(new Renderer());
    std::string error;
    if (r->mesh_program_for(r->quality_.shadow_taps, false, 0, &error) &&
        r->mesh_program_for(r->quality_.shadow_taps, false, 2, &error)) {
        r->depth_program_ =
            link(shaders::kDepthVertex, shaders::kDepthFragment, "shadow shader", error);
    }
    if (r->depth_program_) {
        r->background_program_ = link(shaders::kBackgroundVertex, shaders::kBackgroundFragment,
                                      "background shader", error);
    }
    if (!r->background_program_) {
        diagnostics.push_back(
            make_error(nullptr, {}, "the renderer's shaders do not compile: " + error));
        return nullptr;
    }
    glGenVertexArrays(1, &r->empty_vertex_array_);

    // The key light's shadow maps: depth compared in the sampler, filtered, and "lit" outside.
    // Two, so that a frame's shadow pass need not wait for the last frame to be rasterised
    // (set_shadow_maps); the second gets its storage only when asked for.
    glGenTextures(2, r->shadow_textures_);
    glGenFramebuffers(2, r->shadow_framebuffers_);
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    bool complete = true;
    for (int i = 0; i < 2; ++i) {
        glBindTexture(GL_TEXTURE_2D, r->shadow_textures_[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenSamplers(1, &r->depth_sampler_);
    glSamplerParameteri(r->depth_sampler_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(r->depth_sampler_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glSamplerParameteri(r->depth_sampler_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glSamplerParameteri(r->depth_sampler_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float far_border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glSamplerParameterfv(r->depth_sampler_, GL_TEXTURE_BORDER_COLOR, far_border);
    glSamplerParameteri(r->depth_sampler_, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    // Storage of the smallest size, to ask the driver whether it can draw into such a map: the
    // real storage comes with the first frame, at the quality then chosen (ensure_shadow_maps),
    // so that a video does not first pay for a still's large maps.
    r->allocate_shadow_maps(2, 1);
    for (int i = 0; i < 2; ++i) {
        glBindFramebuffer(GL_FRAMEBUFFER, r->shadow_framebuffers_[i]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D,
                               r->shadow_textures_[i], 0);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        complete = complete && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (!complete) {
        diagnostics.push_back(
            make_error(nullptr, {}, "the driver cannot render the shadow map (depth texture)"));
        return nullptr;
    }
    return r;
}

int Renderer::wrinkle_slots(std::size_t wrinkles) {
    if (wrinkles == 0)
        return 0;
    int slots = 2;
    while (slots < kMaxWrinkles && std::size_t(slots) < wrinkles)
        slots *= 2;
    return std::min(slots, kMaxWrinkles);
}

GLuint Renderer::mesh_program_for(int shadow_taps, bool per_vertex, int wrinkles,
                                  std::string* error) {
    const int key = (wrinkles * 64 + shadow_taps) * 2 + (per_vertex ? 1 : 0);
    for (const auto& [k, program] : mesh_programs_) {
        if (k == key)
            return program;
    }
    std::string source = shaders::kMeshFragment;
    const std::size_t line_end = source.find('\n');  // after #version
    source.insert(line_end + 1, "#define SHADOW_TAPS " + std::to_string(shadow_taps) + "\n" +
                                    "#define WRINKLES " + std::to_string(wrinkles) + "\n" +
                                    (per_vertex ? "#define LIT_PER_VERTEX\n" : ""));
    std::string problem;
    const GLuint program =
        per_vertex
            ? link(source.c_str(), shaders::kMeshLitFragment, "mesh shader (per vertex)", problem)
            : link(shaders::kMeshVertex, source.c_str(), "mesh shader", problem);
    if (error)
        *error = problem;
    if (program)
        mesh_programs_.emplace_back(key, program);
    return program;
}

void Renderer::allocate_shadow_maps(int count, int size) {
    // Storage given anew keeps the textures attached to their framebuffers.
    for (int i = 0; i < count; ++i) {
        glBindTexture(GL_TEXTURE_2D, shadow_textures_[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT,
                     GL_UNSIGNED_INT, nullptr);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    allocated_shadow_maps_ = count;
    allocated_shadow_size_ = size;
    shadow_.valid = false;
}

void Renderer::ensure_shadow_maps() {
    if (allocated_shadow_maps_ != shadow_maps_ ||
        allocated_shadow_size_ != quality_.shadow_map_size)
        allocate_shadow_maps(shadow_maps_, quality_.shadow_map_size);
}

void Renderer::set_shadow_maps(int count) {
    const int wanted = std::clamp(count, 1, 2);
    if (wanted == shadow_maps_)
        return;
    shadow_maps_ = wanted;
    shadow_current_ = 0;
    shadow_.valid = false;
}

void Renderer::set_quality(const RenderQuality& quality) {
    RenderQuality wanted = quality;
    wanted.shadow_map_size = std::clamp(wanted.shadow_map_size, 256, 4096);
    wanted.shadow_taps = wanted.shadow_taps <= 4 ? 4 : 16;
    const bool resize = wanted.shadow_map_size != quality_.shadow_map_size;
    if (resize || wanted.interior_casts_shadows != quality_.interior_casts_shadows)
        shadow_.valid = false;
    quality_ = wanted;
}

Renderer::~Renderer() {
    release_parts();
    release_caster();
    for (const auto& [taps, program] : mesh_programs_)
        glDeleteProgram(program);
    glDeleteProgram(depth_program_);
    glDeleteProgram(background_program_);
    glDeleteVertexArrays(1, &empty_vertex_array_);
    glDeleteFramebuffers(2, shadow_framebuffers_);
    glDeleteTextures(2, shadow_textures_);
    glDeleteSamplers(1, &depth_sampler_);
}

void Renderer::release_caster() {
    for (CasterPart& p : caster_) {
        glDeleteVertexArrays(1, &p.vertex_array);
        const GLuint buffers[2] = {p.positions, p.indices};
        glDeleteBuffers(2, buffers);
    }
    caster_.clear();
}

void Renderer::set_shadow_caster(const FaceModel* caster) {
    release_caster();
    shadow_.valid = false;
    if (!caster)
        return;
    for (const MeshPart& part : caster->parts) {
        CasterPart gpu;
        glGenVertexArrays(1, &gpu.vertex_array);
        glBindVertexArray(gpu.vertex_array);
        gpu.positions =
            attribute_buffer(0, part.positions.data(), part.positions.size(), GL_DYNAMIC_DRAW);
        gpu.indices = index_buffer(part.indices);
        gpu.index_count = static_cast<int>(part.indices.size());
        gpu.vertex_count = part.positions.size();
        gpu.cull_back_faces = culls_back_faces(part);
        gpu.interior = is_interior(part.kind);
        glBindVertexArray(0);
        caster_.push_back(gpu);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

bool Renderer::update_shadow_caster(const Pose& pose) {
    if (pose.positions.size() != caster_.size())
        return false;
    for (std::size_t i = 0; i < caster_.size(); ++i) {
        if (pose.positions[i].size() != caster_[i].vertex_count)
            return false;
    }
    for (std::size_t i = 0; i < caster_.size(); ++i) {
        glBindBuffer(GL_ARRAY_BUFFER, caster_[i].positions);
        glBufferSubData(GL_ARRAY_BUFFER, 0,
                        static_cast<GLsizeiptr>(pose.positions[i].size() * sizeof(glm::vec3)),
                        pose.positions[i].data());
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return true;
}

void Renderer::release_parts() {
    for (GpuPart& p : parts_) {
        glDeleteVertexArrays(1, &p.vertex_array);
        const GLuint buffers[5] = {p.positions, p.normals, p.colours, p.indices, p.rest};
        glDeleteBuffers(5, buffers);
    }
    parts_.clear();
}

void Renderer::upload(const FaceModel& model) {
    release_parts();
    shadow_.valid = false;
    model_ = model;
    for (const MeshPart& part : model_.parts) {
        GpuPart gpu;
        glGenVertexArrays(1, &gpu.vertex_array);
        glBindVertexArray(gpu.vertex_array);
        // Positions and normals change every frame when the face moves.
        const std::size_t n = part.positions.size();
        gpu.positions = attribute_buffer(0, part.positions.data(), n, GL_DYNAMIC_DRAW);
        gpu.normals = attribute_buffer(1, nullptr, n, GL_DYNAMIC_DRAW);
        gpu.has_colours = part.colours.size() == n && !part.colours.empty();
        if (gpu.has_colours)
            gpu.colours = attribute_buffer(2, part.colours.data(), n, GL_STATIC_DRAW);
        // Wrinkles are placed on the skin at rest and move with it.
        if (part.kind == PartKind::skin)
            gpu.rest = attribute_buffer(3, part.positions.data(), n, GL_STATIC_DRAW);
        gpu.indices = index_buffer(part.indices);
        gpu.index_count = static_cast<GLsizei>(part.indices.size());
        gpu.shading = shading_for(part.kind);
        gpu.base_colour = part.material.base_colour;
        gpu.roughness = std::clamp(part.material.roughness, 0.02f, 1.0f);
        // Material::specular 0.5 means a reflectance of 4 % (water, skin, enamel are 2-5 %).
        gpu.f0 = std::clamp(part.material.specular, 0.0f, 1.0f) * 0.08f;
        gpu.cull_back_faces = culls_back_faces(part);
        glBindVertexArray(0);
        parts_.push_back(gpu);
    }
    update(rest_pose(model_));
}

bool Renderer::update(const Pose& pose) {
    if (pose.positions.size() != model_.parts.size())
        return false;
    for (std::size_t i = 0; i < model_.parts.size(); ++i) {
        if (pose.positions[i].size() != model_.parts[i].positions.size())
            return false;
    }
    // The pose goes straight to the GPU (it is a frame's worth of vertices: no copy is kept);
    // only normals the pose lacks are computed, into a buffer kept between frames.
    computed_normals_.resize(pose.positions.size());
    bounds_ = {};
    interior_ = {};
    for (std::size_t i = 0; i < model_.parts.size(); ++i) {
        const std::vector<glm::vec3>* normals =
            i < pose.normals.size() ? &pose.normals[i] : nullptr;
        if (!normals || normals->size() != pose.positions[i].size()) {
            compute_normals(pose.positions[i], model_.parts[i].indices, computed_normals_[i]);
            normals = &computed_normals_[i];
        }
        for (const glm::vec3& p : pose.positions[i]) {
            bounds_.add(p);
            if (is_interior(model_.parts[i].kind))
                interior_.add(p);
        }
        const auto bytes = static_cast<GLsizeiptr>(pose.positions[i].size() * sizeof(glm::vec3));
        glBindBuffer(GL_ARRAY_BUFFER, parts_[i].positions);
        glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, pose.positions[i].data());
        glBindBuffer(GL_ARRAY_BUFFER, parts_[i].normals);
        glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, normals->data());
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    framing_ = head_bounds(model_, pose);
    // Kept for the draws (a frame's few wrinkles: the vector's storage is reused).
    wrinkles_.assign(pose.wrinkles.begin(),
                     pose.wrinkles.begin() +
                         std::ptrdiff_t(std::min<std::size_t>(pose.wrinkles.size(), kMaxWrinkles)));
    return true;
}

void Renderer::draw_shadow_map(const glm::mat4& light_view_projection) {
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_framebuffers_[shadow_current_]);
    glViewport(0, 0, quality_.shadow_map_size, quality_.shadow_map_size);
    glDisable(GL_SCISSOR_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    // Slope-scaled offset keeps lit surfaces from shadowing themselves (shadow acne).
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    glUseProgram(depth_program_);
    glUniformMatrix4fv(location(depth_program_, "u_light_view_projection"), 1, GL_FALSE,
                       glm::value_ptr(light_view_projection));
    auto cast = [&](bool interior, bool cull_back_faces, unsigned vertex_array, int index_count) {
        if (interior && !quality_.interior_casts_shadows)
            return;
        set_culling(cull_back_faces);
        glBindVertexArray(vertex_array);
        glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);
    };
    if (!caster_.empty()) {
        for (const CasterPart& p : caster_)
            cast(p.interior, p.cull_back_faces, p.vertex_array, p.index_count);
    } else {
        for (std::size_t i = 0; i < parts_.size(); ++i) {
            const GpuPart& p = parts_[i];
            cast(is_interior(model_.parts[i].kind), p.cull_back_faces, p.vertex_array,
                 p.index_count);
        }
    }
    set_culling(false);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::draw(const Camera& camera, const Lights& lights, const Viewport& viewport,
                    const Background& background) {
    draw_scene(camera, lights, viewport, viewport, &background);
}

Viewport Renderer::draw_face(const Camera& camera, const Lights& lights, const Viewport& viewport) {
    const Viewport covered = covered_region(camera, viewport);
    if (covered.width > 0 && covered.height > 0)
        draw_scene(camera, lights, viewport, covered, nullptr);
    return covered;
}

Viewport Renderer::covered_region(const Camera& camera, const Viewport& viewport) const {
    if (bounds_.empty())
        return {viewport.x, viewport.y, 0, 0};
    const glm::mat4 view_projection = camera.projection(viewport.aspect()) * camera.view();
    glm::vec2 low(std::numeric_limits<float>::max()), high(std::numeric_limits<float>::lowest());
    int behind = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec4 clip = view_projection * glm::vec4(bounds_.corner(corner), 1.0f);
        if (clip.w <= 1e-6f) {
            ++behind;
            continue;
        }
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        low = glm::min(low, ndc);
        high = glm::max(high, ndc);
    }
    if (behind == 8)
        return {viewport.x, viewport.y, 0, 0};
    if (behind > 0)
        return viewport;  // the box reaches behind the eye: its picture is unbounded
    // Two pixels more on every side: rasterisation rounds, and MSAA samples reach past centres.
    const auto to_pixel_x = [&](float n) {
        return viewport.x + (n * 0.5f + 0.5f) * viewport.width;
    };
    const auto to_pixel_y = [&](float n) {
        return viewport.y + (n * 0.5f + 0.5f) * viewport.height;
    };
    const int x0 = std::max(viewport.x, int(std::floor(to_pixel_x(low.x))) - 2);
    const int y0 = std::max(viewport.y, int(std::floor(to_pixel_y(low.y))) - 2);
    const int x1 = std::min(viewport.x + viewport.width, int(std::ceil(to_pixel_x(high.x))) + 2);
    const int y1 = std::min(viewport.y + viewport.height, int(std::ceil(to_pixel_y(high.y))) + 2);
    if (x1 <= x0 || y1 <= y0)
        return {viewport.x, viewport.y, 0, 0};
    return {x0, y0, x1 - x0, y1 - y0};
}

void Renderer::draw_background(const Viewport& viewport, const Background& background) {
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    fill_background(viewport, background);
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
}

void Renderer::fill_background(const Viewport& viewport, const Background& background) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glUseProgram(background_program_);
    glUniform4f(location(background_program_, "u_viewport"), float(viewport.x), float(viewport.y),
                float(viewport.width), float(viewport.height));
    glUniform3fv(location(background_program_, "u_top"), 1, glm::value_ptr(background.top));
    glUniform3fv(location(background_program_, "u_bottom"), 1, glm::value_ptr(background.bottom));
    glBindVertexArray(empty_vertex_array_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void Renderer::draw_scene(const Camera& camera, const Lights& lights, const Viewport& viewport,
                          const Viewport& scissor, const Background* background) {
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);

    // The key light's view: an orthographic box around the head (around everything when there
    // is no head to find), so the shadow map's texels go where the picture looks.
    const glm::vec3 l = glm::normalize(lights.key.towards_light);
    const bool reuse_shadow = shadow_.valid && shadow_.frames_old + 1 < quality_.shadow_refresh &&
                              glm::dot(l, shadow_.towards_light) > 0.99999f;
    if (reuse_shadow) {
        ++shadow_.frames_old;  // drawn with its own view, so only late, never misplaced
    } else {
        const Bounds& focus = framing_.empty() ? bounds_ : framing_;
        const float radius = std::max(focus.radius(), 1e-3f) * 1.15f;
        const glm::vec3 centre = focus.centre();
        const glm::vec3 helper_up = std::abs(l.y) > 0.95f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        const float reach = std::max(bounds_.radius(), radius) * 2.0f;
        const glm::mat4 light_view = glm::lookAt(centre + l * reach, centre, helper_up);
        const glm::mat4 light_projection =
            glm::ortho(-radius, radius, -radius, radius, 0.0f, reach * 2.0f);
        ensure_shadow_maps();
        shadow_ = {light_projection * light_view, l, radius, reach, 0, !parts_.empty()};
        shadow_current_ = (shadow_current_ + 1) % shadow_maps_;
        if (!parts_.empty())
            draw_shadow_map(shadow_.view_projection);
    }
    const glm::mat4& light_view_projection = shadow_.view_projection;
    const float radius = shadow_.radius, reach = shadow_.reach;

    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(scissor.x, scissor.y, scissor.width, scissor.height);
    if (background) {
        glClear(GL_DEPTH_BUFFER_BIT);
        fill_background(viewport, *background);
    } else {
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }

    if (!parts_.empty()) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        const glm::mat4 view_projection = camera.projection(viewport.aspect()) * camera.view();
        // The wrinkles' programs have room for the frame's count rounded up to a power of two
        // (2 to kMaxWrinkles), the rest of the room filled with flat patches.
        const int slots = wrinkles_enabled_ ? wrinkle_slots(wrinkles_.size()) : 0;
        wrinkle_uniforms_.assign(std::size_t(slots) * 4, glm::vec4(0.0f));
        for (std::size_t w = 0; w < wrinkles_.size() && int(w) < slots; ++w) {
            const WrinkleShape& k = wrinkles_[w];
            wrinkle_uniforms_[w * 4] = glm::vec4(k.centre, k.depth);
            wrinkle_uniforms_[w * 4 + 1] = glm::vec4(k.across, k.creases_across);
            wrinkle_uniforms_[w * 4 + 2] = glm::vec4(k.along, k.creases_along);
            wrinkle_uniforms_[w * 4 + 3] = glm::vec4(k.out, k.depth_mm);
        }
        // Every program used this frame gets the same uniforms once, when it is first used.
        GLuint current = 0;
        std::vector<GLuint> prepared;
        auto use = [&](GLuint program) {
            if (program == current)
                return;
            glUseProgram(program);
            current = program;
            if (std::find(prepared.begin(), prepared.end(), program) != prepared.end())
                return;
            prepared.push_back(program);
            glUniformMatrix4fv(location(program, "u_view_projection"), 1, GL_FALSE,
                               glm::value_ptr(view_projection));
            glUniformMatrix4fv(location(program, "u_light_view_projection"), 1, GL_FALSE,
                               glm::value_ptr(light_view_projection));
            glUniform3fv(location(program, "u_eye"), 1, glm::value_ptr(camera.eye));
            const DirectionalLight* all[3] = {&lights.key, &lights.fill, &lights.rim};
            glm::vec3 directions[3], radiance[3];
            for (int i = 0; i < 3; ++i) {
                directions[i] = glm::normalize(all[i]->towards_light);
                radiance[i] = all[i]->colour * all[i]->intensity;
            }
            glUniform3fv(location(program, "u_light_direction"), 3, glm::value_ptr(directions[0]));
            glUniform3fv(location(program, "u_light_radiance"), 3, glm::value_ptr(radiance[0]));
            glUniform3fv(location(program, "u_sky"), 1, glm::value_ptr(lights.sky));
            glUniform3fv(location(program, "u_ground"), 1, glm::value_ptr(lights.ground));
            glUniform1f(location(program, "u_exposure"), lights.exposure);
            // The mouth interior: from the front of the teeth back over about a mouth's depth.
            const float interior_front = interior_.empty() ? bounds_.max.z : interior_.max.z;
            const float interior_depth =
                interior_.empty() ? 1.0f : std::max(interior_.size().z * 0.6f, 1e-3f);
            glUniform1f(location(program, "u_interior_front"), interior_front);
            glUniform1f(location(program, "u_interior_depth"), interior_depth);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, shadow_textures_[shadow_current_]);
            glUniform1i(location(program, "u_shadow_map"), 0);
            glUniform1i(location(program, "u_shadow_depths"), 1);
            glUniform1f(location(program, "u_shadow_texel"),
                        2.0f * radius / float(quality_.shadow_map_size));
            glUniform1f(location(program, "u_shadow_softness"), std::max(radius * 0.02f, 1e-4f));
            glUniform1f(location(program, "u_shadow_depth"), reach * 2.0f);
            // The painted brows (FaceModel::brows), four vec4 each; none: opacity 0.
            glm::vec4 brows[8] = {};
            for (std::size_t b = 0; b < std::min<std::size_t>(model_.brows.size(), 2); ++b) {
                const PaintedBrow& k = model_.brows[b];
                brows[b * 4] = glm::vec4(k.inner, k.inner_half_width);
                brows[b * 4 + 1] = glm::vec4(k.middle, k.outer_half_width);
                brows[b * 4 + 2] = glm::vec4(k.outer, k.opacity);
                brows[b * 4 + 3] = glm::vec4(k.colour, 0.0f);
            }
            glUniform4fv(location(program, "u_brow"), 8, glm::value_ptr(brows[0]));
            // Only the skin's programs have wrinkles (location -1 elsewhere: ignored).
            if (slots > 0) {
                glUniform4fv(location(program, "u_wrinkle"), slots * 4,
                             glm::value_ptr(wrinkle_uniforms_[0]));
            }
        };
        // In motion, parts seen from the front only are lit per vertex (the mesh is dense
        // enough that it does not show); the eyes keep their per-pixel wet highlight.
        const bool motion = quality_.shadow_taps <= 4;
        // The skin is drawn with the wrinkles' program, everything else (eyes, teeth, the mouth's
        // inside) without: their pixels and vertices need not evaluate wrinkles that are not on
        // them.
        const GLuint per_pixel = mesh_program_for(quality_.shadow_taps, false, 0);
        const GLuint per_vertex = motion ? mesh_program_for(quality_.shadow_taps, true, 0) : 0;
        const GLuint skin_per_pixel =
            slots > 0 ? mesh_program_for(quality_.shadow_taps, false, slots) : per_pixel;
        const GLuint skin_per_vertex =
            slots > 0 && motion ? mesh_program_for(quality_.shadow_taps, true, slots) : per_vertex;
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, shadow_textures_[shadow_current_]);
        glBindSampler(1, depth_sampler_);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, shadow_textures_[shadow_current_]);
        for (const GpuPart& p : parts_) {
            const bool lit_per_vertex =
                per_vertex != 0 && p.cull_back_faces && p.shading != shaders::kShadingEye;
            if (p.rest)
                use(lit_per_vertex ? skin_per_vertex : skin_per_pixel);
            else
                use(lit_per_vertex ? per_vertex : per_pixel);
            glUniform1i(location(current, "u_shading"), p.shading);
            glUniform1i(location(current, "u_paint_brows"), p.rest ? 1 : 0);
            glUniform1f(location(current, "u_roughness"), p.roughness);
            glUniform1f(location(current, "u_f0"), p.f0);
            set_culling(p.cull_back_faces);
            glBindVertexArray(p.vertex_array);
            // Parts without vertex colours use one colour: the attribute's constant value.
            if (!p.has_colours)
                glVertexAttrib3f(2, p.base_colour.r, p.base_colour.g, p.base_colour.b);
            if (!p.rest)
                glVertexAttrib3f(3, 0.0f, 0.0f, 0.0f);
            glDrawElements(GL_TRIANGLES, p.index_count, GL_UNSIGNED_INT, nullptr);
        }
        glBindTexture(GL_TEXTURE_2D, 0);
        glActiveTexture(GL_TEXTURE1);
        glBindSampler(1, 0);
        glBindTexture(GL_TEXTURE_2D, 0);
        glActiveTexture(GL_TEXTURE0);
        set_culling(false);
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
}

}  // namespace mien

#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "face/face_model.h"
#include "render/camera.h"
#include "render/lights.h"
#include "source/diagnostic.h"

// mien's one renderer, used by the live player (a GLFW window) and by headless rendering (an
// EGL offscreen context): OpenGL 3.3 core, a shadowed key light plus fill and rim, shading by
// part kind (skin, eyes, teeth, tongue, mouth cavity), a gradient background. It draws into
// whatever framebuffer is bound; the caller owns the context and the framebuffer.
namespace mien {

// A rectangle of the bound framebuffer, in pixels from its bottom-left corner (OpenGL's way).
struct Viewport {
    int x = 0;
    int y = 0;
    int width = 1;
    int height = 1;
    float aspect() const { return height > 0 ? float(width) / float(height) : 1.0f; }
};

// How much the renderer spends on a frame. Stills can afford the soft 16-tap shadow; a face in
// motion (the player, videos) cannot on a software rasteriser, where those taps are most of a
// frame's cost, and the eye does not see the grain of fewer taps while it moves.
//
// The shadow pass is a second trip of every triangle through llvmpipe's single-threaded vertex
// stage, a quarter of a motion frame. So in motion the teeth, tongue and mouth cavity cast no
// shadow (the skin around them is what darkens the mouth), and the interactive player redraws
// the map only every other frame while the light stays put (a shadow one frame late at 60 fps
// does not show; videos redraw it every frame, so each frame depends on its time alone).
struct RenderQuality {
    int shadow_map_size = 2048;  // texels per side of the key light's shadow map
    int shadow_taps = 16;        // filter taps per pixel: 4 (fixed) or 16 (turned per pixel)
    bool interior_casts_shadows = true;  // teeth, tongue, mouth cavity in the shadow pass
    int shadow_refresh = 1;              // draw the shadow map on every n-th frame (1: always)

    static RenderQuality still() { return {}; }
    static RenderQuality motion() { return {512, 4, false, 1}; }
    static RenderQuality interactive() { return {512, 4, false, 2}; }
};

class Renderer {
  public:
    // Compiles the shaders in the current context; nullptr with an error diagnostic (the
    // driver's log) when it cannot. The renderer must be used and destroyed with that context
    // current.
    static std::unique_ptr<Renderer> create(std::vector<Diagnostic>& diagnostics);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Replaces the model: triangles, kinds, colours and materials go to the GPU once; the
    // model's rest pose is shown until update().
    void upload(const FaceModel& model);
    // New positions and normals for every part, laid out as the uploaded model's parts (a Pose
    // from the rig). Parts whose normals are missing get them computed here. False, and nothing
    // changes, when the layout does not match.
    bool update(const Pose& pose);

    // Clears `viewport` to the background and draws the face into it.
    void draw(const Camera& camera, const Lights& lights, const Viewport& viewport,
              const Background& background = {});
    // The two halves of draw(), for pictures that are read back: the face alone over transparent
    // black (colour premultiplied by coverage, alpha the coverage) to be laid over a picture of
    // the background drawn once (composite_over in render/image.h). llvmpipe shades the
    // background's every pixel, which cost a 1280x720 video frame as much CPU as the shadow pass.
    // draw_face() clears and draws only the part of `viewport` the face can cover (the box of
    // its pose seen through the camera) and returns that part: the rest of the viewport keeps
    // what it held. A head fills a quarter of a video frame, and llvmpipe's clearing, and the
    // reading back, cost by the pixel.
    Viewport draw_face(const Camera& camera, const Lights& lights, const Viewport& viewport);
    void draw_background(const Viewport& viewport, const Background& background);
    // The part of `viewport` that the current pose can cover through `camera` (all of it when
    // the pose reaches behind the camera; an empty part, width 0, when it is wholly outside).
    Viewport covered_region(const Camera& camera, const Viewport& viewport) const;

    // A coarser stand-in for the model in the shadow pass (mien's default head's light version:
    // its nodes lie on the full head's surface, so the shadows are the same), which halves that
    // pass's triangles; nullptr: the model casts its own shadow. Its pose comes with
    // update_shadow_caster() (positions only), laid out as its parts.
    void set_shadow_caster(const FaceModel* caster);
    bool update_shadow_caster(const Pose& pose);

    void set_quality(const RenderQuality& quality);
    // Whether the pose's wrinkles are drawn (on by default; off to compare, `--no-wrinkles`).
    void set_wrinkles(bool enabled) { wrinkles_enabled_ = enabled; }
    bool wrinkles() const { return wrinkles_enabled_; }
    // At most this many wrinkles are drawn at once (the pose's first ones).
    static constexpr int kMaxWrinkles = 32;
    // 2 when frames are drawn while earlier ones are still being rasterised (pipelined video
    // frames, HeadlessRenderer::render_next): each frame's shadow pass then draws into the map the
    // frame before last used, instead of waiting for the last frame to finish with its map.
    void set_shadow_maps(int count);
    const RenderQuality& quality() const { return quality_; }

    const FaceModel& model() const { return model_; }
    // The box a camera should frame (render/camera.h head_bounds of the current pose).
    const Bounds& framing_bounds() const { return framing_; }

  private:
    Renderer() = default;
    struct GpuPart;
    void draw_shadow_map(const glm::mat4& light_view_projection);
    // draw() with the background, draw_face() without (nullptr: cleared to transparent black).
    void draw_scene(const Camera& camera, const Lights& lights, const Viewport& viewport,
                    const Viewport& scissor, const Background* background);
    void fill_background(const Viewport& viewport, const Background& background);
    // The key light's view of the last shadow map drawn, reused while it still applies.
    struct ShadowView {
        glm::mat4 view_projection{1.0f};
        glm::vec3 towards_light{0.0f};
        float radius = 0.0f;
        float reach = 0.0f;
        int frames_old = 0;
        bool valid = false;
    };
    ShadowView shadow_;
    void release_parts();

    FaceModel model_;
    std::vector<std::vector<glm::vec3>> computed_normals_;  // for parts whose pose has none
    Bounds bounds_;                                         // every part
    Bounds framing_;                                        // the head
    Bounds interior_;                                       // teeth, tongue and mouth cavity
    std::vector<GpuPart> parts_;
    // The shadow caster's parts (set_shadow_caster): positions and triangles only.
    struct CasterPart {
        unsigned vertex_array = 0, positions = 0, indices = 0;
        int index_count = 0;
        std::size_t vertex_count = 0;
        bool cull_back_faces = false;
        bool interior = false;
    };
    std::vector<CasterPart> caster_;
    void release_caster();
    unsigned depth_program_ = 0, background_program_ = 0;
    unsigned empty_vertex_array_ = 0;
    unsigned shadow_framebuffers_[2] = {}, shadow_textures_[2] = {};
    // Reads the shadow maps' depths without comparing them: the stills' search for the casters
    // that decides how wide a penumbra is (a sampler object, so the maps keep their comparison).
    unsigned depth_sampler_ = 0;
    int shadow_maps_ = 1, shadow_current_ = 0;
    RenderQuality quality_;
    int allocated_shadow_maps_ = 0, allocated_shadow_size_ = 0;
    void allocate_shadow_maps(int count, int size);
    void ensure_shadow_maps();  // storage for shadow_maps_ maps at the quality's size
    // The mesh shader compiled for a tap count, lit per pixel or per vertex, with room for
    // `wrinkles` wrinkles (0 when it does not compile), made on first use.
    unsigned mesh_program_for(int shadow_taps, bool per_vertex, int wrinkles,
                              std::string* error = nullptr);
    std::vector<std::pair<int, unsigned>> mesh_programs_;
    // The room a program needs for this many wrinkles: 0, or a power of two up to kMaxWrinkles
    // (one program per size, not per count).
    static int wrinkle_slots(std::size_t wrinkles);
    std::vector<WrinkleShape> wrinkles_;  // the pose's
    std::vector<glm::vec4> wrinkle_uniforms_;
    bool wrinkles_enabled_ = true;
};

}  // namespace mien

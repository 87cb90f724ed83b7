#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "app/panels.h"
#include "face/au_field.h"
#include "face/marker_file.h"
#include "face/rig_document.h"
#include "face/rig_fit.h"
#include "face/rig_writer.h"
#include "face/term_direction.h"
#include "facs/action_unit.h"
#include "files/file_stamp.h"
#include "files/output_file.h"
#include "source/limits.h"
#include "source/source_file.h"

// The rig editor (issue 18; docs/manual.md, "The rig editor"): the rig file open as a
// RigDocument (src/face), one AU's field shown on the face (a heat map of its density in the
// skin's colours, short arrows along its direction), its terms' centres and radii as handles to
// drag, every number in a field, undo, redo and an atomic save. The model work is below (the
// document, au_field, PlayerSession::set_rig_data); this file is UI only.
namespace mien {

namespace {

constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;
constexpr float kHandleRadius = 7.0f;  // pixels
constexpr std::chrono::milliseconds kLookEvery{250};
// While a handle is dragged the rig is rebuilt at most this often (a build of the default head
// and its light version costs tens of milliseconds).
constexpr double kPreviewEvery = 0.08;  // seconds

// Where the last frame drew the face: model points to window pixels.
struct ScreenMap {
    glm::mat4 view_projection{1.0f};
    float x0 = 0, y0 = 0, x1 = 1, y1 = 1;
    glm::vec3 eye{0.0f};

    explicit ScreenMap(const PlayerState& state) {
        x0 = state.face_view[0];
        y0 = state.face_view[1];
        x1 = state.face_view[2];
        y1 = state.face_view[3];
        const float aspect = (x1 - x0) / std::max(1.0f, y1 - y0);
        view_projection = state.face_camera.projection(aspect) * state.face_camera.view();
        eye = state.face_camera.eye;
    }
    // Window pixels and depth (NDC z); nullopt behind the camera.
    std::optional<glm::vec3> project(glm::vec3 p) const {
        const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
        if (clip.w <= 1e-6f)
            return std::nullopt;
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        return glm::vec3(x0 + (ndc.x * 0.5f + 0.5f) * (x1 - x0),
                         y0 + (0.5f - ndc.y * 0.5f) * (y1 - y0), ndc.z);
    }
    bool contains(ImVec2 p) const { return p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1; }
};

float distance(ImVec2 a, glm::vec2 b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

// A heat ramp in linear RGB: blue (little) through yellow to red (the AU's strongest).
glm::vec3 heat(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    const glm::vec3 low(0.05f, 0.15f, 0.85f), mid(0.95f, 0.85f, 0.05f), high(0.9f, 0.05f, 0.02f);
    return t < 0.5f ? glm::mix(low, mid, t * 2.0f) : glm::mix(mid, high, t * 2.0f - 1.0f);
}

std::string au_label(int au) {
    const ActionUnit* info = find_au(au);
    return "AU" + std::to_string(au) + (info ? " " + std::string(info->name) : std::string());
}

}  // namespace

class RigEditor {
  public:
    std::optional<RigDocument> document;
    std::string path;
    std::string message;
    std::string new_path = "my_rig.txt";

    int au = 12;
    float intensity = 1.0f;
    bool show_on_face = true, show_heat = true, show_arrows = true;
    int term = -1;  // index into document->data().terms (a left half or a one-sided term)

    // What the session's rig and the field were made from.
    int built_generation = -1;
    double build_ms = 0.0;
    int field_au = -1, field_rig = -1;
    AuField field;
    std::vector<std::uint32_t> arrow_vertices;  // a thinned set of the vertices the AU moves
    std::shared_ptr<const FaceModel> tinted;
    bool tint_shown = false;

    // The file on disk.
    FileStamp stamp;
    std::chrono::steady_clock::time_point next_look{};

    // The point picked on the face and the AUs that move it.
    int picked_vertex = -1;
    std::vector<AuAtVertex> picked;

    // A handle being dragged: the term as it would be, shown live, written on release.
    enum class Handle { none, centre, radius_x, radius_y, direction };
    Handle dragging = Handle::none;
    LinearTerm preview;
    LinearTerm drag_start;
    float drag_start_pixels = 1.0f;
    double last_preview = 0.0;
    bool preview_dirty = false;
    bool click_pending = false;  // a press over the face that may become a pick
    ImVec2 press_at{0, 0};

    bool drawn = false;  // the tab was drawn last frame

    // A fit of the AU (rig_fit.h) to a marker file or to another rig file, from the document's
    // numbers, on a thread; its result shown on the face until accepted (one undo step) or
    // discarded.
    std::string fit_path;
    int fit_kind = 0;  // 0: marker file, 1: another rig file
    std::future<AuFit> fitting;
    std::optional<AuFit> fitted;
    int fit_generation = -1;  // the document's, when the fit started
    std::vector<Diagnostic> fit_diagnostics;

    void open(const std::string& file) {
        path = file;
        std::string error;
        const SourceFilePtr source = read_source_file(file, input_limits::kRig, error);
        if (!source) {
            message = error;
            return;
        }
        document.emplace(file, std::string(source->text()));
        stamp = file_stamp(file);
        built_generation = -1;
        term = -1;
        select_au(au);
    }

    const FaceRig* rig(PlayerState& state) const { return state.session.rig(); }

    void select_au(int number) {
        au = number;
        term = -1;
        if (!document)
            return;
        const auto& terms = document->data().terms;
        for (std::size_t i = 0; i < terms.size(); ++i) {
            if (terms[i].au == au && !terms[i].mirror_copy) {
                term = static_cast<int>(i);
                break;
            }
        }
    }

    void watch_file() {
        if (!document || std::chrono::steady_clock::now() < next_look)
            return;
        next_look = std::chrono::steady_clock::now() + kLookEvery;
        const FileStamp now = file_stamp(path);
        if (now == stamp || !now.exists)
            return;
        std::string error;
        const SourceFilePtr source = read_source_file(path, input_limits::kRig, error);
        if (!source)
            return;  // being replaced: the next look sees the new file
        stamp = now;
        std::string text(source->text());
        if (text == document->text()) {
            document->set_saved_text(std::move(text));
            return;
        }
        document->set_saved_text(text);
        document->replace_text(std::move(text));
        message = document->text_ok() ? "reloaded " + path + " (changed on disk)"
                                      : "the file on disk has errors: the face keeps the last "
                                        "good rig";
        keep_selection();
    }

    void keep_selection() {
        if (!document)
            return;
        const auto& terms = document->data().terms;
        if (term >= static_cast<int>(terms.size()) ||
            (term >= 0 && terms[static_cast<std::size_t>(term)].au != au))
            select_au(au);
    }

    void rebuild(PlayerState& state, const RigData& data) {
        const auto start = std::chrono::steady_clock::now();
        state.session.set_rig_data(data);
        build_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
    }

    void update(PlayerState& state) {
        watch_file();
        if (fitting.valid() &&
            fitting.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
            fitted = fitting.get();
            message = "fitted AU" + std::to_string(fitted->report.au) + ": accept or discard";
            if (fitted->report.fitted_anything) {
                rebuild(state, fitted->data);  // shown on the face until accepted or discarded
            } else {
                message = "nothing fitted: " + fitted->report.note;
                fitted.reset();
            }
        }
        if (document && document->text_ok() && document->generation() != built_generation &&
            dragging == Handle::none && !fitted) {
            rebuild(state, document->data());
            built_generation = document->generation();
        }
        if (!drawn && tint_shown) {
            state.tinted_model.reset();
            tint_shown = false;
        }
        drawn = false;
    }

    void make_field(PlayerState& state) {
        const FaceRig* r = rig(state);
        if (!r)
            return;
        if (field_au == au && field_rig == state.session.rig_generation())
            return;
        field = au_field(*r, au);
        field_au = au;
        field_rig = state.session.rig_generation();
        // Arrows on at most about 350 of the vertices the AU moves visibly, spread by index.
        arrow_vertices.clear();
        std::vector<std::uint32_t> moving;
        for (std::size_t i = 0; i < field.density.size(); ++i)
            if (field.density[i] > 0.12f * field.peak)
                moving.push_back(static_cast<std::uint32_t>(i));
        const std::size_t stride = std::max<std::size_t>(1, moving.size() / 350);
        for (std::size_t i = 0; i < moving.size(); i += stride)
            arrow_vertices.push_back(moving[i]);
        tinted.reset();
    }

    void show_tint(PlayerState& state) {
        if (!show_heat || field.part < 0) {
            state.tinted_model.reset();
            tint_shown = false;
            return;
        }
        if (!tinted) {
            auto model = std::make_shared<FaceModel>(state.session.model());
            MeshPart& skin = model->parts[static_cast<std::size_t>(field.part)];
            if (skin.colours.size() != skin.positions.size())
                skin.colours.assign(skin.positions.size(), skin.material.base_colour);
            const float peak = std::max(field.peak, 1e-6f);
            for (std::size_t i = 0; i < skin.colours.size() && i < field.density.size(); ++i) {
                const float t = field.density[i] / peak;
                if (t < 0.02f)
                    continue;
                skin.colours[i] = glm::mix(skin.colours[i], heat(t), 0.45f + 0.5f * t);
            }
            tinted = std::move(model);
        }
        state.tinted_model = tinted;
        tint_shown = true;
    }

    // Where a vertex of the skin is as the face shows the AU now (rest plus the AU's motion at
    // the slider's intensity: what deform gives for this one AU, near enough for marks).
    glm::vec3 shown_position(const FaceRig& r, std::uint32_t v) const {
        const glm::vec3 rest = r.rest_positions[static_cast<std::size_t>(field.part)][v];
        if (!show_on_face || v >= field.density.size())
            return rest;
        return rest + field.direction[v] * (field.density[v] * r.frame.scale * intensity);
    }

    // The skin vertex under the pointer: among the vertices facing the camera within a few
    // pixels, the nearest to the camera; -1 when there is none.
    int vertex_under(const FaceRig& r, const ScreenMap& map, ImVec2 mouse) const {
        if (field.part < 0)
            return -1;
        const auto& normals = r.rest_normals[static_cast<std::size_t>(field.part)];
        const std::size_t n = r.rest_positions[static_cast<std::size_t>(field.part)].size();
        int best = -1;
        float best_depth = 2.0f, best_pixels = 1e9f;
        for (std::size_t i = 0; i < n; ++i) {
            const glm::vec3 p = shown_position(r, static_cast<std::uint32_t>(i));
            if (i < normals.size() && glm::dot(normals[i], map.eye - p) <= 0.0f)
                continue;
            const auto s = map.project(p);
            if (!s)
                continue;
            const float pixels = distance(mouse, glm::vec2(*s));
            if (pixels > 6.0f) {
                if (best_depth > 1.5f && pixels < best_pixels) {  // a fallback within 20 px
                    if (pixels < 20.0f) {
                        best_pixels = pixels;
                        best = static_cast<int>(i);
                    }
                }
                continue;
            }
            if (s->z < best_depth) {
                best_depth = s->z;
                best = static_cast<int>(i);
            }
        }
        return best;
    }

    const LinearTerm* selected() const {
        if (!document || term < 0 || term >= static_cast<int>(document->data().terms.size()))
            return nullptr;
        return &document->data().terms[static_cast<std::size_t>(term)];
    }

    // The selected term's handles, in window pixels: centre, +X radius, +Y radius, and the tip
    // of its direction ψ at the centre (as long as the longer radius).
    struct Handles {
        std::optional<glm::vec3> centre, x, y, direction;
    };
    static float direction_length(const LinearTerm& t) {
        const glm::vec3 radii = term_radii(t);
        return std::max(radii.x, radii.y);
    }
    Handles handles(const FaceRig& r, const ScreenMap& map, const LinearTerm& t) const {
        const glm::vec3 radii = term_radii(t);
        return {map.project(r.frame.to_model(t.centre)),
                map.project(r.frame.to_model(t.centre + glm::vec3(radii.x, 0, 0))),
                map.project(r.frame.to_model(t.centre + glm::vec3(0, radii.y, 0))),
                map.project(
                    r.frame.to_model(t.centre + direction_length(t) * term_centre_direction(t)))};
    }

    void handle_viewport(PlayerState& state) {
        const FaceRig* r = rig(state);
        if (!r || !document || !document->text_ok())
            return;
        const ImGuiIO& io = ImGui::GetIO();
        const ScreenMap map(state);
        const ImVec2 mouse = io.MousePos;
        const bool over_face = map.contains(mouse) && !io.WantCaptureMouse;
        const LinearTerm* t = selected();

        if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && over_face) {
            click_pending = true;
            press_at = mouse;
            if (t) {
                const Handles h = handles(*r, map, *t);
                auto near = [&](const std::optional<glm::vec3>& p) {
                    return p && distance(mouse, glm::vec2(*p)) <= kHandleRadius + 2.0f;
                };
                if (near(h.x))
                    dragging = Handle::radius_x;
                else if (near(h.y))
                    dragging = Handle::radius_y;
                else if (near(h.direction))
                    dragging = Handle::direction;
                else if (near(h.centre))
                    dragging = Handle::centre;
                if (dragging != Handle::none) {
                    click_pending = false;
                    drag_start = preview = *t;
                    const auto& end = dragging == Handle::radius_x ? h.x : h.y;
                    drag_start_pixels =
                        dragging == Handle::centre || !end || !h.centre
                            ? 1.0f
                            : std::max(2.0f, glm::distance(glm::vec2(*end), glm::vec2(*h.centre)));
                    preview_dirty = false;
                }
            }
        }
        if (dragging != Handle::none) {
            state.viewport_mouse_taken = true;
            if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
                drag_to(*r, map, mouse);
                if (preview_dirty && ImGui::GetTime() - last_preview > kPreviewEvery) {
                    RigData data = document->data();
                    data.terms[static_cast<std::size_t>(term)] = preview;
                    if (preview.mirrored &&
                        static_cast<std::size_t>(term) + 1 < data.terms.size()) {
                        LinearTerm copy = mirror_term(preview);
                        copy.mirrored = false;
                        copy.mirror_copy = true;
                        copy.side = data.terms[static_cast<std::size_t>(term) + 1].side;
                        data.terms[static_cast<std::size_t>(term) + 1] = copy;
                    }
                    rebuild(state, data);
                    last_preview = ImGui::GetTime();
                    preview_dirty = false;
                }
            } else {
                // Released: one edit, one undo step, one line of the file.
                if (document->replace_term(static_cast<std::size_t>(term), preview))
                    message = "edited line " + std::to_string(preview.line);
                else
                    built_generation = -1;  // nothing changed: show the document's rig again
                dragging = Handle::none;
            }
            return;
        }
        if (click_pending && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
            click_pending = false;
            if (distance(mouse, glm::vec2(press_at.x, press_at.y)) < 4.0f && over_face) {
                picked_vertex = vertex_under(*r, map, mouse);
                picked.clear();
                if (picked_vertex >= 0) {
                    // The head's turns move every point: the muscles that move this one are
                    // what a pick asks for.
                    for (const AuAtVertex& a : aus_moving_vertex(
                             *r, field.part, static_cast<std::uint32_t>(picked_vertex))) {
                        const ActionUnit* info = find_au(a.au);
                        if (info && info->region != FaceRegion::head)
                            picked.push_back(a);
                    }
                }
            }
        }
    }

    void drag_to(const FaceRig& r, const ScreenMap& map, ImVec2 mouse) {
        if (dragging == Handle::centre) {
            const int v = vertex_under(r, map, mouse);
            if (v < 0)
                return;
            // The centre goes to the surface point under the pointer, at the depth below the
            // surface the term had (centres sit a little inside the skin).
            const glm::vec3 surface =
                r.frame.to_frame(r.rest_positions[static_cast<std::size_t>(field.part)]
                                                 [static_cast<std::size_t>(v)]);
            glm::vec3 centre = surface;
            centre.z = surface.z - depth_below_surface(r, drag_start.centre);
            if (centre != preview.centre) {
                preview.centre = centre;
                preview_dirty = true;
            }
            return;
        }
        const Handles h = handles(r, map, drag_start);
        if (!h.centre)
            return;
        if (dragging == Handle::direction) {
            turn_to(r, map, mouse, *h.centre);
            return;
        }
        const float pixels = std::max(1.0f, distance(mouse, glm::vec2(*h.centre)));
        const float factor = std::clamp(pixels / drag_start_pixels, 0.1f, 10.0f);
        glm::vec3 f(1.0f);
        (dragging == Handle::radius_x ? f.x : f.y) = factor;
        const glm::mat3 d(glm::vec3(1.0f / f.x, 0, 0), glm::vec3(0, 1.0f / f.y, 0),
                          glm::vec3(0, 0, 1.0f / f.z));
        const glm::mat3 precision = d * drag_start.precision * d;
        if (precision != preview.precision) {
            preview.precision = precision;
            preview_dirty = true;
        }
    }

    // The direction handle at the pointer: the direction's heading across the face follows it
    // (the pointer's offset from the centre, read in the face frame's X and Y as the view shows
    // them), its part out of the skin (Z) stays as it was.
    void turn_to(const FaceRig& r, const ScreenMap& map, ImVec2 mouse, glm::vec3 centre) {
        const float length = direction_length(drag_start);
        const auto px = map.project(r.frame.to_model(drag_start.centre + glm::vec3(length, 0, 0)));
        const auto py = map.project(r.frame.to_model(drag_start.centre + glm::vec3(0, length, 0)));
        if (!px || !py)
            return;
        const glm::vec2 ex = glm::vec2(*px) - glm::vec2(centre);
        const glm::vec2 ey = glm::vec2(*py) - glm::vec2(centre);
        const float det = ex.x * ey.y - ex.y * ey.x;
        if (std::abs(det) < 1.0f)  // the view shows the face edge-on
            return;
        const glm::vec2 s(mouse.x - centre.x, mouse.y - centre.y);
        glm::vec2 across((s.x * ey.y - s.y * ey.x) / det, (ex.x * s.y - ex.y * s.x) / det);
        if (glm::length(across) < 1e-3f)
            return;
        const glm::vec3 was = term_centre_direction(drag_start);
        across = glm::normalize(across) * std::sqrt(std::max(0.0f, 1.0f - was.z * was.z));
        const glm::vec2 angles = angles_of_direction(glm::vec3(across, was.z), drag_start.angles.x);
        if (angles != preview.angles) {
            preview.angles = angles;
            preview_dirty = true;
        }
    }

    // How far a frame point lies behind the skin straight in front of it (+Z), face units: the
    // nearest skin vertex to its (x, y) gives the surface there.
    float depth_below_surface(const FaceRig& r, glm::vec3 point) const {
        const auto& ps = r.rest_positions[static_cast<std::size_t>(field.part)];
        float best = 1e9f, surface_z = point.z;
        for (const glm::vec3& p : ps) {
            const glm::vec3 f = r.frame.to_frame(p);
            if (f.z < point.z - 0.5f)
                continue;  // the back of the head
            const float d = std::hypot(f.x - point.x, f.y - point.y);
            if (d < best) {
                best = d;
                surface_z = f.z;
            }
        }
        return surface_z - point.z;
    }

    void draw_marks(PlayerState& state) {
        const FaceRig* r = rig(state);
        if (!r || field.part < 0)
            return;
        const ScreenMap map(state);
        ImDrawList* draw = ImGui::GetBackgroundDrawList();
        draw->PushClipRect(ImVec2(map.x0, map.y0), ImVec2(map.x1, map.y1));
        if (show_arrows && field.peak > 0.0f) {
            const auto& normals = r->rest_normals[static_cast<std::size_t>(field.part)];
            for (std::uint32_t v : arrow_vertices) {
                const glm::vec3 p = shown_position(*r, v);
                if (v < normals.size() && glm::dot(normals[v], map.eye - p) <= 0.0f)
                    continue;
                // ψ at its true scale would be a few millimetres: drawn 0.35 face units long at
                // the AU's strongest, shorter where it moves less.
                const float length = 0.35f * r->frame.scale * field.density[v] / field.peak;
                const auto a = map.project(p);
                const auto b = map.project(p + field.direction[v] * length);
                if (!a || !b)
                    continue;
                const glm::vec2 pa(*a), pb(*b);
                const glm::vec2 d = pb - pa;
                const float len = glm::length(d);
                if (len < 1.5f)
                    continue;
                const glm::vec2 u = d / len, n(-u.y, u.x);
                const ImU32 colour = IM_COL32(255, 255, 255, 210);
                draw->AddLine(ImVec2(pa.x, pa.y), ImVec2(pb.x, pb.y), colour, 1.2f);
                const float head = std::min(4.0f, 0.4f * len);
                const glm::vec2 l = pb - u * head + n * head * 0.5f,
                                rr = pb - u * head - n * head * 0.5f;
                draw->AddTriangleFilled(ImVec2(pb.x, pb.y), ImVec2(l.x, l.y), ImVec2(rr.x, rr.y),
                                        colour);
            }
        }
        const LinearTerm* t = dragging != Handle::none ? &preview : selected();
        if (t) {
            const Handles h = handles(*r, map, *t);
            if (h.centre) {
                const ImVec2 c(h.centre->x, h.centre->y);
                auto spoke = [&](const std::optional<glm::vec3>& end, ImU32 colour) {
                    if (!end)
                        return;
                    const ImVec2 e(end->x, end->y);
                    draw->AddLine(c, e, colour, 2.0f);
                    draw->AddRectFilled(ImVec2(e.x - 5, e.y - 5), ImVec2(e.x + 5, e.y + 5), colour);
                };
                spoke(h.x, IM_COL32(255, 80, 80, 255));
                spoke(h.y, IM_COL32(80, 230, 80, 255));
                if (h.direction) {  // ψ: an arrow with a round grip at its tip
                    const ImVec2 e(h.direction->x, h.direction->y);
                    draw->AddLine(c, e, IM_COL32(240, 150, 240, 255), 2.5f);
                    draw->AddCircleFilled(e, 5.5f, IM_COL32(230, 60, 230, 255));
                    draw->AddCircle(e, 6.5f, IM_COL32(0, 0, 0, 255), 0, 1.5f);
                }
                draw->AddCircleFilled(c, kHandleRadius, IM_COL32(255, 220, 40, 255));
                draw->AddCircle(c, kHandleRadius + 1.0f, IM_COL32(0, 0, 0, 255), 0, 1.5f);
            }
        }
        if (picked_vertex >= 0) {
            if (const auto p =
                    map.project(shown_position(*r, static_cast<std::uint32_t>(picked_vertex)))) {
                draw->AddCircle(ImVec2(p->x, p->y), 6.0f, IM_COL32(0, 255, 255, 255), 0, 2.0f);
            }
        }
        draw->PopClipRect();
    }

    void shortcuts() {
        const ImGuiIO& io = ImGui::GetIO();
        if (io.WantTextInput || !document || !io.KeyCtrl)
            return;
        if (ImGui::IsKeyPressed(GLFW_KEY_Z, false)) {
            if (io.KeyShift)
                redo();
            else
                undo();
        }
        if (ImGui::IsKeyPressed(GLFW_KEY_Y, false))
            redo();
        if (ImGui::IsKeyPressed(GLFW_KEY_S, false))
            save();
    }
    void undo() {
        if (document->undo()) {
            message = "undone";
            keep_selection();
        }
    }
    void redo() {
        if (document->redo()) {
            message = "redone";
            keep_selection();
        }
    }
    void save() {
        if (auto error = document->save()) {
            message = *error;
        } else {
            message = "saved " + path;
            stamp = file_stamp(path);
        }
    }

    void draw(PlayerState& state) {
        drawn = true;
        if (!document) {
            draw_without_file();
            return;
        }
        shortcuts();
        make_field(state);
        if (show_on_face) {
            AuFrame frame;
            frame.set(au, Side::both, intensity);
            state.sliders = frame;
            state.source = PlayerState::FaceSource::sliders;
        }
        show_tint(state);
        handle_viewport(state);
        draw_marks(state);

        ImGui::TextWrapped("%s%s", path.c_str(), document->modified() ? " (modified)" : "");
        ImGui::BeginDisabled(!document->can_undo());
        if (ImGui::Button("Undo"))
            undo();
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::BeginDisabled(!document->can_redo());
        if (ImGui::Button("Redo"))
            redo();
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::BeginDisabled(!document->modified());
        if (ImGui::Button("Save"))
            save();
        ImGui::EndDisabled();
        if (!message.empty())
            ImGui::TextWrapped("%s", message.c_str());

        if (!document->diagnostics().empty()) {
            const bool errors = !document->text_ok();
            ImGui::PushStyleColor(ImGuiCol_Text, errors ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
                                                        : ImVec4(1.0f, 0.85f, 0.4f, 1.0f));
            if (errors)
                ImGui::TextWrapped(document->has_rig()
                                       ? "The file has errors; the face keeps the last good rig."
                                       : "The file has errors; the face keeps mien's rig.");
            ImGui::BeginChild("diagnostics", ImVec2(0, errors ? 150.0f : 70.0f), true,
                              ImGuiWindowFlags_HorizontalScrollbar);
            ImGui::TextUnformatted(format_diagnostics(document->diagnostics()).c_str());
            ImGui::EndChild();
            ImGui::PopStyleColor();
        }
        if (!document->has_rig())
            return;

        ImGui::Separator();
        ImGui::SetNextItemWidth(-1);
        if (ImGui::BeginCombo("##au", au_label(au).c_str())) {
            for (const ActionUnit& a : au_catalogue()) {
                if (ImGui::Selectable(au_label(a.number).c_str(), a.number == au))
                    select_au(a.number);
            }
            ImGui::EndCombo();
        }
        ImGui::SetNextItemWidth(-1);
        ImGui::SliderFloat("##intensity", &intensity, 0.0f, 1.0f, "intensity %.2f");
        ImGui::Checkbox("face", &show_on_face);
        ImGui::SameLine();
        ImGui::Checkbox("heat map", &show_heat);
        ImGui::SameLine();
        ImGui::Checkbox("arrows", &show_arrows);
        ImGui::TextDisabled("peak %.1f mm; rig built in %.0f ms",
                            field.peak * (rig(state) ? rig(state)->frame.scale * 1000.0f : 0.0f),
                            build_ms);
        if (!picked.empty() || picked_vertex >= 0) {
            ImGui::Text("Moving the picked point:");
            const float mm = rig(state) ? rig(state)->frame.scale * 1000.0f : 0.0f;
            for (std::size_t i = 0; i < picked.size() && i < 8; ++i) {
                ImGui::PushID(static_cast<int>(i));
                char amount[32];
                std::snprintf(amount, sizeof amount, "  %.1f mm", picked[i].density * mm);
                const std::string label = au_label(picked[i].au) + amount;
                if (ImGui::Selectable(label.c_str(), picked[i].au == au))
                    select_au(picked[i].au);
                ImGui::PopID();
            }
            if (picked.empty())
                ImGui::TextDisabled("no AU moves it");
        }
        draw_fit(state);
        ImGui::Separator();
        ImGui::BeginChild("statements");
        draw_terms(state);
        draw_motions();
        ImGui::EndChild();
    }

    void draw_terms(PlayerState& state) {
        const auto& terms = document->data().terms;
        for (std::size_t i = 0; i < terms.size(); ++i) {
            const LinearTerm& t = terms[i];
            if (t.au != au || t.mirror_copy)
                continue;
            ImGui::PushID(static_cast<int>(i));
            const std::string row =
                "term, line " + std::to_string(t.line) + ", " + rig_side_word(t);
            if (ImGui::Selectable(row.c_str(), term == static_cast<int>(i)))
                term = static_cast<int>(i);
            ImGui::PopID();
        }
        const LinearTerm* t = selected();
        if (t && t->au == au) {
            const std::size_t index = static_cast<std::size_t>(term);
            constexpr ImGuiInputTextFlags kEnter = ImGuiInputTextFlags_EnterReturnsTrue;
            glm::vec3 centre = t->centre;
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat3("centre", &centre.x, "%.3f", kEnter))
                commit(document->move_centre(index, centre));
            glm::vec3 radii = term_radii(*t);
            const glm::vec3 old_radii = radii;
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat3("radii", &radii.x, "%.3f", kEnter) && radii.x > 0 &&
                radii.y > 0 && radii.z > 0)
                commit(document->scale_radii(index, radii / old_radii));
            float scale = t->scale;
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat("scale", &scale, 0.0f, 0.0f, "%.4f", kEnter))
                commit(document->set_scale(index, scale));
            glm::vec2 angles = t->angles / kDegree;
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat2("angles", &angles.x, "%.1f", kEnter))
                commit(document->set_angles(index, angles * kDegree));
            if (ImGui::Button("Duplicate"))
                commit(document->duplicate_term(index));
            ImGui::SameLine();
            ImGui::BeginDisabled(t->mirrored);
            if (ImGui::Button("Mirror"))
                commit(document->mirror_term(index));
            ImGui::EndDisabled();
            ImGui::SameLine();
            if (ImGui::Button("Remove")) {
                commit(document->remove_term(index));
                select_au(au);
            }
            ImGui::SameLine();
        }
        if (ImGui::Button("Add term")) {
            // At the picked point if there is one, else where the face's middle is; a small
            // forward push to start from.
            LinearTerm added;
            added.au = au;
            const FaceRig* r = rig(state);
            if (r && picked_vertex >= 0 && field.part >= 0)
                added.centre =
                    r->frame.to_frame(r->rest_positions[static_cast<std::size_t>(field.part)]
                                                       [static_cast<std::size_t>(picked_vertex)]);
            else
                added.centre = glm::vec3(0.0f, -0.5f, 0.4f);
            const ActionUnit* info = find_au(au);
            added.side = info && info->can_be_unilateral && added.centre.x > 0.05f ? RigSide::left
                         : info && info->can_be_unilateral && added.centre.x < -0.05f
                             ? RigSide::right
                             : RigSide::both;
            added.precision = glm::mat3(1.0f / (0.2f * 0.2f));
            added.scale = 0.05f;
            added.angles = glm::vec2(90.0f, 0.0f) * kDegree;
            if (commit(document->add_term(added))) {
                term = -1;
                const auto& now = document->data().terms;
                for (std::size_t i = now.size(); i-- > 0;)
                    if (now[i].au == au && !now[i].mirror_copy) {
                        term = static_cast<int>(i);
                        break;
                    }
            }
        }
    }

    void draw_motions() {
        const RigData& d = document->data();
        constexpr ImGuiInputTextFlags kEnter = ImGuiInputTextFlags_EnterReturnsTrue;
        for (std::size_t i = 0; i < d.jaw.size(); ++i) {
            if (d.jaw[i].au != au)
                continue;
            ImGui::PushID(static_cast<int>(1000 + i));
            JawMotion m = d.jaw[i];
            float rotate = m.rotation / kDegree;
            ImGui::Text("jaw, line %d", m.line);
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat("rotate °", &rotate, 0, 0, "%.1f", kEnter)) {
                m.rotation = rotate * kDegree;
                commit(document->set_jaw(i, m));
            }
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat3("translate", &m.translation.x, "%.3f", kEnter))
                commit(document->set_jaw(i, m));
            ImGui::PopID();
        }
        for (std::size_t i = 0; i < d.lids.size(); ++i) {
            if (d.lids[i].au != au)
                continue;
            ImGui::PushID(static_cast<int>(2000 + i));
            LidMotion m = d.lids[i];
            ImGui::Text("lid, line %d", m.line);
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat("upper", &m.upper, 0, 0, "%.2f", kEnter))
                commit(document->set_lid(i, m));
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat("lower", &m.lower, 0, 0, "%.2f", kEnter))
                commit(document->set_lid(i, m));
            ImGui::PopID();
        }
        for (std::size_t i = 0; i < d.eyes.size(); ++i) {
            if (d.eyes[i].au != au)
                continue;
            ImGui::PushID(static_cast<int>(3000 + i));
            EyeMotion m = d.eyes[i];
            glm::vec2 angles(m.yaw / kDegree, m.pitch / kDegree);
            ImGui::Text("eye, line %d", m.line);
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat2("yaw pitch", &angles.x, "%.1f", kEnter)) {
                m.yaw = angles.x * kDegree;
                m.pitch = angles.y * kDegree;
                commit(document->set_eye(i, m));
            }
            ImGui::PopID();
        }
        for (std::size_t i = 0; i < d.head.size(); ++i) {
            if (d.head[i].au != au)
                continue;
            ImGui::PushID(static_cast<int>(4000 + i));
            HeadMotion m = d.head[i];
            glm::vec3 angles(m.yaw / kDegree, m.pitch / kDegree, m.roll / kDegree);
            ImGui::Text("head, line %d", m.line);
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat3("yaw p. r.", &angles.x, "%.1f", kEnter)) {
                m.yaw = angles.x * kDegree;
                m.pitch = angles.y * kDegree;
                m.roll = angles.z * kDegree;
                commit(document->set_head(i, m));
            }
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat3("translate", &m.translation.x, "%.3f", kEnter))
                commit(document->set_head(i, m));
            ImGui::PopID();
        }
        for (std::size_t i = 0; i < d.tongue.size(); ++i) {
            if (d.tongue[i].au != au)
                continue;
            ImGui::PushID(static_cast<int>(5000 + i));
            TongueMotion m = d.tongue[i];
            float jaw = m.jaw_opening / kDegree;
            ImGui::Text("tongue, line %d", m.line);
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat3("translate", &m.translation.x, "%.3f", kEnter))
                commit(document->set_tongue(i, m));
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputFloat("jaw °", &jaw, 0, 0, "%.1f", kEnter)) {
                m.jaw_opening = jaw * kDegree;
                commit(document->set_tongue(i, m));
            }
            ImGui::PopID();
        }
    }

    void start_fit(PlayerState& state) {
        fit_diagnostics.clear();
        const std::shared_ptr<const FaceRig> rig_now = state.session.shared_rig();
        if (!rig_now || !document || !document->text_ok())
            return;
        DisplacementTarget target;
        if (fit_kind == 0) {
            const MarkerFileResult markers = load_marker_file(fit_path);
            fit_diagnostics = markers.diagnostics;
            if (!markers.ok())
                return;
            if (markers.markers.au != au)
                select_au(markers.markers.au);  // the markers say which AU they show
            target = marker_target(markers.markers, fit_path);
        } else {
            RigDataResult other = load_rig_data(fit_path);
            fit_diagnostics = other.diagnostics;
            if (!other.ok())
                return;
            const FaceRig other_rig =
                FaceRig::build(state.session.model(), rig_now->landmarks, other.data);
            target = rig_target(*rig_now, other_rig, au);
            target.source = fit_path;
        }
        fit_generation = document->generation();
        message = "fitting AU" + std::to_string(target.au) + "...";
        fitting = std::async(std::launch::async, [rig_now, target = std::move(target)] {
            return fit_au(*rig_now, target);
        });
    }

    void draw_fit(PlayerState& state) {
        if (!ImGui::CollapsingHeader("Fit to a target"))
            return;
        ImGui::RadioButton("markers", &fit_kind, 0);
        ImGui::SameLine();
        ImGui::RadioButton("another rig", &fit_kind, 1);
        ImGui::SetNextItemWidth(-70);
        ImGui::InputText("target", &fit_path);
        ImGui::BeginDisabled(fitting.valid() || fitted.has_value() || fit_path.empty());
        if (ImGui::Button(("Fit AU" + std::to_string(au)).c_str()))
            start_fit(state);
        ImGui::EndDisabled();
        if (fitting.valid())
            ImGui::TextDisabled("fitting...");
        if (!fit_diagnostics.empty())
            ImGui::TextWrapped("%s", format_diagnostics(fit_diagnostics).c_str());
        if (!fitted)
            return;
        const AuFitReport& r = fitted->report;
        ImGui::Text("AU%d, %zu points (%zu moving)", r.au, r.points, r.moving);
        ImGui::Text("residual %.2f -> %.2f mm of %.2f", r.start.residual_rms_mm,
                    r.fitted.residual_rms_mm, r.target_rms_mm);
        ImGui::Text("cos %.2f -> %.2f, magnitude %.2f -> %.2f", r.start.direction_cosine,
                    r.fitted.direction_cosine, r.start.magnitude_ratio, r.fitted.magnitude_ratio);
        ImGui::TextDisabled("the face shows the fit");
        if (ImGui::Button("Accept")) {
            if (document->generation() != fit_generation) {
                message = "the rig changed during the fit: fit again";
            } else {
                const int aus[] = {r.au};
                commit(document->replace_text(
                    replace_au_statements(document->text(), document->data(), fitted->data, aus)));
                message = "fit accepted (Ctrl+Z undoes it)";
            }
            fitted.reset();
            built_generation = -1;
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard")) {
            fitted.reset();
            built_generation = -1;  // the document's rig again
        }
    }

    bool commit(bool changed) {
        if (changed)
            message = "edited (Ctrl+Z undoes, Ctrl+S saves)";
        keep_selection();
        return changed;
    }

    void draw_without_file() {
        ImGui::TextWrapped(
            "No rig file is open. Start the player with --rig FILE to edit one, or make a copy "
            "of mien's rig here and edit that:");
        ImGui::SetNextItemWidth(-70);
        ImGui::InputText("file", &new_path);
        if (ImGui::Button("Copy mien's rig there and edit it")) {
            std::string error;
            std::unique_ptr<OutputFile> file =
                OutputFile::create(new_path, OutputOptions{true, false}, error);
            if (file) {
                file->write(default_rig_text());
                if (auto failure = file->commit())
                    error = *failure;
            }
            if (error.empty())
                open(new_path);
            else
                message = error;
        }
        if (!message.empty())
            ImGui::TextWrapped("%s", message.c_str());
    }
};

RigEditorPanel::RigEditorPanel() : editor(std::make_unique<RigEditor>()) {}
RigEditorPanel::~RigEditorPanel() = default;

void RigEditorPanel::open(const std::string& rig_path) {
    editor->open(rig_path);
}

void RigEditorPanel::update(PlayerState& state) {
    editor->update(state);
}

void RigEditorPanel::draw(PlayerState& state) {
    editor->draw(state);
}

}  // namespace mien

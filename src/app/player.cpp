#include "app/player.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <ostream>
#include <vector>

#include "app/audio_player.h"
#include "app/panels.h"
#include "app/player_state.h"
#include "app/script_edits.h"
#include "app/viewport.h"
#include "render/gl.h"
#include "render/image.h"
#include "render/render_target.h"
#include "render/renderer.h"

namespace mien {
namespace {

// The panels' places in the window: a library column on the left, the script on the right, the
// transport and timeline along the bottom; the face fills what is left.
struct Layout {
    float left = 320.0f;
    float right = 380.0f;
    float bottom = 250.0f;
    float top = 0.0f;
};

void place(float x, float y, float w, float h) {
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_Always);
}

// The panels draw no background of their own: on llvmpipe a blended, textured quad over a third
// of the window costs milliseconds a frame, a scissored glClear of the same rectangles almost
// nothing (clear_panel_backgrounds).
constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse |
                                         ImGuiWindowFlags_NoBackground;

// Fills the panels' rectangles with the style's (opaque) window colour, where ImGui would have
// drawn their backgrounds, and then the panels' own backdrops.
void clear_panel_backgrounds(const Layout& layout,
                             const std::vector<PlayerState::Backdrop>& backdrops, int width,
                             int height) {
    const ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
    glEnable(GL_SCISSOR_TEST);
    // GL's window origin is the lower left corner; ImGui's the upper left.
    auto fill = [&](float x0, float y0, float x1, float y1, float r, float g, float b) {
        const int left = static_cast<int>(std::floor(x0)), right = static_cast<int>(std::ceil(x1));
        const int top = static_cast<int>(std::floor(y0)), bottom = static_cast<int>(std::ceil(y1));
        if (right <= left || bottom <= top)
            return;
        glScissor(left, height - bottom, right - left, bottom - top);
        glClearColor(r, g, b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    };
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    fill(0, h - layout.bottom, w, h, bg.x, bg.y, bg.z);
    fill(0, layout.top, layout.left, h - layout.bottom, bg.x, bg.y, bg.z);
    fill(w - layout.right, layout.top, w, h - layout.bottom, bg.x, bg.y, bg.z);
    for (const PlayerState::Backdrop& b : backdrops)
        fill(b.x0, b.y0, b.x1, b.y1, b.r, b.g, b.b);
    glDisable(GL_SCISSOR_TEST);
}

Image read_window(int width, int height) {
    Image image(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    std::vector<std::uint8_t> rows(image.rgba.size());
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    const std::size_t stride = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y) {
        std::copy_n(rows.data() + static_cast<std::size_t>(height - 1 - y) * stride, stride,
                    image.rgba.data() + static_cast<std::size_t>(y) * stride);
    }
    for (std::size_t i = 3; i < image.rgba.size(); i += 4)
        image.rgba[i] = 255;
    return image;
}

// Dear ImGui 1.86 indexes keys by the backend's codes: GLFW's, through io.KeyMap for the named
// ones.
bool pressed(ImGuiKey key) {
    return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key));
}
bool pressed_glfw(int key) {
    return ImGui::IsKeyPressed(key);
}

void set_view(PlayerState& state, ViewPreset preset) {
    state.preset = preset;
    state.orbit.reset();
}

void handle_shortcuts(PlayerState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput)
        return;  // typing in the editor
    const double step = 1.0 / 30.0;
    if (pressed(ImGuiKey_Space))
        state.playing = !state.playing;
    if (pressed(ImGuiKey_RightArrow)) {
        state.playing = false;
        state.seek(state.time + Seconds(io.KeyShift ? 1.0 : step));
    }
    if (pressed(ImGuiKey_LeftArrow)) {
        state.playing = false;
        state.seek(state.time - Seconds(io.KeyShift ? 1.0 : step));
    }
    if (pressed(ImGuiKey_Home))
        state.seek(Seconds(0));
    if (pressed(ImGuiKey_End))
        state.seek(state.session.duration());
    if (pressed(ImGuiKey_UpArrow))
        state.speed = std::min(2.0f, state.speed * 2.0f);
    if (pressed(ImGuiKey_DownArrow))
        state.speed = std::max(0.25f, state.speed * 0.5f);
    if (pressed(ImGuiKey_Escape))
        state.source = PlayerState::FaceSource::performance;
    if (pressed_glfw(GLFW_KEY_L))
        state.loop = !state.loop;
    if (pressed_glfw(GLFW_KEY_R))
        state.orbit.reset();
    if (pressed_glfw(GLFW_KEY_1))
        set_view(state, ViewPreset::front);
    if (pressed_glfw(GLFW_KEY_2))
        set_view(state, ViewPreset::three_quarter_left);
    if (pressed_glfw(GLFW_KEY_3))
        set_view(state, ViewPreset::three_quarter_right);
    if (pressed_glfw(GLFW_KEY_4))
        set_view(state, ViewPreset::profile_left);
    if (pressed_glfw(GLFW_KEY_F1) || pressed_glfw(GLFW_KEY_H))
        state.show_help = !state.show_help;
}

// What a still face's picture depends on (its size is the target's).
struct StillFrame {
    AuFrame frame;
    Camera camera;
    Lights lights;
    Background background;
    int rig_generation = 0;           // the rig editor's edits
    const FaceModel* tint = nullptr;  // its heat map
    friend bool operator==(const StillFrame&, const StillFrame&) = default;
};

struct FrameStatistics {
    std::vector<double> milliseconds;
    void report(std::ostream& out) const {
        if (milliseconds.empty())
            return;
        std::vector<double> sorted = milliseconds;
        std::sort(sorted.begin(), sorted.end());
        const double median = sorted[sorted.size() / 2];
        const double p95 = sorted[std::min(sorted.size() - 1, sorted.size() * 95 / 100)];
        out << "frames: " << sorted.size() << ", median " << median << " ms (" << 1000.0 / median
            << " fps), 95th percentile " << p95 << " ms\n";
    }
};

// The speech of a loaded performance, for the sound device: shares the file's samples.
std::shared_ptr<const SynthesizedSpeech> playback_audio(const PerformResult* file) {
    if (!file || !file->speech || file->speech->speech.samples.empty())
        return nullptr;
    return {file->speech, &file->speech->speech};
}

// While the performance plays inside its speech, the sound is the clock: the playhead is where
// the sound is, so the face cannot drift from it. At other speeds the sound plays slower or
// faster as a tape would (pitch with it), so each syllable still comes with its mouth shape. A
// playhead moved by the user (a seek, a loop) or a new speed moves the sound; anything else
// (paused, a preview) silences it.
void follow_audio(AudioPlayer& audio, PlayerState& state) {
    const double t = state.time.count();
    const bool audible =
        state.playing && state.source == PlayerState::FaceSource::performance && t < audio.length();
    if (!audible) {
        if (audio.playing())
            audio.stop();
        return;
    }
    const std::optional<double> heard = audio.position();
    const bool new_speed = std::abs(audio.speed() - state.speed) > 1e-3;
    if (!heard && !new_speed && t > audio.length() - 0.1)
        return;  // the sound has just ended; the picture runs on to its end on its own clock
    if (!heard || new_speed || std::abs(*heard - t) > 0.15 * std::max(1.0f, state.speed))
        audio.play_from(t, state.speed);
    else
        state.time = Seconds(*heard);
}

// One line for a reload after a change on disk (--stats, --after-change): from the file written
// to the frame that shows the new performance, and its parts: the worker's look, the load (read,
// parse, check, speak, schedule), the wait for the stamp to hold PlayerSession::Options::settle
// from the look (nothing when the load took longer) and the way to the screen (the next frame takes
// the result and draws it).
void report_reload(std::ostream& out, const std::string& path,
                   const PlayerSession::ReloadTiming& timing,
                   std::chrono::steady_clock::time_point shown) {
    auto ms = [](auto from, auto to) {
        return static_cast<long long>(
            std::llround(std::chrono::duration<double, std::milli>(to - from).count()));
    };
    const long long total = ms(timing.written, shown);
    const long long waited = ms(timing.finished, timing.settled);
    out << "reloaded " << path << ": written -> face " << total << " ms, " << total - waited
        << " ms without the settle wait (seen " << ms(timing.written, timing.seen) << " ms, loaded "
        << ms(timing.started, timing.finished) << " ms, settle wait " << waited << " ms, shown "
        << ms(timing.settled, shown) << " ms)" << std::endl;
}

}  // namespace

int run_player(const PlayerOptions& options, std::ostream& out, std::ostream& err) {
    if (options.screenshot_path) {
        // Refused now rather than after the script was spoken and played to the shot's time.
        if (auto refusal = check_output_path(*options.screenshot_path, options.screenshot_output)) {
            err << "mien play: " << *refusal << '\n';
            return 3;
        }
    }
    glfwSetErrorCallback(nullptr);
    if (!glfwInit()) {
        err << "mien play: no display (is DISPLAY set? under CI run it with xvfb-run); use "
               "'mien render' for video without a display\n";
        return 4;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    // No multisampling in the window: llvmpipe shades every sample, which more than doubles a
    // frame. A still face is drawn multisampled offscreen and resolved into the window instead.
    glfwWindowHint(GLFW_SAMPLES, 0);
    if (options.screenshot_path)
        glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(
        options.width, options.height, ("mien - " + options.script_path).c_str(), nullptr, nullptr);
    if (!window) {
        err << "mien play: cannot open an OpenGL 3.3 window\n";
        glfwTerminate();
        return 4;
    }
    glfwMakeContextCurrent(window);
    // A screenshot run renders as fast as it can; the interactive player follows the display.
    glfwSwapInterval(options.screenshot_path || options.frame_limit ? 0 : 1);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    int code = 0;
    {
        std::vector<Diagnostic> diagnostics;
        std::unique_ptr<Renderer> renderer = Renderer::create(diagnostics);
        std::unique_ptr<RenderTarget> still_target;  // multisampled, for a face at rest
        std::optional<StillFrame> last_still;        // what still_target holds
        if (!renderer) {
            err << format_diagnostics(diagnostics);
            code = 4;
        } else {
            PlayerSession session({options.script_path, options.performance, options.face,
                                   options.face_rig, options.face_shapes});
            PlayerState state(session);
            // Screenshots and frame counts are for tests and figures: they make no sound.
            std::string why_silent = "off for screenshots and --frames";
            std::unique_ptr<AudioPlayer> audio;
            if (!options.screenshot_path && !options.frame_limit)
                audio = AudioPlayer::open(why_silent);
            state.sound = audio ? "sound: on" : "sound: " + why_silent;
            if (!options.screenshot_path && !options.frame_limit && !audio)
                out << "mien play: no sound (" << why_silent
                    << "); the face plays on its own clock\n";
            renderer->upload(session.model());
            renderer->set_wrinkles(options.wrinkles);
            std::unique_ptr<Renderer> motion_renderer;
            if (session.motion_model()) {
                motion_renderer = Renderer::create(diagnostics);
                if (motion_renderer)
                    motion_renderer->set_wrinkles(options.wrinkles);
                if (motion_renderer)
                    motion_renderer->upload(*session.motion_model());
            }

            TransportPanel transport;
            TimelinePanel timeline;
            ScriptPanel script;
            DictionaryPanel dictionary;
            AuPanel aus;
            LightPanel light;
            MixerPanel mixer;
            RigEditorPanel rig_editor;
            if (options.rig_path)
                rig_editor.open(*options.rig_path);
            const FaceModel* uploaded_tint = nullptr;
            HelpOverlay help;
            Layout layout;
            FrameStatistics statistics;

            if (options.screenshot_path) {
                session.wait_idle();
                state.playing = false;
            }
            double last = glfwGetTime();
            int frames = 0;
            int settle_frames = 0;
            int loads_taken = 0;  // good ones
            // A reload after a change on disk, to report once its frame is on the screen.
            std::optional<PlayerSession::ReloadTiming> to_report;
            const bool report_reloads = options.reload_stats || options.screenshot_after_change;
            while (!glfwWindowShouldClose(window)) {
                glfwPollEvents();
                const double now = glfwGetTime();
                const double dt = std::min(0.1, now - last);
                last = now;

                // The session watches the file on its own worker; a frame only takes what it
                // loaded.
                if (session.take_result()) {
                    ++loads_taken;
                    if (report_reloads && session.reload_timing())
                        to_report = session.reload_timing();
                    if (options.screenshot_after_change && loads_taken == 1) {
                        out << "loaded " << options.script_path << "; waiting for it to change"
                            << std::endl;
                    }
                    if (!state.editor_dirty)
                        state.editor_text = session.script_text();
                    state.seek(state.time);  // keep the playhead, clamped to the new length
                    if (audio)
                        audio->set_audio(playback_audio(session.performance()));
                    if (options.screenshot_path)
                        state.seek(Seconds(options.screenshot_at));
                }
                follow_loads_in_history(state);
                if (state.editor_text.empty() && !session.script_text().empty() &&
                    !state.editor_dirty) {
                    state.editor_text = session.script_text();
                }
                if (state.playing && state.source == PlayerState::FaceSource::performance) {
                    Seconds t = state.time + Seconds(dt * state.speed);
                    if (t > session.duration()) {
                        if (state.loop) {
                            t = Seconds(0);
                        } else {
                            t = session.duration();
                            state.playing = false;
                        }
                    }
                    state.time = t;
                }
                if (audio)
                    follow_audio(*audio, state);

                state.backdrops.clear();
                state.viewport_mouse_taken = false;
                rig_editor.update(state);
                ImGui_ImplOpenGL3_NewFrame();
                ImGui_ImplGlfw_NewFrame();
                ImGui::NewFrame();
                handle_shortcuts(state);

                int width = 0, height = 0;
                glfwGetFramebufferSize(window, &width, &height);
                const float w = static_cast<float>(width), h = static_cast<float>(height);

                // The dictionary's pictures are taken in only while its tab shows.
                bool dictionary_drawn = false;
                state.rig_editor_shown = false;
                place(0, layout.top, layout.left, h - layout.bottom - layout.top);
                if (ImGui::Begin("Library", nullptr, kPanelFlags)) {
                    if (ImGui::BeginTabBar("library tabs")) {
                        if (ImGui::BeginTabItem("Dictionary")) {
                            dictionary_drawn = true;
                            dictionary.draw(state);
                            ImGui::EndTabItem();
                        }
                        if (ImGui::BeginTabItem("AUs")) {
                            aus.draw(state);
                            ImGui::EndTabItem();
                        }
                        if (ImGui::BeginTabItem("Light")) {
                            light.draw(state);
                            ImGui::EndTabItem();
                        }
                        if (ImGui::BeginTabItem("Mixer")) {
                            mixer.draw(state);
                            ImGui::EndTabItem();
                        }
                        // With --rig, the editor is what the player was started for.
                        if (ImGui::BeginTabItem("Rig", nullptr,
                                                ImGui::GetFrameCount() <= 2 && options.rig_path
                                                    ? ImGuiTabItemFlags_SetSelected
                                                    : 0)) {
                            state.rig_editor_shown = true;
                            rig_editor.draw(state);
                            ImGui::EndTabItem();
                        }
                        ImGui::EndTabBar();
                    }
                }
                ImGui::End();
                place(w - layout.right, layout.top, layout.right, h - layout.bottom - layout.top);
                if (ImGui::Begin("Script", nullptr, kPanelFlags))
                    script.draw(state);
                ImGui::End();
                place(0, h - layout.bottom, w, layout.bottom);
                if (ImGui::Begin("Timeline", nullptr, kPanelFlags)) {
                    transport.draw(state);
                    timeline.draw(state);
                }
                ImGui::End();
                if (state.show_help)
                    help.draw(state);
                handle_viewport_input(state);
                ImGui::Render();

                // The face in the free middle of the window, then the panels over it.
                const Viewport view{
                    static_cast<int>(layout.left), static_cast<int>(layout.bottom),
                    std::max(1, width - static_cast<int>(layout.left + layout.right)),
                    std::max(1, height - static_cast<int>(layout.bottom + layout.top))};
                glViewport(0, 0, width, height);
                glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                clear_panel_backgrounds(layout, state.backdrops, width, height);
                // A moving face gets the cheap shadows; a still one (paused, not being turned,
                // or a screenshot) the stills' soft ones.
                const ImGuiIO& io = ImGui::GetIO();
                const bool moving = !options.screenshot_path &&
                                    (state.playing || io.MouseDown[0] || io.MouseDown[1] ||
                                     io.MouseDown[2] || io.MouseWheel != 0.0f);
                // A moving default head is drawn from its light version (HeadDetail::light).
                const bool use_light_head = moving && motion_renderer && !state.tinted_model;
                if (state.tinted_model.get() != uploaded_tint) {
                    uploaded_tint = state.tinted_model.get();
                    renderer->upload(uploaded_tint ? *uploaded_tint : session.model());
                }
                Renderer& face = use_light_head ? *motion_renderer : *renderer;
                face.set_quality(moving ? RenderQuality::interactive() : RenderQuality::still());
                const AuFrame shown = state.face_frame();
                face.update(use_light_head ? session.motion_pose_for(shown)
                                           : session.pose_for(shown));
                const Camera camera = viewport_camera(state, face.framing_bounds(), view.aspect());
                state.face_camera = camera;
                state.face_view = {layout.left, layout.top, w - layout.right, h - layout.bottom};
                const Lights lights = state.lights_custom ? state.lights : studio_lights(camera);
                if (!state.lights_custom)
                    state.lights = lights;
                if (moving) {
                    face.draw(camera, lights, view, state.background);
                } else {
                    if (!still_target || still_target->width() != view.width ||
                        still_target->height() != view.height) {
                        still_target.reset();
                        still_target = std::make_unique<RenderTarget>(view.width, view.height, 4);
                        last_still.reset();
                    }
                    // A still face costs a lot to draw (soft shadows, 4x MSAA): drawn once, it
                    // is only copied into the window again until something changes, so that a
                    // paused player stays quick to answer.
                    const StillFrame wanted{
                        shown,        camera, lights, state.background, session.rig_generation(),
                        uploaded_tint};
                    if (last_still != wanted) {
                        still_target->bind();
                        face.draw(camera, lights, Viewport{0, 0, view.width, view.height},
                                  state.background);
                        last_still = wanted;
                    }
                    still_target->resolve_into(0, view.x, view.y);
                }
                glViewport(0, 0, width, height);
                ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

                const bool shot_ready = session.performance() != nullptr &&
                                        (!options.screenshot_after_change || loads_taken >= 2);
                if (options.screenshot_path && shot_ready) {
                    // ImGui needs a couple of frames to size its windows before they look right.
                    // and the dictionary's pictures to be decoded, so screenshots repeat exactly.
                    if (++settle_frames >= 3 &&
                        !(dictionary_drawn && dictionary.pictures_pending())) {
                        std::string error;
                        if (!write_png(read_window(width, height), *options.screenshot_path, error,
                                       options.screenshot_output)) {
                            err << "mien play: " << error << '\n';
                            code = 3;
                        } else {
                            out << "wrote " << *options.screenshot_path << " at "
                                << state.time.count() << " s\n";
                        }
                        break;
                    }
                } else if (options.screenshot_path && !session.loading() &&
                           session.load_count() > 0 && session.performance() == nullptr) {
                    err << format_diagnostics(session.diagnostics());
                    code = 1;
                    break;
                }
                glfwSwapBuffers(window);
                if (to_report) {
                    report_reload(out, options.script_path, *to_report,
                                  std::chrono::steady_clock::now());
                    to_report.reset();
                }
                const double frame_ms = (glfwGetTime() - now) * 1000.0;
                if (options.frame_limit) {
                    if (frames > 10)
                        statistics.milliseconds.push_back(frame_ms);  // skip warm-up
                    if (++frames >= *options.frame_limit)
                        break;
                }
            }
            statistics.report(out);
        }
        still_target.reset();
        renderer.reset();
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}

}  // namespace mien

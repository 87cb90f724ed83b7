#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <glm/geometric.hpp>

#include "app/player_session.h"
#include "face/rig_document.h"
#include "perform/perform.h"
#include "render/camera.h"
#include "render/headless_renderer.h"
#include "render/image.h"
#include "render/lights.h"
#include "support/file_text.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

// The player's fixed layout (app/player.cpp): the face fills the window between a 320-pixel
// library column, a 380-pixel script column and a 250-pixel timeline.
constexpr int kWidth = 1280, kHeight = 720;
constexpr int kLeft = 320, kRight = 380, kBottom = 250;

bool have_xvfb() {
    return std::system("command -v Xvfb >/dev/null 2>&1") == 0;
}

// A command run on an X server of its own, whose display number the server picks (tests run side
// by side; `xvfb-run -a` started twice at once races for one number).
std::string on_new_display(const std::string& command) {
    return "bash " MIEN_TEST_DIR "/on_new_display.sh " + std::to_string(kWidth) + "x" +
           std::to_string(kHeight) + " " + command;
}

int run(const std::string& command) {
    return std::system((command + " >/dev/null 2>&1").c_str());
}

Image crop(const Image& image, int x0, int y0, int w, int h) {
    Image out(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::copy_n(image.pixel(x0 + x, y0 + y), 4, out.pixel(x, y));
        }
    }
    return out;
}

std::string screenshot(const std::string& script, double at, const std::string& out) {
    return on_new_display(MIEN_BINARY " play " + script + " --size " + std::to_string(kWidth) +
                          "x" + std::to_string(kHeight) + " --screenshot " + out + " --at " +
                          std::to_string(at));
}

TEST(PlayerWindow, StartsShowsTheFaceAndMatchesTheHeadlessRender) {
    if (!have_xvfb())
        GTEST_SKIP() << "Xvfb not installed (scripts/setup.sh installs it)";
    const std::string script = MIEN_SOURCE_DIR "/scripts/greeting.mien";
    const std::string shot = testing::TempDir() + "/player.png";
    fs::remove(shot);
    ASSERT_EQ(run(screenshot(script, 1.5, shot)), 0);
    std::string error;
    const std::optional<Image> window = read_png(shot, error);
    ASSERT_TRUE(window) << error;
    ASSERT_EQ(window->width, kWidth);
    ASSERT_EQ(window->height, kHeight);
    const int view_w = kWidth - kLeft - kRight, view_h = kHeight - kBottom;
    const Image viewport = crop(*window, kLeft, 0, view_w, view_h);

    // The same frame without a display.
    PlayerSession session({script, {}});
    session.wait_idle();
    session.take_result();
    ASSERT_NE(session.performance(), nullptr);
    const Pose& pose = session.pose_for(session.sample(std::chrono::duration<double>(1.5)));
    std::vector<Diagnostic> diagnostics;
    auto renderer = HeadlessRenderer::create(diagnostics);
    ASSERT_NE(renderer, nullptr) << format_diagnostics(diagnostics);
    renderer->set_model(session.model());
    ASSERT_TRUE(renderer->set_pose(pose));
    StillOptions options;
    options.width = view_w;
    options.height = view_h;
    options.supersample = 1;
    const Camera camera = frame_view(head_bounds(session.model(), pose), ViewPreset::front,
                                     static_cast<float>(view_w) / static_cast<float>(view_h));
    const Image headless = renderer->render(options, camera, studio_lights(camera));
    ASSERT_FALSE(headless.empty());

    const ImageDifference difference = compare_images(headless, viewport, 40);
    if (difference.mean > 2.0 || difference.fraction_over > 0.01) {
        std::string ignored;
        write_png(viewport, testing::TempDir() + "/player_viewport.png", ignored);
        write_png(difference.visual, testing::TempDir() + "/player_difference.png", ignored);
    }
    EXPECT_LT(difference.mean, 2.0);
    EXPECT_LT(difference.fraction_over, 0.01);

    // And the face is there: the middle of the viewport is not background.
    int face = 0;
    for (int y = view_h / 4; y < view_h * 3 / 4; ++y) {
        for (int x = view_w / 3; x < view_w * 2 / 3; ++x) {
            const std::uint8_t* p = viewport.pixel(x, y);
            if (p[0] > p[2] + 30)
                ++face;  // skin is warm; the background is a cool grey
        }
    }
    EXPECT_GT(face, view_w * view_h / 18);
}

TEST(PlayerWindow, ReportsAScriptWithErrorsInsteadOfShowingNothing) {
    if (!have_xvfb())
        GTEST_SKIP() << "Xvfb not installed (scripts/setup.sh installs it)";
    const std::string script = testing::TempDir() + "/broken.mien";
    std::ofstream(script) << "{smiel} Hello.\n";
    const int status = run(screenshot(script, 0.0, testing::TempDir() + "/broken.png"));
    EXPECT_NE(status, 0);
    EXPECT_FALSE(fs::exists(testing::TempDir() + "/broken.png"));
}

// --no-clobber keeps an existing screenshot, and says so before the window opens and the script
// is spoken, not after the performance has played to the shot's time.
TEST(PlayerWindow, NoClobberKeepsAnExistingScreenshot) {
    if (!have_xvfb())
        GTEST_SKIP() << "Xvfb not installed (scripts/setup.sh installs it)";
    const std::string shot = testing::TempDir() + "/kept.png";
    const std::string said = testing::TempDir() + "/kept.txt";
    std::ofstream(shot) << "the old screenshot";
    const int status =
        std::system((screenshot(MIEN_SOURCE_DIR "/scripts/greeting.mien", 1.0, shot) +
                     " --no-clobber >/dev/null 2>" + said)
                        .c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3);
    std::ifstream kept(shot);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kept), {}), "the old screenshot");
    std::ifstream message(said);
    const std::string text(std::istreambuf_iterator<char>(message), {});
    EXPECT_NE(text.find("exists, and with --no-clobber mien does not replace an existing file"),
              std::string::npos)
        << text;
}

// The window's panels in a screenshot: where the script's text, the face and the timeline are.
struct Region {
    const char* name;
    int x, y, width, height;
};
constexpr Region kScriptPanel{"script panel", kWidth - kRight, 0, kRight, kHeight - kBottom};
constexpr Region kFace{"face", kLeft, 0, kWidth - kLeft - kRight, kHeight - kBottom};
constexpr Region kTimeline{"timeline", 0, kHeight - kBottom, kWidth, kBottom};

Image region_of(const std::string& png, const Region& region) {
    std::string error;
    const std::optional<Image> window = read_png(png, error);
    if (!window || window->width != kWidth || window->height != kHeight)
        return {};
    return crop(*window, region.x, region.y, region.width, region.height);
}

// The part of a window screenshot where the face is.
Image viewport_of(const std::string& png) {
    return region_of(png, kFace);
}

// How an editor saves: a new file renamed over the old one, or the old one rewritten in place
// (truncated, then written).
enum class Save { atomic_replace, in_place };

class PlayerAfterChange : public ::testing::TestWithParam<Save> {};

// `--after-change` waits for the script's text to change on disk (issue 19: it used to take its
// screenshot of the unchanged script, after loading it a second time at the start), and then
// shows the edited script: its text, its face and its timeline.
TEST_P(PlayerAfterChange, WaitsForAnEditAndShowsTheEditedScript) {
    if (!have_xvfb())
        GTEST_SKIP() << "Xvfb not installed (scripts/setup.sh installs it)";
    const bool atomic = GetParam() == Save::atomic_replace;
    const std::string dir = testing::TempDir();
    const std::string name = dir + (atomic ? "/replaced" : "/rewritten");
    const std::string script = name + ".mien";
    const std::string before = name + "-before.png", after = name + "-after.png";
    const std::string fresh = name + "-fresh.png";
    const std::string calm = "@idle off\nHello there, my friend.\n";
    const std::string surprised =
        "@idle off\n{1+2+5E+26E ~1.5s} Hello there, my friend. How are you today?\n";
    std::ofstream(script) << calm;
    fs::remove(after);
    ASSERT_EQ(run(screenshot(script, 0.6, before)), 0);

    FILE* player = popen(
        ("timeout 120 " + screenshot(script, 0.6, after) + " --after-change 2>&1").c_str(), "r");
    ASSERT_NE(player, nullptr);
    std::string printed;
    char line[1024];
    bool edited = false, shot_before_the_edit = false;
    while (std::fgets(line, sizeof line, player)) {
        printed += line;
        if (!edited && printed.find("waiting for it to change") != std::string::npos) {
            // Far longer than a reload at the start takes (well under a second here), with a
            // touch in the middle, which changes the stamp but not the text.
            std::this_thread::sleep_for(std::chrono::milliseconds(1500));
            fs::last_write_time(script, fs::file_time_type::clock::now());
            std::this_thread::sleep_for(std::chrono::milliseconds(1500));
            shot_before_the_edit = fs::exists(after);
            if (atomic) {
                std::ofstream(script + ".new") << surprised;
                fs::rename(script + ".new", script);
            } else {
                std::ofstream(script) << surprised;
            }
            edited = true;
        }
    }
    const int status = pclose(player);
    ASSERT_TRUE(edited) << printed;
    EXPECT_FALSE(shot_before_the_edit) << "the screenshot came before the script changed\n"
                                       << printed;
    ASSERT_EQ(status, 0) << printed;
    EXPECT_NE(printed.find("reloaded " + script + ": written -> face"), std::string::npos)
        << printed;

    // Each part differs from the unedited script's and is what a fresh player of the edited
    // script shows.
    ASSERT_EQ(run(screenshot(script, 0.6, fresh)), 0);
    for (const Region& region : {kScriptPanel, kFace, kTimeline}) {
        const Image was = region_of(before, region), now = region_of(after, region);
        const Image expected = region_of(fresh, region);
        ASSERT_FALSE(was.empty());
        ASSERT_FALSE(now.empty());
        ASSERT_FALSE(expected.empty());
        EXPECT_GT(compare_images(was, now, 40).fraction_over, 0.002)
            << "the " << region.name << " did not follow the edit";
        EXPECT_LT(compare_images(expected, now, 40).mean, 1.0)
            << "the " << region.name << " is not the edited script's";
    }
}

INSTANTIATE_TEST_SUITE_P(Saves, PlayerAfterChange,
                         ::testing::Values(Save::atomic_replace, Save::in_place),
                         [](const ::testing::TestParamInfo<Save>& case_info) {
                             return case_info.param == Save::atomic_replace ? "AtomicReplace"
                                                                            : "InPlaceRewrite";
                         });

TEST(PlayerWindow, PlaysAnotherFaceWithTheRigCarriedToIt) {
    if (!have_xvfb())
        GTEST_SKIP() << "Xvfb not installed (scripts/setup.sh installs it)";
    const std::string ict = MIEN_SHARED_DIR "/faces/ict-facekit/generic_neutral_mesh.obj";
    if (!fs::exists(ict))
        GTEST_SKIP() << "../shared/faces/ict-facekit is absent";
    const std::string shot = testing::TempDir() + "/player-ict.png";
    fs::remove(shot);
    const std::string command = screenshot(MIEN_SOURCE_DIR "/scripts/greeting.mien", 1.5, shot) +
                                " --face " + ict + " 2>&1";
    FILE* player = popen(command.c_str(), "r");
    ASSERT_NE(player, nullptr);
    std::string printed;
    char line[1024];
    while (std::fgets(line, sizeof line, player))
        printed += line;
    ASSERT_EQ(pclose(player), 0) << printed;
    EXPECT_NE(printed.find("landmarks: fitted"), std::string::npos) << printed;
    const Image viewport = viewport_of(shot);
    ASSERT_FALSE(viewport.empty());
    int face = 0;  // warm skin pixels in the middle of the viewport
    for (int y = viewport.height / 4; y < viewport.height * 3 / 4; ++y) {
        for (int x = viewport.width / 3; x < viewport.width * 2 / 3; ++x) {
            const std::uint8_t* p = viewport.pixel(x, y);
            face += p[0] > p[2] + 30 ? 1 : 0;
        }
    }
    EXPECT_GT(face, viewport.width * viewport.height / 18);
}

bool have(const std::string& program) {
    return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

// The text a shell command prints.
std::string output_of(const std::string& command) {
    std::string text;
    if (FILE* pipe = popen(command.c_str(), "r")) {
        char buffer[512];
        while (std::fgets(buffer, sizeof buffer, pipe))
            text += buffer;
        pclose(pipe);
    }
    return text;
}

// An X server of its own and a player running in it, driven as a user drives it: real pointer
// and key events through the XTEST extension (xdotool), pictures of the screen (ffmpeg's x11grab).
class DrivenPlayer {
  public:
    // `options`: more of `mien play`'s options, such as "--rig FILE".
    explicit DrivenPlayer(const std::string& script, const std::string& options = "") {
        // The server picks a free display number and writes it once it accepts connections.
        const std::string number_file =
            testing::TempDir() + "/driven-display-" + std::to_string(::getpid()) + ".txt";
        fs::remove(number_file);
        const std::string server =
            output_of("Xvfb -displayfd 3 -screen 0 " + std::to_string(kWidth) + "x" +
                      std::to_string(kHeight) + "x24 -nolisten tcp 3>" + number_file +
                      " >/dev/null 2>&1 & echo $!");
        server_ = std::atoi(server.c_str());
        for (int i = 0; i < 600 && display_.empty(); ++i) {
            std::ifstream number(number_file);
            int n = -1;
            if (number >> n && n >= 0)
                display_ = ":" + std::to_string(n);
            else
                std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        fs::remove(number_file);
        // Wait for the server, then start the player in it.
        for (int i = 0; i < 100 && run(on_display("xdpyinfo")) != 0 &&
                        run(on_display("xdotool getmouselocation")) != 0;
             ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const std::string pid = output_of(on_display(
            MIEN_BINARY " play " + script + " " + options + " --size " + std::to_string(kWidth) +
            "x" + std::to_string(kHeight) + " >/dev/null 2>&1 & echo $!"));
        player_ = std::atoi(pid.c_str());
        window_ready_ = run(on_display("timeout 60 xdotool search --sync --name '^mien - '")) == 0;
    }
    ~DrivenPlayer() {
        if (player_ > 0)
            run("kill " + std::to_string(player_));
        if (server_ > 0)
            run("kill " + std::to_string(server_));
    }
    bool ready() const { return window_ready_; }
    int act(const std::string& xdotool_arguments) {
        return run(on_display("xdotool " + xdotool_arguments));
    }
    // Dear ImGui 1.86 samples keys once a frame: a press and release within one frame (xdotool's
    // `key`) can go unseen, so the key is held for a fifth of a second.
    int press(const std::string& key) {
        if (act("keydown " + key) != 0)
            return 1;
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        return act("keyup " + key);
    }
    // True once the face moves (the script has loaded and plays), within half a minute.
    bool wait_until_playing() {
        Image last = face_now(testing::TempDir() + "/driven-wait.png");
        for (int i = 0; i < 60; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
            Image now = face_now(testing::TempDir() + "/driven-wait.png");
            if (!last.empty() && !now.empty() && compare_images(last, now, 8).fraction_over > 0.001)
                return true;
            last = std::move(now);
        }
        return false;
    }
    // The screen's face viewport, once the player has had a second to draw what it was told.
    Image face_after_a_second(const std::string& png) {
        std::this_thread::sleep_for(std::chrono::seconds(1));
        return face_now(png);
    }
    // The face once it has come to rest: two looks 0.4 s apart the same. A frame can take a
    // second under load or the sanitizers, so a fixed wait is not enough; half a minute at most.
    Image face_at_rest(const std::string& png) {
        Image last = face_now(png);
        for (int i = 0; i < 75; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(400));
            Image now = face_now(png);
            if (!last.empty() && !now.empty() && compare_images(last, now, 8).fraction_over == 0.0)
                return now;
            last = std::move(now);
        }
        return last;
    }
    // The face once `done` holds for it (the player has drawn what it was told), or after half
    // a minute: the last look either way, for the test to judge.
    template <class Done>
    Image face_once(const std::string& png, Done done) {
        Image now = face_now(png);
        for (int i = 0; i < 75 && (now.empty() || !done(now)); ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(400));
            now = face_now(png);
        }
        return now;
    }
    // The whole screen.
    Image screen_now(const std::string& png) {
        grab(png);
        std::string error;
        auto screen = read_png(png, error);
        return screen ? std::move(*screen) : Image{};
    }
    Image face_now(const std::string& png) {
        grab(png);
        return viewport_of(png);
    }
    // A click as a hand makes it: the pointer rests on the spot first (Dear ImGui's tabs take a
    // press only on an item hovered the frame before), then time for the player to take it (it
    // sees one press a frame, and a still face drawn anew can take half a second under load).
    int click(int x, int y) {
        if (act("mousemove " + std::to_string(x) + " " + std::to_string(y)) != 0)
            return 1;
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        const int result = act("click 1");
        std::this_thread::sleep_for(std::chrono::milliseconds(700));
        return result;
    }
    // The library column's panel below its tabs, with the pointer parked over the face first
    // (so that no row is highlighted) and a fifth of a second for the player to draw it.
    Image library_panel(const std::string& png) {
        act("mousemove 600 300");
        std::this_thread::sleep_for(std::chrono::milliseconds(400));
        grab(png);
        std::string error;
        const auto screen = read_png(png, error);
        return screen ? crop(*screen, 0, 48, kLeft, kHeight - kBottom - 48) : Image{};
    }

  private:
    void grab(const std::string& png) {
        fs::remove(png);
        run(on_display("ffmpeg -v error -y -f x11grab -video_size " + std::to_string(kWidth) + "x" +
                       std::to_string(kHeight) + " -i " + display_ + " -frames:v 1 " + png));
    }
    std::string on_display(const std::string& command) const {
        return "DISPLAY=" + display_ + " " + command;
    }
    std::string display_;
    int server_ = 0, player_ = 0;
    bool window_ready_ = false;
};

// A driven player (above) playing a short script without idle life, its face already moving.
class DrivenPlayerWindow : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!have("Xvfb") || !have("xdotool") || !have("ffmpeg"))
            GTEST_SKIP()
                << "Xvfb, xdotool or ffmpeg not installed (scripts/setup.sh installs them)";
        const std::string script = testing::TempDir() + "/driven.mien";
        std::ofstream(script) << "@idle off\nHello there, my friend. How are you today?\n";
        driven.emplace(script);
        ASSERT_TRUE(driven->ready()) << "the player's window did not appear";
        ASSERT_TRUE(driven->wait_until_playing()) << "the face did not start to move";
    }
    std::optional<DrivenPlayer> driven;
};

TEST_F(DrivenPlayerWindow, ClickingADictionaryEntryShowsItOnTheFace) {
    DrivenPlayer& player = *driven;
    // Pause with the transport's button (the bottom panel's first), and check that it holds.
    ASSERT_EQ(player.click(38, 507), 0);
    const Image paused = player.face_at_rest(testing::TempDir() + "/driven-paused.png");
    const Image still = player.face_after_a_second(testing::TempDir() + "/driven-still.png");
    // The first entry's picture ("agreement": a nod and a smile) in the dictionary column.
    ASSERT_EQ(player.click(40, 105), 0);
    const Image preview = player.face_once(
        testing::TempDir() + "/driven-preview.png",
        [&](const Image& face) { return compare_images(paused, face, 40).fraction_over > 0.01; });
    // Escape (to the window given the keyboard: there is no window manager to do it) goes back
    // to the performance, where it was paused.
    ASSERT_EQ(player.act("mousemove 600 300 search --name '^mien - ' windowfocus --sync"), 0);
    ASSERT_EQ(player.press("Escape"), 0);
    const Image back = player.face_once(
        testing::TempDir() + "/driven-back.png",
        [&](const Image& face) { return compare_images(paused, face, 8).fraction_over < 0.001; });
    ASSERT_FALSE(paused.empty());
    ASSERT_FALSE(still.empty());
    ASSERT_FALSE(preview.empty());
    ASSERT_FALSE(back.empty());
    EXPECT_LT(compare_images(paused, still, 8).fraction_over, 0.001) << "the button did not pause";
    EXPECT_GT(compare_images(paused, preview, 40).fraction_over, 0.01)
        << "clicking the entry did not change the face";
    EXPECT_LT(compare_images(paused, back, 8).fraction_over, 0.001) << "Escape did not go back";
}

// The mixer panel (the seed's MixerOptionWindow) reordered as a user would: a row's arrow moves
// it, "Reset" brings the file's order back, and dragging the row down past its neighbour's
// middle gives the order the arrow gave (rows of two and three lines: the drag must not run
// ahead of the pointer).
TEST_F(DrivenPlayerWindow, TheMixerOrderFollowsArrowsDragsAndReset) {
    DrivenPlayer& player = *driven;
    ASSERT_EQ(player.click(38, 507), 0);  // pause: less for llvmpipe to do
    ASSERT_EQ(player.click(193, 36), 0);  // the library's "Mixer" tab
    const std::string dir = testing::TempDir();
    const Image file_order = player.library_panel(dir + "/mixer-file.png");
    // The first channel override's "down" arrow.
    ASSERT_EQ(player.click(38, 190), 0);
    const Image arrowed = player.library_panel(dir + "/mixer-arrow.png");
    ASSERT_EQ(player.click(99, 146), 0);  // "Reset to the file's order"
    const Image reset = player.library_panel(dir + "/mixer-reset.png");
    // Drag the first override's text down, in steps, to just past the second's middle (its
    // three lines span about y 216-254 before the move).
    ASSERT_EQ(player.act("mousemove 150 195 mousedown 1"), 0);
    for (int y = 200; y <= 240; y += 5) {
        ASSERT_EQ(player.act("mousemove 150 " + std::to_string(y)), 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(60));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_EQ(player.act("mouseup 1"), 0);
    const Image dragged = player.library_panel(dir + "/mixer-drag.png");

    ASSERT_FALSE(file_order.empty());
    ASSERT_FALSE(arrowed.empty());
    ASSERT_FALSE(reset.empty());
    ASSERT_FALSE(dragged.empty());
    EXPECT_GT(compare_images(file_order, arrowed, 40).fraction_over, 0.005)
        << "the arrow did not move the row";
    EXPECT_EQ(compare_images(file_order, reset, 8).fraction_over, 0.0)
        << "Reset did not bring the file's order back";
    EXPECT_EQ(compare_images(arrowed, dragged, 8).fraction_over, 0.0)
        << "dragging past the neighbour's middle did not give the arrow's order";
}

// The text on disk once it differs from `was`, within 20 s; `was` if it never does.
std::string changed_file(const std::string& path, const std::string& was) {
    for (int i = 0; i < 100; ++i) {
        const std::string now = file_text(path);
        if (now != was && !now.empty())
            return now;
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return was;
}

// A block dragged along its track with the real pointer (issue 15): the span moves to the word
// it is let go nearest, its close tag with its last word, and Ctrl+S writes exactly that text;
// Ctrl+Z then Ctrl+S write the old text back. Where the words and blocks are is computed from the
// same performance the player makes (the timeline's layout: time 0 at x 88, 120 pixels a
// second; the lower face's lane at y 586-606).
TEST(DrivenTimeline, DraggingABlockMovesItsEmblemInTheFileOnDisk) {
    if (!have("Xvfb") || !have("xdotool") || !have("ffmpeg"))
        GTEST_SKIP() << "Xvfb, xdotool or ffmpeg not installed (scripts/setup.sh installs them)";
    const std::string script = testing::TempDir() + "/dragged.mien";
    const std::string before =
        "@idle off\n{smile 60%} Hello there, my friend. {/smile} How are you today? {nod} Fine.\n";
    const std::string after =
        "@idle off\nHello there, my friend. {smile 60%} How are you today? {/smile} {nod} Fine.\n";
    std::ofstream(script) << before;
    const PerformResult performed = perform_file(script);
    ASSERT_TRUE(performed.ok());
    const ExpressionInstance* smile = nullptr;
    for (const ExpressionInstance& i : performed.performance.instances())
        if (i.name == "smile")
            smile = &i;
    ASSERT_NE(smile, nullptr);
    const auto& words = performed.performance.timeline().words;
    ASSERT_GE(words.size(), 5u);
    const auto x_of = [](double t) { return static_cast<int>(std::lround(88.0 + 120.0 * t)); };
    const double grab_at = (smile->envelope.apex_start + smile->envelope.apex_end).count() / 2;
    // A span's start is its apex's; let go where it would start at "How" less the anticipation.
    const double shift = (words[4].start - Seconds(0.12) - smile->envelope.apex_start).count();

    DrivenPlayer player(script);
    ASSERT_TRUE(player.ready()) << "the player's window did not appear";
    ASSERT_TRUE(player.wait_until_playing()) << "the face did not start to move";
    ASSERT_EQ(player.click(38, 507), 0);  // pause
    const int x = x_of(grab_at), y = 596;
    // The pointer rests on the block for frames before the press (a still face drawn anew can
    // take half a second a frame under load), as a hand's does.
    ASSERT_EQ(player.act("mousemove " + std::to_string(x - 1) + " " + std::to_string(y)), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    ASSERT_EQ(player.act("mousemove " + std::to_string(x) + " " + std::to_string(y)), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    ASSERT_EQ(player.act("mousedown 1"), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const int to = x + static_cast<int>(std::lround(120.0 * shift));
    for (int step = 1; step <= 10; ++step) {
        ASSERT_EQ(player.act("mousemove " + std::to_string(x + (to - x) * step / 10) + " " +
                             std::to_string(y)),
                  0);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const std::string dragging = testing::TempDir() + "/timeline-dragging.png";
    player.face_now(dragging);  // the whole window: the drag's outline under the pointer
    ASSERT_EQ(player.act("mouseup 1"), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    // Unsaved until Ctrl+S (the keys go to the window given the keyboard: no window manager).
    EXPECT_EQ(file_text(script), before);
    // Keys are held for longer than a slow frame (a still face drawn anew after the edit's
    // reload): a press and release between two frames goes unseen.
    const auto hold = [&](const std::string& keys) {
        EXPECT_EQ(player.act("keydown " + keys), 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(800));
        EXPECT_EQ(player.act("keyup " + keys), 0);
    };
    ASSERT_EQ(player.act("search --name '^mien - ' windowfocus --sync"), 0);
    hold("ctrl+s");
    EXPECT_EQ(changed_file(script, before), after);
    player.face_at_rest(testing::TempDir() + "/timeline-dragged.png");

    hold("ctrl+z");
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    hold("ctrl+s");
    EXPECT_EQ(changed_file(script, after), before);
}

// A suggestion accepted with the real pointer (issue 15): the ghost of question brows on the
// question's last stressed word becomes its emblem in the text, and Ctrl+S writes exactly that.
// The ghost's place is computed from the accepted script's own performance (the upper face's
// lane at y 566-586).
TEST(DrivenTimeline, ClickingAGhostAcceptsItsSuggestion) {
    if (!have("Xvfb") || !have("xdotool") || !have("ffmpeg"))
        GTEST_SKIP() << "Xvfb, xdotool or ffmpeg not installed (scripts/setup.sh installs them)";
    const std::string script = testing::TempDir() + "/ghosted.mien";
    const std::string before = "@idle off\nAre you really there?\n";
    const std::string after = "@idle off\nAre you {question_brows} really there?\n";
    std::ofstream(script) << before;
    const std::string accepted = testing::TempDir() + "/ghost-accepted.mien";
    std::ofstream(accepted) << after;
    const PerformResult performed = perform_file(accepted);
    ASSERT_TRUE(performed.ok());
    ASSERT_EQ(performed.performance.instances().size(), 1u);
    const Envelope& ghost = performed.performance.instances()[0].envelope;
    const int x =
        static_cast<int>(std::lround(88.0 + 120.0 * (ghost.start + ghost.end).count() / 2));

    DrivenPlayer player(script);
    ASSERT_TRUE(player.ready()) << "the player's window did not appear";
    ASSERT_TRUE(player.wait_until_playing()) << "the face did not start to move";
    ASSERT_EQ(player.click(38, 507), 0);  // pause
    player.face_now(testing::TempDir() + "/timeline-ghost.png");
    ASSERT_EQ(player.act("mousemove " + std::to_string(x - 1) + " 576"), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    ASSERT_EQ(player.click(x, 576), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    EXPECT_EQ(file_text(script), before) << "unsaved until Ctrl+S";
    ASSERT_EQ(player.act("search --name '^mien - ' windowfocus --sync"), 0);
    EXPECT_EQ(player.act("keydown ctrl+s"), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    EXPECT_EQ(player.act("keyup ctrl+s"), 0);
    EXPECT_EQ(changed_file(script, before), after);
}

// The player takes the performance options every verb takes, and plays what tracks plots with
// them: rules that cap AU12 at 0 make a script that shows AU12 look, in the viewport, as the
// same script without it; another --seed moves idle life. (tests/cli/same_performance_test.cpp
// holds the same for render and export.)
TEST(PlayerWindow, PlaysThePerformanceTheRulesAndTheSeedMake) {
    if (!have_xvfb())
        GTEST_SKIP() << "Xvfb not installed (scripts/setup.sh installs it)";
    const fs::path dir = fs::path(testing::TempDir()) / "player-options";
    fs::remove_all(dir);
    fs::create_directories(dir / "a");
    fs::create_directories(dir / "b");
    std::ifstream default_rules(MIEN_SOURCE_DIR "/lexicon/rules/blend.rules");
    std::ofstream(dir / "capped.rules") << default_rules.rdbuf() << "cap 12 at 0%\n";
    std::ofstream(dir / "a/talk.mien") << "@idle off\n{12} Hello there, how are you today?\n";
    std::ofstream(dir / "b/talk.mien") << "@idle off\nHello there, how are you today?\n";
    std::ofstream(dir / "idle.mien") << "Hello there, how are you today? {pause 3s}\n";
    const auto face_at = [&](const std::string& script, double at, const std::string& options,
                             const std::string& name) {
        const std::string shot = (dir / name).string();
        EXPECT_EQ(run(screenshot((dir / script).string(), at, shot) + " --no-speech " + options), 0)
            << name;
        return viewport_of(shot);
    };
    const Image capped =
        face_at("a/talk.mien", 0.4, "--rules " + (dir / "capped.rules").string(), "capped.png");
    const Image smiling = face_at("a/talk.mien", 0.4, "", "smiling.png");
    const Image plain = face_at("b/talk.mien", 0.4, "", "plain.png");
    ASSERT_FALSE(capped.empty());
    ASSERT_FALSE(smiling.empty());
    ASSERT_FALSE(plain.empty());
    EXPECT_EQ(compare_images(plain, capped, 0).fraction_over, 0.0)
        << "--rules did not reach the player's performance";
    EXPECT_GT(compare_images(plain, smiling, 8).fraction_over, 0.0) << "AU12 does not show";

    const Image seed_1 = face_at("idle.mien", 2.5, "", "seed-1.png");
    const Image seed_2 = face_at("idle.mien", 2.5, "--seed 2", "seed-2.png");
    ASSERT_FALSE(seed_1.empty());
    ASSERT_FALSE(seed_2.empty());
    EXPECT_GT(compare_images(seed_1, seed_2, 8).fraction_over, 0.0)
        << "--seed did not reach the player's idle life";
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mien

namespace mien {
namespace {

std::vector<std::string> text_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        lines.push_back(text.substr(at, end - at));
        at = end + 1;
    }
    return lines;
}

// Where the screen shows pixels of one colour (within 6 per channel): their mean, or nothing.
std::optional<std::pair<int, int>> find_colour(const Image& image, int r, int g, int b, int x0 = 0,
                                               int y0 = 0, int x1 = kWidth, int y1 = kHeight,
                                               int* count = nullptr) {
    long sx = 0, sy = 0, n = 0;
    for (int y = y0; y < std::min(y1, image.height); ++y) {
        for (int x = x0; x < std::min(x1, image.width); ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (std::abs(p[0] - r) <= 6 && std::abs(p[1] - g) <= 6 && std::abs(p[2] - b) <= 6) {
                sx += x;
                sy += y;
                ++n;
            }
        }
    }
    if (count)
        *count = static_cast<int>(n);
    if (n < 10)
        return std::nullopt;
    return std::make_pair(static_cast<int>(sx / n), static_cast<int>(sy / n));
}

// The rig editor (the Rig tab, `--rig FILE`) driven by hand: the selected term's centre handle
// (its yellow disc) dragged over the face and its X radius handle (red) outward, saved with
// Ctrl+S: the file differs from the original on that term's line alone, centre and radius
// changed; Ctrl+Z twice and Ctrl+S give the file back byte for byte;
// then a broken file written on disk shows its diagnostics in the panel (red text) while the
// face keeps the last good rig.
TEST(RigEditorWindow, DragsACentreRadiusAndDirectionSavesOneLineUndoesAndShowsBadDiagnostics) {
    if (!have("Xvfb") || !have("xdotool") || !have("ffmpeg"))
        GTEST_SKIP() << "Xvfb, xdotool or ffmpeg not installed (scripts/setup.sh installs them)";
    const std::string dir = testing::TempDir();
    const std::string script = dir + "/rig-editor.mien";
    const std::string rig = dir + "/rig-editor-rig.txt";
    std::ofstream(script) << "@idle off\nHello there.\n";
    const std::string original = MIEN_SOURCE_DIR "/assets/rig/default_rig.txt";
    const std::string before = file_text(original);
    std::ofstream(rig, std::ios::binary) << before;
    DrivenPlayer player(script, "--rig " + rig);
    ASSERT_TRUE(player.ready()) << "the player's window did not appear";

    // The handle of AU12's first term (the editor opens on AU12): a yellow disc on the face.
    std::optional<std::pair<int, int>> handle;
    for (int i = 0; i < 75 && !handle; ++i) {
        handle = find_colour(player.screen_now(dir + "/rig-editor-start.png"), 255, 220, 40, kLeft,
                             0, kWidth - kRight, kHeight - kBottom);
        if (!handle)
            std::this_thread::sleep_for(std::chrono::milliseconds(400));
    }
    ASSERT_TRUE(handle) << "no centre handle on the face";
    const Image face_before = player.face_at_rest(dir + "/rig-editor-before.png");
    auto [hx, hy] = *handle;
    ASSERT_EQ(player.act("mousemove " + std::to_string(hx) + " " + std::to_string(hy)), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    ASSERT_EQ(player.act("mousedown 1"), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    for (int step = 1; step <= 8; ++step) {
        ASSERT_EQ(player.act("mousemove " + std::to_string(hx + 3 * step) + " " +
                             std::to_string(hy - 4 * step)),
                  0);
        std::this_thread::sleep_for(std::chrono::milliseconds(120));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_EQ(player.act("mouseup 1"), 0);
    // Then its X radius handle (red) dragged outward: the same term, the same line.
    std::optional<std::pair<int, int>> radius;
    for (int i = 0; i < 25 && !radius; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(400));
        radius = find_colour(player.screen_now(dir + "/rig-editor-radius.png"), 255, 80, 80, kLeft,
                             0, kWidth - kRight, kHeight - kBottom);
    }
    ASSERT_TRUE(radius) << "no radius handle on the face";
    ASSERT_EQ(player.act("mousemove " + std::to_string(radius->first) + " " +
                         std::to_string(radius->second)),
              0);
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    ASSERT_EQ(player.act("mousedown 1"), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    for (int step = 1; step <= 6; ++step) {
        ASSERT_EQ(player.act("mousemove " + std::to_string(radius->first + 5 * step) + " " +
                             std::to_string(radius->second)),
                  0);
        std::this_thread::sleep_for(std::chrono::milliseconds(120));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_EQ(player.act("mouseup 1"), 0);
    // Then its direction's tip (magenta) turned: the same line again, its angles.
    std::optional<std::pair<int, int>> tip;
    for (int i = 0; i < 25 && !tip; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(400));
        tip = find_colour(player.screen_now(dir + "/rig-editor-direction.png"), 230, 60, 230, kLeft,
                          0, kWidth - kRight, kHeight - kBottom);
    }
    ASSERT_TRUE(tip) << "no direction handle on the face";
    ASSERT_EQ(
        player.act("mousemove " + std::to_string(tip->first) + " " + std::to_string(tip->second)),
        0);
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    ASSERT_EQ(player.act("mousedown 1"), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    for (int step = 1; step <= 6; ++step) {
        ASSERT_EQ(player.act("mousemove " + std::to_string(tip->first + 4 * step) + " " +
                             std::to_string(tip->second + 4 * step)),
                  0);
        std::this_thread::sleep_for(std::chrono::milliseconds(120));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_EQ(player.act("mouseup 1"), 0);
    const Image face_moved = player.face_at_rest(dir + "/rig-editor-moved.png");
    auto save_with_keys = [&](const std::string& keys) {
        EXPECT_EQ(player.act("mousemove 600 300 search --name '^mien - ' windowfocus --sync"), 0);
        // Held for longer than a frame takes under load (a rebuilt rig can cost half a second
        // there), then the face left to settle, so that the next key lands on a new frame.
        EXPECT_EQ(player.act("keydown " + keys), 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(800));
        EXPECT_EQ(player.act("keyup " + keys), 0);
        player.face_at_rest(dir + "/rig-editor-keys.png");
    };
    save_with_keys("ctrl+s");
    std::string saved;
    for (int i = 0; i < 50 && (saved = file_text(rig)) == before; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto old_lines = text_lines(before), new_lines = text_lines(saved);
    ASSERT_EQ(old_lines.size(), new_lines.size());
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < old_lines.size(); ++i)
        if (old_lines[i] != new_lines[i])
            changed.push_back(i);
    ASSERT_EQ(changed.size(), 1u) << "the save changed other lines than the dragged term's";
    EXPECT_TRUE(old_lines[changed[0]].starts_with("term 12 mirror centre"))
        << old_lines[changed[0]];
    EXPECT_TRUE(new_lines[changed[0]].starts_with("term 12 mirror centre"))
        << new_lines[changed[0]];
    // Both the centre and the radii were rewritten (the X radius grew).
    RigDocument was("was", before), now("now", saved);
    ASSERT_TRUE(now.text_ok()) << format_diagnostics(now.diagnostics());
    const LinearTerm* term_was = nullptr;
    const LinearTerm* term_now = nullptr;
    for (const LinearTerm& t : was.data().terms)
        if (t.line == static_cast<int>(changed[0]) + 1 && !t.mirror_copy)
            term_was = &t;
    for (const LinearTerm& t : now.data().terms)
        if (t.line == static_cast<int>(changed[0]) + 1 && !t.mirror_copy)
            term_now = &t;
    ASSERT_TRUE(term_was && term_now);
    EXPECT_GT(glm::distance(term_was->centre, term_now->centre), 0.02f);
    EXPECT_LT(term_now->precision[0][0], 0.9f * term_was->precision[0][0]) << "radius not scaled";
    EXPECT_NEAR(term_now->precision[1][1], term_was->precision[1][1],
                0.01f * term_was->precision[1][1]);
    EXPECT_GT(glm::distance(term_was->angles, term_now->angles), 0.05f) << "not turned";
    EXPECT_GT(compare_images(face_before, face_moved, 30).fraction_over, 0.002)
        << "moving the centre did not change the face";

    // Undo, save: the file is back, byte for byte.
    save_with_keys("ctrl+z");  // the direction
    save_with_keys("ctrl+z");  // the radius
    save_with_keys("ctrl+z");  // the centre
    save_with_keys("ctrl+s");
    std::string undone;
    for (int i = 0; i < 50 && (undone = file_text(rig)) != before; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_TRUE(undone == before) << "undo and save did not give the file back";
    const Image face_undone = player.face_at_rest(dir + "/rig-editor-undone.png");
    EXPECT_LT(compare_images(face_before, face_undone, 30).fraction_over, 0.002)
        << "undo did not bring the face back";

    // A broken rig written on disk: its diagnostics in the panel, in red; the face unchanged.
    std::string broken = before;
    broken.replace(broken.find("term 12 mirror centre"), 21, "term 12 mirror centr");
    std::ofstream(rig, std::ios::binary) << broken;
    int red = 0;
    for (int i = 0; i < 40 && red < 50; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        find_colour(player.screen_now(dir + "/rig-editor-bad.png"), 255, 115, 102, 0, 48, kLeft,
                    kHeight - kBottom, &red);
    }
    EXPECT_GE(red, 50) << "no diagnostics shown for the broken file";
    const Image face_bad = player.face_at_rest(dir + "/rig-editor-bad-face.png");
    EXPECT_LT(compare_images(face_before, face_bad, 30).fraction_over, 0.002)
        << "the face did not keep the last good rig";
}

}  // namespace
}  // namespace mien

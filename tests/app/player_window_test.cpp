#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/player_session.h"
#include "render/camera.h"
#include "render/headless_renderer.h"
#include "render/image.h"
#include "render/lights.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

// The player's fixed layout (app/player.cpp): the face fills the window between a 320-pixel
// library column, a 380-pixel script column and a 250-pixel timeline.
constexpr int kWidth = 1280, kHeight = 720;
constexpr int kLeft = 320, kRight = 380, kBottom = 250;

bool have_xvfb() {
    return std::system("command -v xvfb-run >/dev/null 2>&1") == 0;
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
    return "xvfb-run -a -s '-screen 0 " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
           "x24' " MIEN_BINARY " play " + script + " --size " + std::to_string(kWidth) + "x" +
           std::to_string(kHeight) + " --screenshot " + out + " --at " + std::to_string(at);
}

TEST(PlayerWindow, StartsShowsTheFaceAndMatchesTheHeadlessRender) {
    if (!have_xvfb())
        GTEST_SKIP() << "xvfb-run not installed (scripts/setup.sh installs it)";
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
        GTEST_SKIP() << "xvfb-run not installed (scripts/setup.sh installs it)";
    const std::string script = testing::TempDir() + "/broken.mien";
    std::ofstream(script) << "{smiel} Hello.\n";
    const int status = run(screenshot(script, 0.0, testing::TempDir() + "/broken.png"));
    EXPECT_NE(status, 0);
    EXPECT_FALSE(fs::exists(testing::TempDir() + "/broken.png"));
}

// The part of a window screenshot where the face is.
Image viewport_of(const std::string& png) {
    std::string error;
    const std::optional<Image> window = read_png(png, error);
    if (!window || window->width != kWidth || window->height != kHeight)
        return {};
    return crop(*window, kLeft, 0, kWidth - kLeft - kRight, kHeight - kBottom);
}

TEST(PlayerWindow, EditingTheScriptOnDiskChangesTheFaceWhileItRuns) {
    if (!have_xvfb())
        GTEST_SKIP() << "xvfb-run not installed (scripts/setup.sh installs it)";
    const std::string script = testing::TempDir() + "/edited.mien";
    const std::string before = testing::TempDir() + "/edited-before.png";
    const std::string after = testing::TempDir() + "/edited-after.png";
    const std::string calm = "@idle off\nHello there, my friend.\n";
    const std::string surprised = "@idle off\n{1+2+5E+26E ~1.5s} Hello there, my friend.\n";
    std::ofstream(script) << calm;
    ASSERT_EQ(run(screenshot(script, 0.6, before)), 0);

    // The same script while a player runs: change it on disk once the player has loaded it.
    FILE* player = popen(
        ("timeout 120 " + screenshot(script, 0.6, after) + " --after-change 2>&1").c_str(), "r");
    ASSERT_NE(player, nullptr);
    std::string printed;
    char line[1024];
    bool edited = false;
    while (std::fgets(line, sizeof line, player)) {
        printed += line;
        if (!edited && printed.find("waiting for it to change") != std::string::npos) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            std::ofstream(script) << surprised;
            edited = true;
        }
    }
    const int status = pclose(player);
    ASSERT_TRUE(edited) << printed;
    ASSERT_EQ(status, 0) << printed;

    const Image calm_face = viewport_of(before), edited_face = viewport_of(after);
    ASSERT_FALSE(calm_face.empty());
    ASSERT_FALSE(edited_face.empty());
    // Raised brows, widened eyes and a dropped jaw change a good part of the face.
    const ImageDifference difference = compare_images(calm_face, edited_face, 40);
    EXPECT_GT(difference.fraction_over, 0.01) << "the face did not follow the edit";

    // And it is the edited script's face: the same as a fresh player showing it.
    const std::string fresh = testing::TempDir() + "/edited-fresh.png";
    ASSERT_EQ(run(screenshot(script, 0.6, fresh)), 0);
    const ImageDifference same = compare_images(viewport_of(fresh), edited_face, 40);
    EXPECT_LT(same.mean, 1.0);
}

TEST(PlayerWindow, PlaysAnotherFaceWithTheRigCarriedToIt) {
    if (!have_xvfb())
        GTEST_SKIP() << "xvfb-run not installed (scripts/setup.sh installs it)";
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

}  // namespace
}  // namespace mien

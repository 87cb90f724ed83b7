#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/ict_head.h"
#include "face/landmark_file.h"
#include "face/landmark_fit.h"
#include "face/model_import.h"
#include "face/point_grid.h"
#include "face/rig_data.h"

namespace mien {
namespace {

using L = Landmark;

TEST(PointGrid, NearestIsTheBruteForceNearest) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<glm::vec3> points;
    for (int i = 0; i < 2000; ++i) {
        // Points on a sphere, a surface like a head's.
        points.push_back(glm::normalize(glm::vec3(u(random), u(random), u(random))));
    }
    const PointGrid grid(points);
    for (int q = 0; q < 300; ++q) {
        const glm::vec3 query(1.5f * u(random), 1.5f * u(random), 1.5f * u(random));
        std::int64_t best = -1;
        float best_d = 0.4f;
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (glm::length(points[i] - query) < best_d) {
                best_d = glm::length(points[i] - query);
                best = static_cast<std::int64_t>(i);
            }
        }
        ASSERT_EQ(grid.nearest(query, 0.4f), best) << "query " << q;
    }
    // Unbounded, from far outside the grid: still the nearest.
    const glm::vec3 far(40.0f, 3.0f, -2.0f);
    std::size_t best = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (glm::length(points[i] - far) < glm::length(points[best] - far))
            best = i;
    }
    EXPECT_EQ(grid.nearest(far, std::numeric_limits<float>::max()),
              static_cast<std::int64_t>(best));
    EXPECT_EQ(PointGrid({}).nearest(glm::vec3(0.0f), 1.0f), -1);
}

// The default head moved by a known similarity (a turn of 8° and a nod of 5°, 12 % larger,
// shifted as if standing on a body), its parts kept or its skin alone.
FaceModel moved_default_head(const Similarity& s, bool skin_only) {
    FaceModel model;
    for (const MeshPart& part : default_head().model.parts) {
        if (skin_only && part.kind != PartKind::skin)
            continue;
        MeshPart moved = part;
        for (glm::vec3& p : moved.positions)
            p = s.apply(p);
        compute_normals(moved.positions, moved.indices, moved.normals);
        model.parts.push_back(std::move(moved));
    }
    return model;
}

Similarity known_similarity() {
    Similarity s;
    s.scale = 1.12f;
    s.rotation = glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(8.0f), glm::vec3(0, 1, 0)) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(5.0f), glm::vec3(1, 0, 0)));
    s.translation = glm::vec3(0.03f, 1.52f, -0.02f);
    return s;
}

void expect_recovers(const Similarity& truth, const LandmarkFit& fit) {
    ASSERT_TRUE(fit.ok()) << format_diagnostics(fit.diagnostics);
    const Similarity& s = fit.report.similarity;
    EXPECT_NEAR(s.scale, truth.scale, 0.01f);
    // Rotation: the angle of truthᵀ · found.
    const glm::mat3 r = glm::transpose(truth.rotation) * s.rotation;
    const float angle =
        std::acos(std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0f) * 0.5f, -1.0f, 1.0f));
    EXPECT_LT(glm::degrees(angle), 0.5f);
    EXPECT_LT(glm::length(s.translation - truth.translation), 0.001f);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(fit.report.stretch[k], 1.0f, 0.01f);
    EXPECT_LT(fit.report.rms_distance, 0.0005f);
    const FaceLandmarks& ref = default_head().landmarks;
    for (std::size_t l = 0; l < kLandmarkCount; ++l) {
        EXPECT_LT(glm::length(fit.landmarks->position[l] - truth.apply(ref.position[l])), 0.001f)
            << landmark_name(static_cast<L>(l));
    }
}

TEST(LandmarkFit, RecoversAKnownSimilarityOfTheDefaultHead) {
    const Similarity truth = known_similarity();
    expect_recovers(truth, fit_landmarks(moved_default_head(truth, false)));
}

TEST(LandmarkFit, RecoversItWithoutEyeballsToStartFrom) {
    const Similarity truth = known_similarity();
    expect_recovers(truth, fit_landmarks(moved_default_head(truth, true)));
}

TEST(LandmarkFit, RefusesWhatIsNotAFace) {
    // A head-sized box, as a model's skin: the fit meets it on a few per cent of the face.
    MeshPart box;
    box.kind = PartKind::skin;
    for (int i = 0; i < 8; ++i) {
        box.positions.emplace_back((i & 1) ? 0.08f : -0.08f, (i & 2) ? 0.12f : -0.12f,
                                   (i & 4) ? 0.10f : -0.10f);
    }
    box.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                   2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    compute_normals(box.positions, box.indices, box.normals);
    FaceModel model;
    model.parts.push_back(box);
    const LandmarkFit fit = fit_landmarks(model);
    EXPECT_FALSE(fit.ok());
    ASSERT_FALSE(fit.diagnostics.empty());
    EXPECT_NE(format_diagnostics(fit.diagnostics).find("does not look like a face"),
              std::string::npos)
        << format_diagnostics(fit.diagnostics);
}

TEST(LandmarkFit, AModelWithoutSkinIsAnError) {
    FaceModel model;
    MeshPart eye = default_head().model.parts[1];
    model.parts.push_back(eye);
    const LandmarkFit fit = fit_landmarks(model);
    EXPECT_FALSE(fit.ok());
    ASSERT_FALSE(fit.diagnostics.empty());
    EXPECT_NE(fit.diagnostics[0].message.find("no skin"), std::string::npos);
}

// ICT FaceKit's head read through Assimp (as `--face` reads it), with ground truth from the
// Multi-PIE 68 landmark vertices its README lists (tests/face/ict_head.cpp reads them in the
// file's own vertex order, which the import does not keep). Both are in metres in the file's
// axes.
struct IctCase {
    FaceModel imported;
    testing::IctHead truth;
};

const IctCase* ict_case() {
    static const std::optional<IctCase> c = []() -> std::optional<IctCase> {
        auto truth = testing::load_ict_head(MIEN_SHARED_DIR);
        if (!truth)
            return std::nullopt;
        ModelImport import = import_face_model(std::string(MIEN_SHARED_DIR) +
                                               "/faces/ict-facekit/generic_neutral_mesh.obj");
        if (!import.ok())
            return std::nullopt;
        return IctCase{std::move(*import.model), std::move(*truth)};
    }();
    return c ? &*c : nullptr;
}

const LandmarkFit& ict_fit() {
    static const LandmarkFit fit = fit_landmarks(ict_case()->imported);
    return fit;
}

// The centre of the sphere that fits a part's vertices best (algebraic least squares).
glm::vec3 sphere_centre(const MeshPart& part) {
    glm::dmat4 ata(0.0);
    glm::dvec4 atb(0.0);
    for (const glm::vec3& q : part.positions) {
        const glm::dvec4 a(2.0 * q.x, 2.0 * q.y, 2.0 * q.z, 1.0);
        const double b = glm::dot(glm::dvec3(q), glm::dvec3(q));
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < 4; ++c)
                ata[c][r] += a[r] * a[c];
            atb[r] += a[r] * b;
        }
    }
    const glm::dvec4 x = glm::inverse(ata) * atb;
    return {static_cast<float>(x.x), static_cast<float>(x.y), static_cast<float>(x.z)};
}

// Ground truth in mien's own terms where ICT's landmarks mean something else.
FaceLandmarks ict_ground_truth(const IctCase& c) {
    FaceLandmarks truth = c.truth.landmarks;
    // Multi-PIE 8 is the menton, the chin's lowest point; mien's chin is the pogonion, the most
    // forward point of the chin on the midline, found here on ICT's skin below the lower lip.
    const MeshPart& face = c.truth.model.parts[0];
    glm::vec3 pogonion(0.0f, 0.0f, -1.0f);
    for (const glm::vec3& p : face.positions) {
        if (std::fabs(p.x) < 0.002f && p.y < truth[L::lip_lower].y - 0.010f &&
            p.y > truth[L::chin].y && p.z > pogonion.z)
            pogonion = p;
    }
    truth[L::chin] = pogonion;
    // The README gives no eye centres (the helper averages the eyeball's vertices, which the
    // iris in front pulls 6 mm forward): the centre of the sclera's sphere is the pivot.
    for (const MeshPart& part : c.imported.parts) {
        if (part.name == "M_ScleraLeft")
            truth[L::eye_centre_left] = sphere_centre(part);
        if (part.name == "M_ScleraRight")
            truth[L::eye_centre_right] = sphere_centre(part);
    }
    return truth;
}

TEST(LandmarkFit, FindsTheIctHeadsLandmarks) {
    if (!ict_case())
        GTEST_SKIP() << "../shared/faces/ict-facekit is absent";
    const LandmarkFit& fit = ict_fit();
    ASSERT_TRUE(fit.ok()) << format_diagnostics(fit.diagnostics);
    EXPECT_TRUE(fit.report.eyes_from_parts);
    const FaceLandmarks truth = ict_ground_truth(*ict_case());
    // Tolerances (metres) about 1.5 times what the fit achieves, so a regression shows. mien's
    // head is a smoother, flatter face than ICT's scan; where the shapes say little the error is
    // larger: the brows are only colour on mien's head and hair on ICT's, and Multi-PIE 31/35
    // mark the nostrils' outer base where mien's nose wing is the ala's side, some 6 mm higher.
    struct Check {
        L landmark;
        float tolerance;
    };
    const Check checks[] = {
        {L::eye_centre_left, 0.0015f},
        {L::eye_centre_right, 0.0015f},
        {L::eye_inner_left, 0.0025f},
        {L::eye_inner_right, 0.0025f},
        {L::eye_outer_left, 0.0065f},
        {L::eye_outer_right, 0.0065f},
        {L::lid_upper_left, 0.0055f},
        {L::lid_upper_right, 0.0055f},
        {L::lid_lower_left, 0.0055f},
        {L::lid_lower_right, 0.0055f},
        {L::nose_tip, 0.0015f},
        {L::nose_wing_left, 0.012f},
        {L::nose_wing_right, 0.012f},
        {L::mouth_corner_left, 0.003f},
        {L::mouth_corner_right, 0.003f},
        {L::lip_upper, 0.0035f},
        {L::lip_lower, 0.0055f},
        {L::stomion, 0.0015f},
        {L::chin, 0.006f},
        {L::brow_inner_left, 0.007f},
        {L::brow_inner_right, 0.007f},
        {L::brow_mid_left, 0.007f},
        {L::brow_mid_right, 0.007f},
        {L::brow_outer_left, 0.012f},
        {L::brow_outer_right, 0.012f},
    };
    double sum = 0.0;
    for (const Check& c : checks) {
        const float error = glm::length((*fit.landmarks)[c.landmark] - truth[c.landmark]);
        sum += static_cast<double>(error * error);
        std::printf("  %-20s %5.1f mm\n", std::string(landmark_name(c.landmark)).c_str(),
                    error * 1000.0f);
        EXPECT_LT(error, c.tolerance) << landmark_name(c.landmark);
    }
    std::printf("  rms %.1f mm over %zu landmarks; surface rms %.2f mm, %.0f %% matched\n",
                1000.0 * std::sqrt(sum / static_cast<double>(std::size(checks))), std::size(checks),
                fit.report.rms_distance * 1000.0f, fit.report.inlier_share * 100.0f);
    // The face frame the rig is written in: within a few per cent of the one from ICT's own
    // landmarks.
    const FaceFrame found = face_frame(*fit.landmarks), own = face_frame(truth);
    std::printf("  frame: scale %.2f mm off, up %.2f degrees off\n",
                1000.0f * std::fabs(found.scale - own.scale),
                glm::degrees(std::acos(std::min(1.0f, glm::dot(found.axes[1], own.axes[1])))));
    EXPECT_NEAR(found.scale, own.scale, 0.002f);
    EXPECT_GT(glm::dot(found.axes[1], own.axes[1]), std::cos(glm::radians(3.0f)));
}

TEST(LandmarkFit, ASmileCarriedToTheIctHeadLiftsItsMouthCornersOutward) {
    if (!ict_case())
        GTEST_SKIP() << "../shared/faces/ict-facekit is absent";
    const LandmarkFit& fit = ict_fit();
    ASSERT_TRUE(fit.ok());
    const FaceRig rig =
        FaceRig::build(ict_case()->imported, *fit.landmarks, default_rig_data().data);
    AuFrame frame;
    frame.set(12, Side::both, 1.0f);
    Pose pose = make_pose(rig);
    deform_positions(rig, frame, pose);
    const auto& rest = rig.rest_positions[static_cast<std::size_t>(rig.skin_part)];
    const auto& moved = pose.positions[static_cast<std::size_t>(rig.skin_part)];
    for (const L corner : {L::mouth_corner_left, L::mouth_corner_right}) {
        const glm::vec3 at = ict_case()->truth.landmarks[corner];
        std::size_t best = 0;
        for (std::size_t i = 0; i < rest.size(); ++i) {
            if (glm::length(rest[i] - at) < glm::length(rest[best] - at))
                best = i;
        }
        const glm::vec3 d = moved[best] - rest[best];
        const float outward = corner == L::mouth_corner_left ? d.x : -d.x;
        EXPECT_GT(d.y, 0.003f) << landmark_name(corner);
        EXPECT_GT(outward, 0.001f) << landmark_name(corner);
    }
}

// ---------------------------------------------------------------------------------------------
// The sidecar file beside the model, with the fit for what it leaves out (landmark_file_test.cpp
// tests the file alone)

TEST(LandmarkFile, BesideTheModelItOverridesTheFit) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mien_landmarks";
    std::filesystem::create_directories(dir);
    const std::string model_path = (dir / "head.obj").string();
    const Similarity truth = known_similarity();
    const FaceModel model = moved_default_head(truth, false);

    // No sidecar: the fit alone.
    std::filesystem::remove(dir / "head.landmarks");
    FaceLandmarkSource found = landmarks_for_face(model, model_path, 1.0f);
    ASSERT_TRUE(found.landmarks.has_value()) << format_diagnostics(found.diagnostics);
    EXPECT_TRUE(found.fit.has_value());
    EXPECT_EQ(found.from_sidecar, 0u);

    // One landmark given (in centimetres): it wins, the fit gives the rest.
    {
        std::ofstream out(dir / "head.landmarks");
        out << "mien-landmarks 1\nnose_tip 1 2 3\n";
    }
    found = landmarks_for_face(model, model_path, 0.01f);
    ASSERT_TRUE(found.landmarks.has_value()) << format_diagnostics(found.diagnostics);
    EXPECT_EQ(found.from_sidecar, 1u);
    EXPECT_EQ(found.sidecar_path, (dir / "head.landmarks").string());
    EXPECT_LT(glm::length((*found.landmarks)[L::nose_tip] - glm::vec3(0.01f, 0.02f, 0.03f)), 1e-6f);
    EXPECT_LT(
        glm::length((*found.landmarks)[L::chin] - truth.apply(default_head().landmarks[L::chin])),
        0.001f);

    // All of them: no fit.
    {
        std::ofstream out(dir / "all.landmarks");
        write_landmark_file(out, default_head().landmarks, 1.0f, "");
    }
    found = landmarks_for_face(model, model_path, 1.0f, (dir / "all.landmarks").string());
    ASSERT_TRUE(found.landmarks.has_value());
    EXPECT_FALSE(found.fit.has_value());
    EXPECT_EQ(found.from_sidecar, kLandmarkCount);

    // A broken one is never half-used.
    {
        std::ofstream out(dir / "head.landmarks");
        out << "mien-landmarks 1\nnose_tip 1 2\n";
    }
    found = landmarks_for_face(model, model_path, 1.0f);
    EXPECT_TRUE(found.sidecar_failed);
    EXPECT_FALSE(found.landmarks.has_value());
    found = landmarks_for_face(model, model_path, 1.0f, (dir / "missing.landmarks").string());
    EXPECT_TRUE(found.sidecar_failed);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mien

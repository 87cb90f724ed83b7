#include "face/import_tidy.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

TEST(ImportTidy, GuessesPartKindsFromNames) {
    EXPECT_EQ(guess_part_kind("M_ScleraLeft M_ScleraLeft defaultobject"), PartKind::eye_left);
    EXPECT_EQ(guess_part_kind("M_IrisRight"), PartKind::eye_left);  // the side comes from x
    EXPECT_EQ(guess_part_kind("helper-l-eye"), PartKind::eye_left);
    EXPECT_EQ(guess_part_kind("Eyeball_R"), PartKind::eye_left);
    EXPECT_EQ(guess_part_kind("helper-upper-teeth"), PartKind::teeth_upper);
    EXPECT_EQ(guess_part_kind("helper-lower-teeth"), PartKind::teeth_lower);
    EXPECT_EQ(guess_part_kind("TeethBottom"), PartKind::teeth_lower);
    EXPECT_EQ(guess_part_kind("M_GumsTongue"), PartKind::tongue);
    EXPECT_EQ(guess_part_kind("mouth_cavity"), PartKind::mouth_cavity);
    EXPECT_EQ(guess_part_kind("MouthInterior"), PartKind::mouth_cavity);
    EXPECT_EQ(guess_part_kind("M_Face"), PartKind::skin);
    EXPECT_EQ(guess_part_kind("M_BackHead"), PartKind::skin);
    EXPECT_EQ(guess_part_kind("body"), PartKind::skin);
    EXPECT_EQ(guess_part_kind("Bip01 Head"), PartKind::skin);
    EXPECT_EQ(guess_part_kind("upper_eyelid"), PartKind::skin);
    EXPECT_EQ(guess_part_kind("M_EyeLashes"), std::nullopt);
    EXPECT_EQ(guess_part_kind("eyebrow_left"), std::nullopt);
    EXPECT_EQ(guess_part_kind("Quader01 02 - Default"), std::nullopt);
    EXPECT_EQ(guess_part_kind("defaultobject DefaultMaterial"), std::nullopt);
}

TEST(ImportTidy, RecognisesHelperParts) {
    EXPECT_TRUE(is_helper_part("helper-tights"));
    EXPECT_TRUE(is_helper_part("helper-hair"));
    EXPECT_TRUE(is_helper_part("joint-l-eye"));
    EXPECT_TRUE(is_helper_part("M_EyeOcclusion"));
    EXPECT_TRUE(is_helper_part("M_EyeBlend"));
    EXPECT_TRUE(is_helper_part("M_LacrimalFluid"));
    EXPECT_TRUE(is_helper_part("M_EyeLashes"));
    EXPECT_TRUE(is_helper_part("cornea_L"));
    EXPECT_FALSE(is_helper_part("helper-l-eye"));
    EXPECT_FALSE(is_helper_part("helper-tongue"));
    EXPECT_FALSE(is_helper_part("M_Face"));
    EXPECT_FALSE(is_helper_part("body"));
}

}  // namespace
}  // namespace mien

find_package(glm REQUIRED)
find_package(assimp REQUIRED)

# The default rig's text is compiled in, so mien needs no asset folder at run time.
set(MIEN_DEFAULT_RIG ${MIEN_SOURCE_ROOT}/assets/rig/default_rig.txt)
file(READ ${MIEN_DEFAULT_RIG} MIEN_DEFAULT_RIG_TEXT)
configure_file(default_rig_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_rig_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MIEN_DEFAULT_RIG})
# So are the wrinkles the AUs make.
set(MIEN_DEFAULT_WRINKLES ${MIEN_SOURCE_ROOT}/assets/face/wrinkles.txt)
file(READ ${MIEN_DEFAULT_WRINKLES} MIEN_DEFAULT_WRINKLE_TEXT)
configure_file(default_wrinkle_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_wrinkle_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MIEN_DEFAULT_WRINKLES})
# And the AU → shape mapping presets (assets/mappings/), for faces with their own shapes.
file(READ ${MIEN_SOURCE_ROOT}/assets/mappings/arkit.txt MIEN_MAPPING_ARKIT_TEXT)
file(READ ${MIEN_SOURCE_ROOT}/assets/mappings/makehuman.txt MIEN_MAPPING_MAKEHUMAN_TEXT)
configure_file(mapping_presets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/mapping_presets_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${MIEN_SOURCE_ROOT}/assets/mappings/arkit.txt ${MIEN_SOURCE_ROOT}/assets/mappings/makehuman.txt)

add_library(mien_face STATIC
  au_field.cpp
  data_file.cpp
  default_head.cpp
  displacement_target.cpp
  face_model.cpp
  face_rig_build.cpp
  face_rig_deform.cpp
  gltf_shapes.cpp
  head_sculpt.cpp
  landmarks.cpp
  landmark_file.cpp
  landmark_fit.cpp
  isolated_import.cpp
  mapping_presets.cpp
  marker_file.cpp
  own_shapes.cpp
  model_import.cpp
  import_tidy.cpp
  painted_brows.cpp
  point_grid.cpp
  rig_data.cpp
  rig_document.cpp
  rig_fit.cpp
  rig_fit_report.cpp
  rig_lint.cpp
  rig_writer.cpp
  sculpted_shapes.cpp
  shape_mapping.cpp
  wrinkles.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_rig_text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_wrinkle_text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/mapping_presets_text.cpp
)
target_include_directories(mien_face PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_face PUBLIC mien_facs mien_source glm::glm PRIVATE mien_warnings)
# A glTF face's own morph targets (gltf_shapes.cpp): tinygltf stays inside that file, as it
# stays inside src/export's GLB writer. Linked before Assimp on purpose: Assimp brings
# libdraco, which exports a copy of tinygltf's symbols from another tinygltf version, and the
# dynamic linker binds every tinygltf call to the first library that has it; through draco's,
# TinyGLTF's members are at other offsets and loading a GLB corrupts the stack
# (tests/cli/face_verb_test.cpp reads a GLB through the mien program itself).
find_package(TinyGLTF REQUIRED)
target_link_libraries(mien_face PRIVATE TinyGLTF::TinyGLTF)
# Model import (--face FILE): Assimp stays inside model_import.cpp.
target_link_libraries(mien_face PRIVATE assimp::assimp)
# The landmark fit (landmark_fit.cpp) and the rig fit (rig_fit.cpp) solve with Ceres; nothing
# else in mien sees it.
find_package(Ceres REQUIRED)
target_link_libraries(mien_face PRIVATE Ceres::ceres)

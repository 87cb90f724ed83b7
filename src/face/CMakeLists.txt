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
  gaze.cpp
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
  term_direction.cpp
  wrinkles.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_rig_text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_wrinkle_text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/mapping_presets_text.cpp
)
target_include_directories(mien_face PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_face PUBLIC mien_facs mien_source glm::glm PRIVATE mien_warnings)
# tinygltf (a glTF face's own morph targets in gltf_shapes.cpp, src/export's GLB writer, the
# tests' composed GLBs): its implementation compiled into mien_face with hidden visibility
# (tinygltf_implementation.cpp says why: libdraco, which Assimp pulls in, exports another
# tinygltf's symbols). Whoever uses tinygltf links `mien_tinygltf`, never TinyGLTF::TinyGLTF.
# Without nlohmann's JSON header (Debian: nlohmann-json3-dev) mien falls back to Debian's shared
# libtinygltf, linked before Assimp, so that the dynamic linker finds it before libdraco: the link
# order alone then keeps draco's copy away (tests/export/tinygltf_binding.sh checks either way).
find_package(nlohmann_json 3 QUIET)
find_library(MIEN_STB_LIBRARY stb)
find_path(MIEN_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb)
add_library(mien_tinygltf INTERFACE)
if(nlohmann_json_FOUND AND MIEN_STB_LIBRARY AND MIEN_STB_INCLUDE_DIR)
  set(MIEN_TINYGLTF_HIDDEN ON CACHE INTERNAL "tinygltf compiled into mien with hidden visibility")
  target_sources(mien_face PRIVATE tinygltf_implementation.cpp)
  set_source_files_properties(tinygltf_implementation.cpp PROPERTIES
    COMPILE_OPTIONS "-fvisibility=hidden;-fvisibility-inlines-hidden;-w"
    INCLUDE_DIRECTORIES "${MIEN_STB_INCLUDE_DIR}")
  target_link_libraries(mien_face PRIVATE nlohmann_json::nlohmann_json ${MIEN_STB_LIBRARY})
  # The implementation is in mien_face's archive, which the linker searches before Assimp and
  # libdraco (mien_face's own dependencies, always after it on the link line).
  target_link_libraries(mien_tinygltf INTERFACE mien_face)
  # What the files that use tinygltf instantiate from its header (a function's static, a map of
  # tinygltf::Value) is not hidden by the flags above: the program exports none of it either, so
  # libdraco binds none of it to mien's copy.
  target_link_options(mien_face INTERFACE "LINKER:--exclude-libs,libmien_face.a:libmien_export.a")
else()
  set(MIEN_TINYGLTF_HIDDEN OFF CACHE INTERNAL "tinygltf compiled into mien with hidden visibility")
  message(WARNING "nlohmann's JSON header or stb not found (Debian: nlohmann-json3-dev, libstb-dev): "
                  "mien uses Debian's shared libtinygltf, kept from libdraco's copy by link order only")
  find_package(TinyGLTF REQUIRED)
  target_link_libraries(mien_face PRIVATE TinyGLTF::TinyGLTF)
  target_link_libraries(mien_tinygltf INTERFACE TinyGLTF::TinyGLTF)
endif()
# Model import (--face FILE): Assimp stays inside model_import.cpp.
target_link_libraries(mien_face PRIVATE assimp::assimp)
# The landmark fit (landmark_fit.cpp) and the rig fit (rig_fit.cpp) solve with Ceres; nothing
# else in mien sees it.
find_package(Ceres REQUIRED)
target_link_libraries(mien_face PRIVATE Ceres::ceres)

# Exports of a performance on a face to files other programs read: glTF 2.0 binaries (GLB) with
# the head, its AU rig as morph targets and the performance as their weights. Headless: it needs
# the face and the sampled frames, never GL. tinygltf stays inside glb_file.cpp.
add_library(mien_export STATIC
  au_morph_targets.cpp
  glb_file.cpp
  own_shape_targets.cpp
  weight_track.cpp
)
target_include_directories(mien_export PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_export PUBLIC mien_face mien_facs PRIVATE mien_warnings)
target_link_libraries(mien_export PRIVATE mien_tinygltf)  # src/face/CMakeLists.txt says why

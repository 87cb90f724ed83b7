# Rendering tests run without a display (offscreen EGL). They exist only when the renderer is
# built (MIEN_BUILD_RENDERER=ON).
if(NOT TARGET mien_render)
  return()
endif()

mien_add_tests(mien_render_tests
  SOURCES camera_test.cpp default_head_reference_test.cpp image_test.cpp
          real_face_render_test.cpp reference_image_test.cpp reference_images.cpp
          skin_shadow_test.cpp wrinkle_render_test.cpp ../face/ict_head.cpp
          render_quality_test.cpp test_scene.cpp video_encoder_test.cpp yuv420_test.cpp
          frame_sequence_test.cpp
  LIBS mien_render)
# Pictures of failed comparisons (actual and diff) go here.
target_compile_definitions(mien_render_tests PRIVATE
  MIEN_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/failed")

# `mien pose`, in-process.
mien_add_tests(mien_pose_verb_tests SOURCES pose_verb_test.cpp LIBS mien_cli mien_render)
# ICT driven by its own shapes (a GLB composed at test time with tinygltf), `mien pose` in-process.
mien_add_tests(mien_own_shapes_render_tests
  SOURCES own_shapes_render_test.cpp ../face/gltf_face.cpp
  LIBS mien_cli mien_render mien_tinygltf)

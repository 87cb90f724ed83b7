mien_add_tests(mien_face_tests
  SOURCES default_head_test.cpp rig_data_test.cpp rig_lint_test.cpp face_rig_test.cpp wrinkles_test.cpp ict_head.cpp lip_gap.cpp skin_cover.cpp
          painted_brows_test.cpp gaze_test.cpp
  LIBS mien_face)
mien_add_tests(mien_model_import_tests SOURCES model_import_test.cpp import_tidy_test.cpp hostile_models_test.cpp
  LIBS mien_face)
mien_add_tests(mien_landmark_fit_tests
  SOURCES landmark_fit_test.cpp landmark_file_test.cpp ict_head.cpp
  LIBS mien_face)
mien_add_tests(mien_rig_fit_tests
  SOURCES rig_fit_test.cpp ict_head.cpp
  LIBS mien_face)
mien_add_tests(mien_rig_editing_tests
  SOURCES rig_document_test.cpp au_field_test.cpp term_direction_test.cpp
  LIBS mien_face)
mien_add_tests(mien_own_shapes_tests
  SOURCES own_shapes_test.cpp gltf_shapes_test.cpp gltf_face.cpp
  LIBS mien_face mien_tinygltf)

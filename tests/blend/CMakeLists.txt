mien_add_tests(mien_blend_tests
  SOURCES arkit_shapes_test.cpp au_blender_test.cpp au_capture_test.cpp au_mixer_test.cpp blend_rules_test.cpp openface_csv_test.cpp
          live_link_csv_test.cpp arkit_json_take_test.cpp tracks_svg_test.cpp
  LIBS mien_blend mien_perform)

mien_add_tests(mien_blend_tests
  SOURCES au_blender_test.cpp au_mixer_test.cpp blend_rules_test.cpp openface_csv_test.cpp
          performance_properties_test.cpp tracks_svg_test.cpp
          recorded_speech_test.cpp speech_determinism_test.cpp speech_rate_test.cpp
  LIBS mien_blend)
# The determinism tests compare with runs of the mien program.
add_dependencies(mien_blend_tests mien)

# Speech through the blend rules onto the face: the lip-sync channel end to end.
mien_add_tests(mien_speech_channel_tests
  SOURCES speech_channel_test.cpp
  LIBS mien_blend mien_face)

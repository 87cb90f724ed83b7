mien_add_tests(mien_perform_tests
  SOURCES arkit_capture_test.cpp arkit_mapping_test.cpp bml_source_test.cpp
          bounded_least_squares_test.cpp capture_source_test.cpp perform_cache_test.cpp
          performance_properties_test.cpp recorded_speech_test.cpp source_check_test.cpp
          speech_determinism_test.cpp speech_rate_test.cpp
  LIBS mien_perform)
# The determinism tests compare with runs of the mien program.
add_dependencies(mien_perform_tests mien)

# Speech through the blend rules onto the face: the lip-sync channel end to end.
mien_add_tests(mien_speech_channel_tests
  SOURCES speech_channel_test.cpp
  LIBS mien_perform mien_face)

mien_add_tests(mien_timing_tests
  SOURCES number_words_test.cpp rate_model_test.cpp recorded_speech_test.cpp speech_text_test.cpp speech_timing_test.cpp syllables_test.cpp timeline_test.cpp
  LIBS mien_timing)

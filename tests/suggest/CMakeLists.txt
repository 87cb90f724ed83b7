mien_add_tests(mien_suggest_tests
  SOURCES suggest_emblems_test.cpp suggestion_rules_test.cpp emotive_words_test.cpp
          strip_emblems_test.cpp suggestion_score_test.cpp
  LIBS mien_suggest)

mien_add_tests(mien_script_tests
  SOURCES
    check_script_test.cpp
    check_verb_test.cpp
    directive_paths_test.cpp
    docs_test.cpp
    golden_test.cpp
    grammar_test.cpp
    parse_script_test.cpp
    robustness_test.cpp
    test_lexicon.cpp
  LIBS mien_script mien_cli)

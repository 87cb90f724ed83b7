mien_add_tests(mien_suggest_tests
  SOURCES suggest_emblems_test.cpp suggestion_rules_test.cpp emotive_words_test.cpp
          strip_emblems_test.cpp suggestion_score_test.cpp
  LIBS mien_suggest)

# The evaluation of docs/suggest.md ("How good are they"): prints precision and recall against
# the emblems of scripts/. Run by ctest only so that it keeps working; its figures are not tested.
add_executable(mien_suggest_evaluation evaluate_suggestions.cpp)
target_link_libraries(mien_suggest_evaluation PRIVATE mien_suggest mien_warnings)
target_compile_definitions(mien_suggest_evaluation PRIVATE MIEN_SOURCE_DIR="${MIEN_SOURCE_ROOT}")
add_test(NAME suggest_evaluation COMMAND mien_suggest_evaluation)
set_tests_properties(suggest_evaluation PROPERTIES PASS_REGULAR_EXPRESSION "^matching: .*\nall ")

# The seed's Facial Expressions Generator: emblems proposed from a script's words, the
# dictionary and rules that are data (lexicon/rules/suggest.rules, emotive.words), never over
# what is written and never more than the blend rules let a region hold (docs/suggest.md).
add_library(mien_suggest STATIC
  apply_suggestions.cpp
  emotive_words.cpp
  strip_emblems.cpp
  suggest_emblems.cpp
  suggestion_files.cpp
  suggestion_rules.cpp
  suggestion_score.cpp
  word_key.cpp
)
target_include_directories(mien_suggest PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_suggest PUBLIC mien_blend mien_script mien_lexicon mien_source
                      PRIVATE mien_warnings)

# The seed's Facial Expressions Generator: emblems proposed from a script's words, the
# dictionary and rules that are data (lexicon/rules/suggest.rules, emotive.words), never over
# what is written and never more than the blend rules let a region hold (docs/suggest.md).
mien_add_part(suggest SOURCES
  apply_suggestions.cpp
  emotive_words.cpp
  strip_emblems.cpp
  suggest_emblems.cpp
  suggestion_files.cpp
  suggestion_rules.cpp
  suggestion_score.cpp
  word_key.cpp
  DEPENDS mien_blend mien_script mien_lexicon mien_source)

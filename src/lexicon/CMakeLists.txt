mien_add_part(lexicon SOURCES
  entry_document.cpp
  entry_reader.cpp
  entry_search.cpp
  entry_writer.cpp
  lexicon.cpp
  lexicon_directory.cpp
  lexicon_page.cpp
  name_key.cpp
  DEPENDS mien_facs mien_source)
# The last place default_lexicon_directory() looks: the dictionary of the source tree it was
# built from, so that a build that is never installed still finds its entries.
target_compile_definitions(mien_lexicon PRIVATE
  MIEN_LEXICON_SOURCE_DIR="${MIEN_SOURCE_ROOT}/lexicon")

add_library(mien_lexicon STATIC
  entry_document.cpp
  entry_reader.cpp
  entry_search.cpp
  entry_search.cpp
  entry_writer.cpp
  lexicon.cpp
  lexicon_directory.cpp
  lexicon_page.cpp
  name_key.cpp
)
target_include_directories(mien_lexicon PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_lexicon PUBLIC mien_facs mien_source PRIVATE mien_warnings)
# The last place default_lexicon_directory() looks: the dictionary of the source tree it was
# built from, so that a build that is never installed still finds its entries.
target_compile_definitions(mien_lexicon PRIVATE
  MIEN_LEXICON_SOURCE_DIR="${MIEN_SOURCE_ROOT}/lexicon")

mien_add_tests(mien_lexicon_tests
  SOURCES
    bad_entries_test.cpp
    entry_reader_test.cpp
    entry_writer_test.cpp
    lexicon_directory_test.cpp
    lexicon_page_test.cpp
    lexicon_test.cpp
    round_trip_test.cpp
  LIBS mien_lexicon)

# The `mien lexicon` verb, run in-process.
mien_add_tests(mien_lexicon_verb_tests
  SOURCES verb_lexicon_test.cpp
  LIBS mien_cli mien_lexicon)

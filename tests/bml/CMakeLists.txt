mien_add_tests(mien_bml_tests
  SOURCES
    read_xml_test.cpp
    realise_bml_test.cpp
  LIBS mien_bml mien_schedule)

# The verbs that read BML (check, convert, tracks), run in-process.
mien_add_tests(mien_bml_verb_tests
  SOURCES
    bml_verbs_test.cpp
  LIBS mien_cli)

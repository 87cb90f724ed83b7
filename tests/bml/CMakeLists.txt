mien_add_tests(mien_bml_tests
  SOURCES
    read_xml_test.cpp
    realise_bml_test.cpp
  LIBS mien_bml mien_schedule)

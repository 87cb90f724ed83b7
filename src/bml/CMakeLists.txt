find_package(pegtl REQUIRED)

# BML in: an XML reader (grammar/xml_grammar.hpp, PEGTL, private to read_xml.cpp) and the
# realiser that turns a BML document into a mien script (docs/bml.md).
add_library(mien_bml STATIC
  read_xml.cpp
  realise_bml.cpp
)
target_include_directories(mien_bml PUBLIC ${MIEN_SOURCE_ROOT}/src
                                    PRIVATE ${MIEN_SOURCE_ROOT})
target_link_libraries(mien_bml PUBLIC mien_script mien_lexicon mien_facs mien_source
                               PRIVATE taocpp::pegtl mien_warnings)

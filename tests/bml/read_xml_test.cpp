#include <gtest/gtest.h>

#include <string>

#include "bml/xml_document.h"
#include "source/limits.h"

namespace mien {
namespace {

XmlRead read(const std::string& text) {
    return read_xml(make_source("test.xml", text));
}

TEST(ReadXml, GrammarHasNoLoopsThatConsumeNothing) {
    EXPECT_EQ(analyze_xml_grammar(), 0u);
}

TEST(ReadXml, ReadsElementsAttributesNamespacesAndText) {
    const std::string text =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<!DOCTYPE bml [ <!ELEMENT bml ANY> ]>\n"
        "<!-- a comment -->\n"
        "<bml id=\"bml1\" xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\"\n"
        "     xmlns:ext='http://www.bml-initiative.org/bml/coreextensions-1.0'>\n"
        "  <speech id=\"s1\"><text>Fish &amp; chips<sync id=\"a\"/><![CDATA[ <raw> ]]>&#233;&#xE9;"
        "</text></speech>\n"
        "  <ext:faceFacs au=\"1\" amount=\"0.8&#10;\"/>\n"
        "</bml>\n";
    const XmlRead r = read(text);
    ASSERT_TRUE(r.document) << (r.diagnostics.empty() ? "" : r.diagnostics[0].message);
    const XmlDocument& d = *r.document;
    const XmlElement& root = d.root();
    EXPECT_EQ(root.name, "bml");
    EXPECT_EQ(root.namespace_uri, "http://www.bml-initiative.org/bml/bml-1.0");
    EXPECT_EQ(d.file->line_column(root.span.begin), (LineColumn{4, 1}));
    ASSERT_NE(root.attribute("id"), nullptr);
    EXPECT_EQ(root.attribute("id")->value, "bml1");
    EXPECT_EQ(d.file->line_column(root.attribute("id")->span.begin), (LineColumn{4, 6}));

    const auto children = d.child_elements(root);
    ASSERT_EQ(children.size(), 2u);
    const XmlElement& facs = *children[1];
    EXPECT_EQ(facs.local(), "faceFacs");
    EXPECT_EQ(facs.prefix(), "ext");
    EXPECT_EQ(facs.namespace_uri, "http://www.bml-initiative.org/bml/coreextensions-1.0");
    EXPECT_EQ(d.file->line_column(facs.span.begin), (LineColumn{7, 3}));
    EXPECT_EQ(d.file->line_column(facs.attribute("amount")->span.begin), (LineColumn{7, 24}));
    EXPECT_EQ(facs.attribute("amount")->value, "0.8\n");  // a reference keeps its line feed

    const XmlElement& speech = *children[0];
    const XmlElement& inner = *d.child_elements(speech)[0];
    EXPECT_EQ(inner.local(), "text");
    ASSERT_EQ(inner.children.size(), 3u);
    EXPECT_EQ(inner.children[0].text, "Fish & chips");
    EXPECT_EQ(inner.children[1].kind, XmlNodeKind::element);
    EXPECT_EQ(inner.children[2].text, " <raw> \xC3\xA9\xC3\xA9");
    EXPECT_EQ(d.all_text(speech), "Fish & chips <raw> \xC3\xA9\xC3\xA9");
}

struct Malformed {
    const char* text;
    LineColumn at;
    const char* message;  // a part of the message
};

class ReadXmlMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(ReadXmlMalformed, IsOneLocatedError) {
    const Malformed& m = GetParam();
    const XmlRead r = read(m.text);
    EXPECT_FALSE(r.document);
    ASSERT_EQ(r.diagnostics.size(), 1u) << m.text;
    const Diagnostic& d = r.diagnostics[0];
    EXPECT_EQ(d.severity, Severity::error);
    EXPECT_EQ(d.start(), m.at) << m.text << ": " << d.message;
    EXPECT_NE(d.message.find(m.message), std::string::npos) << d.message;
    // Formatted as `mien check` prints it: file:line:col and a caret.
    const std::string formatted = format_diagnostic(d);
    EXPECT_NE(
        formatted.find("test.xml:" + std::to_string(m.at.line) + ":" + std::to_string(m.at.column)),
        std::string::npos)
        << formatted;
    EXPECT_NE(formatted.find('^'), std::string::npos) << formatted;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ReadXmlMalformed,
    ::testing::Values(
        Malformed{"<bml>\n  <speech>\n</bml>", {3, 1}, "</bml> does not match <speech>"},
        Malformed{"<bml>\n  <head lexeme=\"NOD\"", {2, 21}, "start tag of <head>"},
        Malformed{"<bml><head lexeme=NOD/></bml>", {1, 19}, "expected a quoted value"},
        Malformed{"<bml><head lexeme></bml>", {1, 18}, "expected '='"},
        Malformed{"<bml a=\"1\" a=\"2\"/>", {1, 12}, "given twice"},
        Malformed{"<bml>\n<speech>fish &chips</speech></bml>", {2, 20}, "expected ';'"},
        Malformed{"<bml>&nbsp;</bml>", {1, 6}, "unknown entity '&nbsp;'"},
        Malformed{"<bml>&#0;</bml>", {1, 6}, "does not name a character"},
        Malformed{"<bml><!-- a -- b --></bml>", {1, 13}, "comment not closed"},
        Malformed{"<bml><![CDATA[ x </bml>", {1, 24}, "CDATA section not closed"},
        Malformed{"<bml>\n<speech>\n", {3, 1}, "ends before <speech> is closed"},
        Malformed{"<bml/>\n<bml/>", {2, 1}, "a second root element"},
        Malformed{"<bml/> trailing", {1, 7}, "text after the root element"},
        Malformed{"hello <bml/>", {1, 1}, "expected the root element"},
        Malformed{"<bml>\x01</bml>", {1, 6}, "control character U+0001"},
        Malformed{"<bml>\xFF</bml>", {1, 6}, "byte 0xFF"},
        Malformed{"<bml>a < b</bml>", {1, 8}, "'<' starts no element"},
        Malformed{"<bml></ >", {1, 8}, "expected an element name"},
        Malformed{"</bml>", {1, 1}, "expected the root element"},
        Malformed{"<bml x=\"a<b\"/>", {1, 10}, "attribute value not closed"}));

TEST(ReadXml, NestingDeeperThanTheLimitIsAnErrorNotACrash) {
    std::string text;
    for (std::size_t i = 0; i <= kXmlNestingDepth; ++i)
        text += "<a>";
    const XmlRead r = read(text);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_NE(r.diagnostics[0].message.find("nested deeper than"), std::string::npos);
    EXPECT_EQ(r.diagnostics[0].start().column, static_cast<int>(3 * kXmlNestingDepth + 1));

    // Exactly at the limit it reads (and a million unclosed elements cost no stack).
    std::string deep;
    for (std::size_t i = 0; i < kXmlNestingDepth; ++i)
        deep += "<a>";
    for (std::size_t i = 0; i < kXmlNestingDepth; ++i)
        deep += "</a>";
    EXPECT_TRUE(read(deep).document);
}

TEST(ReadXml, EveryPrefixOfADocumentIsReadOrRefusedWithoutThrowing) {
    const std::string text =
        "<?xml version=\"1.0\"?><bml xmlns:a=\"u\"><speech id='s'><text>a &lt; b <sync id=\"x\"/>"
        "<![CDATA[c]]></text></speech><!-- c --><a:b c=\"&#x41;\"/></bml>";
    for (std::size_t n = 0; n < text.size(); ++n) {
        const XmlRead r = read(text.substr(0, n));
        EXPECT_FALSE(r.document) << n;
        EXPECT_EQ(r.diagnostics.size(), 1u) << n;
    }
    EXPECT_TRUE(read(text).document);
}

}  // namespace
}  // namespace mien

#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "source/diagnostic.h"
#include "source/source_file.h"
#include "source/span.h"

namespace mien {

// A plain tree of one XML file, as read_xml makes it: elements with their attributes and the text
// between them, each with its Span in the file (so a realiser reports at the element, the
// attribute, the word). References are decoded, CDATA is text, comments, processing instructions
// and the document type are left out.

struct XmlAttribute {
    std::string name;   // as written: "bmla:appendAfter"
    std::string value;  // decoded: "&lt;" is "<"; tabs and line breaks are spaces (XML's
                        // attribute-value normalisation)
    Span span;          // the whole `name="value"`
    Span name_span;
    Span value_span;  // inside the quotes

    std::string_view local() const;   // "appendAfter"
    std::string_view prefix() const;  // "bmla", empty without one
};

enum class XmlNodeKind : unsigned char { element, text };

// One child of an element, in document order.
struct XmlNode {
    XmlNodeKind kind = XmlNodeKind::text;
    std::size_t element = 0;  // element: index into XmlDocument::elements
    std::string text;         // text: decoded character data (adjacent runs, CDATA and
                              // references joined)
    Span span;                // text: from its first byte to its last
};

struct XmlElement {
    std::string name;           // as written: "ext:faceFacs"
    std::string namespace_uri;  // the URI its prefix (or the default xmlns) is bound to in scope;
                                // empty when none is declared
    Span span;                  // the start tag, from "<" to ">" or "/>"
    Span name_span;
    std::vector<XmlAttribute> attributes;
    std::vector<XmlNode> children;
    std::optional<std::size_t> parent;  // index into XmlDocument::elements; none for the root
    std::size_t depth = 0;              // 0 for the root

    std::string_view local() const;   // "faceFacs"
    std::string_view prefix() const;  // "ext", empty without one
    // The attribute whose local name is `local` (any prefix), or null.
    const XmlAttribute* attribute(std::string_view local_name) const;
};

struct XmlDocument {
    SourceFilePtr file;
    std::vector<XmlElement> elements;  // in document order; elements[0] is the root

    const XmlElement& root() const { return elements.front(); }
    // The elements that are children of `element`, in order.
    std::vector<const XmlElement*> child_elements(const XmlElement& element) const;
    // Every text of `element` and its descendants, joined, in order.
    std::string all_text(const XmlElement& element) const;
};

struct XmlRead {
    std::optional<XmlDocument> document;  // absent when the file is not well-formed
    std::vector<Diagnostic> diagnostics;  // the first well-formedness error, located
};

// Reads `file` as XML 1.0 (UTF-8, as BML files are). Never throws and always terminates: the
// parser does not recurse with the nesting, which is limited to kXmlNestingDepth; the first error
// is a located Diagnostic ("file:line:col: error: '</speech>' closes nothing: '<text>' is open"),
// with a hint and where the open element began.
XmlRead read_xml(const SourceFilePtr& file);

// The number of problems PEGTL's analysis finds in the XML grammar; 0 for a sound grammar.
std::size_t analyze_xml_grammar(bool verbose = false);

}  // namespace mien

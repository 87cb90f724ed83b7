#include <charconv>
#include <cstdio>
#include <exception>
#include <string>

#include "bml/xml_document.h"
#include "source/limits.h"

// The only translation unit that sees the XML grammar.
#include "grammar/xml_grammar.hpp"
#include "tao/pegtl/contrib/analyze.hpp"

namespace mien {
namespace {

namespace pegtl = tao::pegtl;
namespace g = xml_grammar;

// Thrown once the diagnostic of the first well-formedness error is recorded: XML has no
// recovery (a parser that guessed would realise a different document than the author meant).
struct xml_error {};

struct ReadState {
    ReadState(const SourceFilePtr& source, XmlDocument& into, std::vector<Diagnostic>& out)
        : base(source->text().data()),
          text(source->text()),
          file(source),
          document(into),
          diagnostics(out) {}

    const char* base;
    std::string_view text;
    SourceFilePtr file;
    XmlDocument& document;
    std::vector<Diagnostic>& diagnostics;

    std::vector<std::size_t> open;  // elements whose end tag has not come yet, outermost first
    bool in_tag = false;            // between "<name" and ">": references belong to a value
    bool root_closed = false;
    XmlAttribute attribute;    // the one being read
    std::string pending_text;  // character data since the last tag
    Span pending_span{};
    bool has_pending = false;

    std::size_t offset(const char* p) const { return static_cast<std::size_t>(p - base); }

    [[noreturn]] void fail(Span span, std::string message, std::string hint = {},
                           std::vector<RelatedLocation> related = {}) {
        diagnostics.push_back(Diagnostic{Severity::error, std::move(message), file, span,
                                         std::move(hint), std::move(related)});
        throw xml_error{};
    }

    RelatedLocation opened_here(std::size_t element, const std::string& what) const {
        return {file, document.elements[element].span, what};
    }

    void add_text(std::string_view decoded, Span span) {
        if (open.empty()) {
            if (decoded.find_first_not_of(" \t\r\n") == std::string_view::npos)
                return;
            fail(span, root_closed ? "text after the root element" : "text before the root element",
                 "an XML file holds one element, <bml> here, and all of its text inside it");
        }
        if (!has_pending)
            pending_span.begin = span.begin;
        pending_span.end = span.end;
        pending_text += decoded;
        has_pending = true;
    }

    void flush_text() {
        if (!has_pending)
            return;
        XmlNode node;
        node.kind = XmlNodeKind::text;
        node.text = std::move(pending_text);
        node.span = pending_span;
        document.elements[open.back()].children.push_back(std::move(node));
        pending_text.clear();
        has_pending = false;
    }
};

std::size_t char_length(std::string_view text, std::size_t at) {
    if (at >= text.size())
        return 0;
    const unsigned char c = static_cast<unsigned char>(text[at]);
    const std::size_t n = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : 4;
    return at + n > text.size() ? 1 : n;
}

std::string describe_char(std::string_view text, std::size_t at) {
    if (at >= text.size())
        return "the end of the file";
    const unsigned char c = static_cast<unsigned char>(text[at]);
    char buffer[48];
    if (c < 0x20 || c == 0x7F) {
        std::snprintf(buffer, sizeof buffer, "control character U+%04X", c);
        return buffer;
    }
    if (c >= 0x80) {
        // The grammar accepts every well-formed sequence of an XML character, so one it stopped
        // at is a byte that is not UTF-8 or a code point XML excludes.
        std::snprintf(buffer, sizeof buffer, "byte 0x%02X (not a UTF-8 character XML allows)", c);
        return buffer;
    }
    return "'" + std::string(1, static_cast<char>(c)) + "'";
}

// ---- error messages, keyed by the rule whose commit point failed -------------------------------

struct XmlError {
    std::string message;
    std::string hint;
};

template <typename Rule>
struct xml_error_of {
    static XmlError describe(const ReadState& s, std::size_t at) {
        return {"malformed XML: unexpected " + describe_char(s.text, at), {}};
    }
};
template <>
struct xml_error_of<g::root> {
    static XmlError describe(const ReadState& s, std::size_t at) {
        return {"expected the root element, found " + describe_char(s.text, at),
                "a BML file is an element such as <bml ...>, after an optional <?xml ...?>"};
    }
};
template <>
struct xml_error_of<g::document_end> {
    static XmlError describe(const ReadState& s, std::size_t at) {
        if (at < s.text.size() && s.text[at] == '<')
            return {"'<' starts no element, end tag, comment or CDATA section",
                    "a name must follow '<' directly; write &lt; for a literal '<'"};
        return {describe_char(s.text, at) + " is not allowed in XML",
                "XML text is UTF-8 without control characters other than tab and line breaks"};
    }
};
template <>
struct xml_error_of<g::reference_body> {
    static XmlError describe(const ReadState&, std::size_t) {
        return {"expected an entity name or '#' after '&'", "write &amp; for a literal '&'"};
    }
};
template <>
struct xml_error_of<g::char_ref_body> {
    static XmlError describe(const ReadState&, std::size_t) {
        return {"expected a number after '&#'", "a character reference is &#233; or &#xE9;"};
    }
};
template <>
struct xml_error_of<g::char_ref_end> {
    static XmlError describe(const ReadState& s, std::size_t at) {
        return {"expected ';' to end the reference, found " + describe_char(s.text, at),
                "write &amp; for a literal '&'"};
    }
};
template <>
struct xml_error_of<g::comment_body> {
    static XmlError describe(const ReadState&, std::size_t) {
        return {"comment not closed with '-->'", "'--' may not appear inside an XML comment"};
    }
};
template <>
struct xml_error_of<g::pi_body> {
    static XmlError describe(const ReadState&, std::size_t) {
        return {"processing instruction not closed with '?>'", {}};
    }
};
template <>
struct xml_error_of<g::doctype_body> {
    static XmlError describe(const ReadState&, std::size_t) {
        return {"document type declaration not closed with '>'", {}};
    }
};
template <>
struct xml_error_of<g::cdata_body> {
    static XmlError describe(const ReadState&, std::size_t) {
        return {"CDATA section not closed with ']]>'", {}};
    }
};
template <>
struct xml_error_of<g::value_close_dq> {
    static XmlError describe(const ReadState& s, std::size_t at) {
        return {"attribute value not closed with '\"': found " + describe_char(s.text, at),
                "'<' cannot appear in an attribute value: write &lt;"};
    }
};
template <>
struct xml_error_of<g::value_close_sq> {
    static XmlError describe(const ReadState& s, std::size_t at) {
        return {"attribute value not closed with \"'\": found " + describe_char(s.text, at),
                "'<' cannot appear in an attribute value: write &lt;"};
    }
};
template <>
struct xml_error_of<g::attribute_equals> {
    static XmlError describe(const ReadState& s, std::size_t) {
        return {"expected '=' after the attribute name '" + s.attribute.name + "'",
                "an attribute is written name=\"value\""};
    }
};
template <>
struct xml_error_of<g::attribute_value> {
    static XmlError describe(const ReadState& s, std::size_t) {
        return {"expected a quoted value for the attribute '" + s.attribute.name + "'",
                "an attribute is written name=\"value\" or name='value'"};
    }
};
template <>
struct xml_error_of<g::tag_end> {
    static XmlError describe(const ReadState& s, std::size_t at) {
        const std::string& name = s.document.elements.back().name;
        return {"expected an attribute, '>' or '/>' in the start tag of <" + name + ">, found " +
                    describe_char(s.text, at),
                "attributes are separated by blanks and written name=\"value\""};
    }
};
template <>
struct xml_error_of<g::end_tag_name> {
    static XmlError describe(const ReadState&, std::size_t) {
        return {"expected an element name after '</'", {}};
    }
};
template <>
struct xml_error_of<g::end_tag_close> {
    static XmlError describe(const ReadState& s, std::size_t at) {
        return {"expected '>' to end the end tag, found " + describe_char(s.text, at), {}};
    }
};

template <typename Rule>
struct control : pegtl::normal<Rule> {
    template <typename ParseInput, typename State>
    [[noreturn]] static void raise(const ParseInput& in, State& state) {
        const std::size_t at = state.offset(in.current());
        XmlError e = xml_error_of<Rule>::describe(state, at);
        const std::size_t length = std::max<std::size_t>(1, char_length(state.text, at));
        state.fail({at, std::min(at + length, state.text.size())}, std::move(e.message),
                   std::move(e.hint));
    }
};

// ---- actions ---------------------------------------------------------------------------------

template <typename Rule>
struct action : pegtl::nothing<Rule> {};

template <typename Input>
Span span_of(const Input& in, const ReadState& s) {
    const std::size_t begin = s.offset(in.begin());
    return {begin, begin + in.size()};
}

void append_utf8(std::string& out, char32_t c) {
    if (c < 0x80) {
        out += static_cast<char>(c);
    } else if (c < 0x800) {
        out += static_cast<char>(0xC0 | (c >> 6));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += static_cast<char>(0xE0 | (c >> 12));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (c >> 18));
        out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    }
}

// A decoded reference goes to the attribute value being read, or to the text.
void add_decoded(ReadState& s, std::string_view decoded, Span span) {
    if (s.in_tag)
        s.attribute.value += decoded;
    else
        s.add_text(decoded, span);
}

// Attribute values: XML turns tabs and line breaks into spaces (a "\r\n" into one).
std::string normalised_value(std::string_view raw) {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const char c = raw[i];
        if (c == '\r' && i + 1 < raw.size() && raw[i + 1] == '\n')
            continue;
        out += (c == '\t' || c == '\n' || c == '\r') ? ' ' : c;
    }
    return out;
}

// Character data: a "\r\n" or a lone "\r" is a line feed, as XML reads it.
std::string normalised_text(std::string_view raw) {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] == '\r') {
            out += '\n';
            if (i + 1 < raw.size() && raw[i + 1] == '\n')
                ++i;
        } else {
            out += raw[i];
        }
    }
    return out;
}

template <>
struct action<g::element_name> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        const Span name = span_of(in, s);
        const Span tag{name.begin - 1, name.end};
        if (s.root_closed || (s.open.empty() && !s.document.elements.empty())) {
            s.fail(tag, "a second root element <" + in.string() + ">",
                   "an XML file holds one root element; put the <bml> blocks inside one wrapper",
                   {s.opened_here(0, "the root element is here")});
        }
        if (s.open.size() >= kXmlNestingDepth) {
            s.fail(tag,
                   "elements nested deeper than " + std::to_string(kXmlNestingDepth) + " levels",
                   "BML nests a few levels deep; is this a BML file?");
        }
        if (!s.open.empty())
            s.flush_text();
        XmlElement element;
        element.name = in.string();
        element.name_span = name;
        element.span = tag;
        element.depth = s.open.size();
        if (!s.open.empty()) {
            element.parent = s.open.back();
            XmlNode node;
            node.kind = XmlNodeKind::element;
            node.element = s.document.elements.size();
            node.span = tag;
            s.document.elements[s.open.back()].children.push_back(std::move(node));
        }
        s.document.elements.push_back(std::move(element));
        s.in_tag = true;
    }
};

template <>
struct action<g::attribute_name> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        s.attribute = XmlAttribute{};
        s.attribute.name = in.string();
        s.attribute.name_span = span_of(in, s);
    }
};

template <>
struct action<g::value_text_dq> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        s.attribute.value += normalised_value(in.string_view());
    }
};
template <>
struct action<g::value_text_sq> : action<g::value_text_dq> {};

template <>
struct action<g::attribute_value> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        const Span quoted = span_of(in, s);
        s.attribute.value_span = {quoted.begin + 1, quoted.end - 1};
    }
};

template <>
struct action<g::attribute> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        s.attribute.span = span_of(in, s);
        XmlElement& element = s.document.elements.back();
        for (const XmlAttribute& earlier : element.attributes) {
            if (earlier.name == s.attribute.name) {
                s.fail(s.attribute.name_span,
                       "the attribute '" + s.attribute.name + "' is given twice in <" +
                           element.name + ">",
                       "an element has each attribute once",
                       {{s.file, earlier.span, "given first here"}});
            }
        }
        element.attributes.push_back(std::move(s.attribute));
        s.attribute = XmlAttribute{};
    }
};

std::string_view prefix_of(std::string_view name) {
    const std::size_t colon = name.find(':');
    return colon == std::string_view::npos ? std::string_view{} : name.substr(0, colon);
}

// The URI `prefix` is bound to at `element` (the default namespace for an empty prefix).
std::string namespace_in_scope(const XmlDocument& document, std::size_t element,
                               std::string_view prefix) {
    const std::string declaration = prefix.empty() ? "xmlns" : "xmlns:" + std::string(prefix);
    std::optional<std::size_t> at = element;
    while (at) {
        for (const XmlAttribute& a : document.elements[*at].attributes) {
            if (a.name == declaration)
                return a.value;
        }
        at = document.elements[*at].parent;
    }
    return {};
}

template <>
struct action<g::tag_end> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        const std::size_t index = s.document.elements.size() - 1;
        XmlElement& element = s.document.elements[index];
        element.span.end = s.offset(in.end());
        element.namespace_uri = namespace_in_scope(s.document, index, prefix_of(element.name));
        s.in_tag = false;
        const bool empty = in.size() == 2;  // "/>"
        if (empty) {
            if (s.open.empty())
                s.root_closed = true;
        } else {
            s.open.push_back(index);
        }
    }
};

template <>
struct action<g::end_tag_name> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        const Span name = span_of(in, s);
        const Span tag{name.begin - 2, name.end};
        if (s.open.empty()) {
            s.fail(tag, "the end tag </" + in.string() + "> closes nothing",
                   s.document.elements.empty() ? "" : "the root element is already closed",
                   s.document.elements.empty()
                       ? std::vector<RelatedLocation>{}
                       : std::vector<RelatedLocation>{s.opened_here(0, "the root element")});
        }
        const std::size_t top = s.open.back();
        const std::string& open_name = s.document.elements[top].name;
        if (in.string_view() != open_name) {
            s.fail(tag, "the end tag </" + in.string() + "> does not match <" + open_name + ">",
                   "close <" + open_name + "> with </" + open_name + "> first",
                   {s.opened_here(top, "<" + open_name + "> is opened here")});
        }
        s.flush_text();
        s.open.pop_back();
        if (s.open.empty())
            s.root_closed = true;
    }
};

template <>
struct action<g::char_data> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        s.add_text(normalised_text(in.string_view()), span_of(in, s));
    }
};

template <>
struct action<g::cdata_text> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        if (s.open.empty())
            s.fail(span_of(in, s), "a CDATA section outside the root element");
        s.add_text(normalised_text(in.string_view()), span_of(in, s));
    }
};

template <>
struct action<g::char_ref_body> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        std::string_view digits = in.string_view();
        int base = 10;
        if (!digits.empty() && digits.front() == 'x') {
            digits.remove_prefix(1);
            base = 16;
        }
        unsigned long value = 0;
        const auto [end, error] =
            std::from_chars(digits.data(), digits.data() + digits.size(), value, base);
        const Span span{s.offset(in.begin()) - 2, s.offset(in.end()) + 1};
        const bool allowed =
            error == std::errc{} && end == digits.data() + digits.size() &&
            (value == 0x9 || value == 0xA || value == 0xD || (value >= 0x20 && value <= 0xD7FF) ||
             (value >= 0xE000 && value <= 0xFFFD) || (value >= 0x10000 && value <= 0x10FFFF));
        if (!allowed) {
            s.fail(span, "the character reference does not name a character XML allows",
                   "XML allows tab, line breaks and the code points from U+0020, except the "
                   "surrogates U+D800-U+DFFF, U+FFFE and U+FFFF");
        }
        std::string decoded;
        append_utf8(decoded, static_cast<char32_t>(value));
        add_decoded(s, decoded, span);
    }
};

template <>
struct action<g::entity_ref> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        std::string_view name = in.string_view();
        name.remove_suffix(1);  // the ';'
        const char* decoded = name == "lt"     ? "<"
                              : name == "gt"   ? ">"
                              : name == "amp"  ? "&"
                              : name == "quot" ? "\""
                              : name == "apos" ? "'"
                                               : nullptr;
        const Span span{s.offset(in.begin()) - 1, s.offset(in.end())};
        if (!decoded) {
            s.fail(span, "unknown entity '&" + std::string(name) + ";'",
                   "XML knows &lt; &gt; &amp; &quot; &apos; and character references such as "
                   "&#160; (mien reads no DTD, so no other entities are declared)");
        }
        add_decoded(s, decoded, span);
    }
};

template <>
struct action<g::document_end> {
    template <typename Input>
    static void apply(const Input& in, ReadState& s) {
        if (!s.open.empty()) {
            const std::size_t top = s.open.back();
            const std::string& name = s.document.elements[top].name;
            const std::size_t at = s.offset(in.begin());
            s.fail({at, at}, "the file ends before <" + name + "> is closed",
                   "close it with </" + name + ">", {s.opened_here(top, "opened here")});
        }
    }
};

std::string_view local_of(std::string_view name) {
    const std::size_t colon = name.find(':');
    return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

}  // namespace

std::string_view XmlAttribute::local() const {
    return local_of(name);
}
std::string_view XmlAttribute::prefix() const {
    return prefix_of(name);
}
std::string_view XmlElement::local() const {
    return local_of(name);
}
std::string_view XmlElement::prefix() const {
    return prefix_of(name);
}

const XmlAttribute* XmlElement::attribute(std::string_view local_name) const {
    for (const XmlAttribute& a : attributes) {
        if (a.local() == local_name && a.prefix() != "xmlns" && a.name != "xmlns")
            return &a;
    }
    return nullptr;
}

std::vector<const XmlElement*> XmlDocument::child_elements(const XmlElement& element) const {
    std::vector<const XmlElement*> result;
    for (const XmlNode& child : element.children) {
        if (child.kind == XmlNodeKind::element)
            result.push_back(&elements[child.element]);
    }
    return result;
}

std::string XmlDocument::all_text(const XmlElement& element) const {
    std::string result;
    for (const XmlNode& child : element.children) {
        if (child.kind == XmlNodeKind::text)
            result += child.text;
        else
            result += all_text(elements[child.element]);
    }
    return result;
}

XmlRead read_xml(const SourceFilePtr& file) {
    XmlRead result;
    if (!file)
        return result;
    XmlDocument document;
    document.file = file;
    ReadState state(file, document, result.diagnostics);
    try {
        pegtl::memory_input<pegtl::tracking_mode::lazy, pegtl::eol::lf, std::string_view> in(
            file->text().data(), file->text().size(), file->path());
        if (!pegtl::parse<g::document, action, control>(in, state)) {
            result.diagnostics.push_back(make_error(file, {0, 0}, "malformed XML"));
            return result;
        }
    } catch (const xml_error&) {
        return result;
    } catch (const std::exception& e) {
        result.diagnostics.push_back(
            make_error(file, {0, 0}, std::string("internal error while reading XML: ") + e.what(),
                       "please report this with the file attached"));
        return result;
    }
    result.document = std::move(document);
    return result;
}

std::size_t analyze_xml_grammar(bool verbose) {
    return pegtl::analyze<g::document>(verbose ? 1 : -1);
}

}  // namespace mien

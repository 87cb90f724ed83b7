#pragma once

// The part of XML 1.0 that BML files use, as PEGTL rules and nothing else: elements, attributes
// (with namespace prefixes, which are part of the name here), character data, entity and
// character references, comments, CDATA sections, processing instructions and a document type
// declaration (the last two are skipped). Each rule is preceded by its EBNF line, in the notation
// of mien_grammar.hpp (^x: x must match, else it is a located error).
//
// Included by exactly one translation unit, src/bml/read_xml.cpp, which attaches the actions that
// build the tree and the control that turns failed commit points into diagnostics. Not a
// validating parser: no external entities, no DTD-declared entities or defaults (BML declares
// none), so a file cannot make mien read anything else or expand without bound.

#include <tao/pegtl.hpp>

namespace mien::xml_grammar {

namespace pegtl = tao::pegtl;
using pegtl::at;
using pegtl::eof;
using pegtl::if_must;
using pegtl::must;
using pegtl::not_at;
using pegtl::one;
using pegtl::opt;
using pegtl::plus;
using pegtl::ranges;
using pegtl::seq;
using pegtl::sor;
using pegtl::star;
using pegtl::string;
using pegtl::until;

// ---- characters ------------------------------------------------------------------------------

// char = #x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] | [#x10000-#x10FFFF] ;  (* XML's Char *)
struct xml_char
    : pegtl::utf8::ranges<0x9, 0xA, 0xD, 0xD, 0x20, 0xD7FF, 0xE000, 0xFFFD, 0x10000, 0x10FFFF> {};
// space = { #x20 | #x9 | #xD | #xA }- ;
struct space : plus<one<' ', '\t', '\r', '\n'>> {};
// name_start = letter | "_" | ":" | ? any code point from U+00C0 ? ;
struct name_start
    : sor<ranges<'a', 'z', 'A', 'Z'>, one<'_', ':'>, pegtl::utf8::range<0xC0, 0x10FFFF>> {};
// name_char = name_start | digit | "-" | "." ;
struct name_char : sor<name_start, ranges<'0', '9'>, one<'-', '.'>> {};
// name = name_start { name_char } ;  (* "ext:faceFacs": the prefix is part of the name *)
struct name : seq<name_start, star<name_char>> {};

// ---- references --------------------------------------------------------------------------------

// char_ref = "&#" digit { digit } ";" | "&#x" hex { hex } ";" ;
struct decimal_ref : plus<ranges<'0', '9'>> {};
struct hex_ref : seq<one<'x'>, plus<ranges<'0', '9', 'a', 'f', 'A', 'F'>>> {};
struct char_ref_body : sor<hex_ref, decimal_ref> {};
struct char_ref_end : one<';'> {};
struct char_ref : if_must<one<'#'>, char_ref_body, char_ref_end> {};
// entity_ref = "&" name ";" ;  (* lt, gt, amp, quot, apos; others are errors *)
struct entity_name : name {};
struct entity_ref : seq<entity_name, must<char_ref_end>> {};
// reference = "&" ^( char_ref | entity_ref ) ;
struct reference_body : sor<char_ref, entity_ref> {};
struct reference : if_must<one<'&'>, reference_body> {};

// ---- markup that is skipped ------------------------------------------------------------------

// comment = "<!--" ^( { char - "--" } "-->" ) ;
struct comment_end : string<'-', '-', '>'> {};
struct comment_body : seq<star<not_at<string<'-', '-'>>, xml_char>, comment_end> {};
struct comment : if_must<string<'<', '!', '-', '-'>, comment_body> {};
// pi = "<?" name ^( [ space { char - "?>" } ] "?>" ) ;  (* includes the XML declaration *)
struct pi_end : string<'?', '>'> {};
struct pi_body : seq<opt<space, star<not_at<pi_end>, xml_char>>, pi_end> {};
struct pi : if_must<seq<string<'<', '?'>, name>, pi_body> {};
// doctype = "<!DOCTYPE" ^( { quoted | "[" { char - "]" } "]" | char - ">" } ">" ) ;
struct doctype_quoted
    : sor<seq<one<'"'>, until<one<'"'>, xml_char>>, seq<one<'\''>, until<one<'\''>, xml_char>>> {};
struct doctype_subset : seq<one<'['>, until<one<']'>, sor<doctype_quoted, xml_char>>> {};
struct doctype_end : one<'>'> {};
struct doctype_body
    : seq<star<not_at<doctype_end>, sor<doctype_quoted, doctype_subset, xml_char>>, doctype_end> {};
struct doctype : if_must<string<'<', '!', 'D', 'O', 'C', 'T', 'Y', 'P', 'E'>, doctype_body> {};
// cdata = "<![CDATA[" ^( { char - "]]>" } "]]>" ) ;
struct cdata_end : string<']', ']', '>'> {};
struct cdata_text : star<not_at<cdata_end>, xml_char> {};
struct cdata_body : seq<cdata_text, cdata_end> {};
struct cdata : if_must<string<'<', '!', '[', 'C', 'D', 'A', 'T', 'A', '['>, cdata_body> {};

// ---- elements --------------------------------------------------------------------------------

// attribute_value = '"' { char - ( "<" | "&" | '"' ) | reference } '"' | "'" ... "'" ;
struct value_text_dq : plus<not_at<one<'<', '&', '"'>>, xml_char> {};
struct value_text_sq : plus<not_at<one<'<', '&', '\''>>, xml_char> {};
struct value_close_dq : one<'"'> {};
struct value_close_sq : one<'\''> {};
struct value_dq : if_must<one<'"'>, star<sor<value_text_dq, reference>>, value_close_dq> {};
struct value_sq : if_must<one<'\''>, star<sor<value_text_sq, reference>>, value_close_sq> {};
struct attribute_value : sor<value_dq, value_sq> {};
// attribute = name ^( [ space ] "=" [ space ] attribute_value ) ;
struct attribute_name : name {};
struct attribute_equals : one<'='> {};
struct attribute
    : if_must<attribute_name, opt<space>, attribute_equals, opt<space>, attribute_value> {};
// tag_end = "/>" | ">" ;
struct empty_tag_end : string<'/', '>'> {};
struct start_tag_end : one<'>'> {};
struct tag_end : sor<empty_tag_end, start_tag_end> {};
// attributes = { space attribute } [ space ] ;
struct attributes : seq<star<space, attribute>, opt<space>> {};
// end_tag = "</" ^( name [ space ] ">" ) ;
struct end_tag_name : name {};
struct end_tag_close : one<'>'> {};
struct end_tag : if_must<string<'<', '/'>, end_tag_name, opt<space>, end_tag_close> {};

// char_data = { char - ( "<" | "&" ) }- ;
struct char_data : plus<not_at<one<'<', '&'>>, xml_char> {};
// content = { element | char_data | reference | cdata | comment | pi } ;
struct element_name : name {};
struct element;
struct content : star<sor<char_data, reference, comment, cdata, pi, end_tag, element>> {};
// element = "<" name ^( attributes tag_end ) ;
//   (* A start tag only: content is flat, a sequence of start tags, end tags and text, and the
//      actions pair each end tag with the element it closes. So nesting costs no recursion in
//      the parser (the depth limit is the actions'), and a mismatch is reported at the end tag
//      with where its element was opened. *)
struct element : if_must<seq<one<'<'>, element_name>, attributes, tag_end> {};

// ---- the document ----------------------------------------------------------------------------

// misc = comment | pi | space ;
struct misc : sor<comment, pi, space> {};
// bom = #xFEFF ;
struct bom : string<'\xEF', '\xBB', '\xBF'> {};
// document = [ bom ] { misc } [ doctype { misc } ] ^root content ^eof ;  (* that there is one
//            root element with only comments, PIs and blanks after it the actions check *)
struct root : at<one<'<'>, name_start> {};
struct document_end : eof {};
struct document
    : seq<opt<bom>, star<misc>, opt<doctype, star<misc>>, must<root>, content, must<document_end>> {
};

}  // namespace mien::xml_grammar

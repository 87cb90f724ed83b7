#pragma once

// The grammar of mien scripts, as PEGTL rules and nothing else: no actions, no state. Each rule
// is preceded by its EBNF line; grammar/README.md has the whole EBNF with the reasons behind it.
// Notation (ISO EBNF plus PEG): { x } repeats, [ x ] is optional, | is ordered choice, &x and !x
// look ahead without consuming, and ^x is a commit point: x must match, else it is an error.
//
// Included by exactly one translation unit, src/script/parse_script.cpp, which attaches the
// actions that build the AST and the control that turns failed commit points (`must`, `if_must`)
// into located diagnostics. Rules whose names end in an error word (stray_close, bad_char, ...)
// match bad input on purpose so that the parser can report it and carry on.

#include <array>

#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/analyze_traits.hpp>

namespace mien::grammar {

namespace pegtl = tao::pegtl;
using pegtl::alnum;
using pegtl::alpha;
using pegtl::at;
using pegtl::digit;
using pegtl::eof;
using pegtl::if_must;
using pegtl::must;
using pegtl::not_at;
using pegtl::not_one;
using pegtl::one;
using pegtl::opt;
using pegtl::plus;
using pegtl::range;
using pegtl::ranges;
using pegtl::seq;
using pegtl::sor;
using pegtl::star;
using pegtl::string;

// Thrown by the parser's control once it has recorded the diagnostic of a failed commit point.
// The nearest recovery rule (emblem or directive) catches it and skips to a safe place.
struct recoverable_error {};

template <typename... Rules>
using recover = pegtl::try_catch_type<recoverable_error, Rules...>;

// ---- characters ------------------------------------------------------------------------------

// eol = "\n" | "\r" [ "\n" ] ;  (* LF, CRLF, or a lone CR as old Mac files end lines *)
struct eol : sor<one<'\n'>, seq<one<'\r'>, opt<one<'\n'>>>> {};
// blank = " " | "\t" ;
struct blank : one<' ', '\t'> {};
// gap = blank { blank } ;
struct gap : plus<blank> {};
// line_end = eol | eof ;
struct line_end : sor<eol, eof> {};
// comment = "#" { any byte except "\n" and "\r" } ;
struct comment : seq<one<'#'>, star<not_one<'\n', '\r'>>> {};
// utf8_multibyte = ? a well-formed UTF-8 sequence for a code point from U+0080 to U+10FFFF ? ;
struct utf8_multibyte : pegtl::utf8::range<0x80, 0x10FFFF> {};

// ---- words -----------------------------------------------------------------------------------

// ascii_text_char = ? printable ASCII except "{", "}" and "\" ? ;   (* is_ascii_text *)
// ascii_run = ascii_text_char { ascii_text_char } ;
// Most of a script is ASCII words, and PEGTL's plus<ranges<...>> costs several calls a byte;
// this rule is the same language as one tight loop (see bench/bench_parse.cpp).
constexpr bool is_ascii_text(char c) {
    return c >= '!' && c <= '~' && c != '{' && c != '}' && c != '\\';
}
// is_ascii_text for every byte, so that the loop costs one load and one test a byte.
inline constexpr std::array<bool, 256> kAsciiText = [] {
    std::array<bool, 256> table{};
    for (int c = 0; c < 256; ++c)
        table[static_cast<std::size_t>(c)] = is_ascii_text(static_cast<char>(c));
    return table;
}();
struct ascii_run {
    using rule_t = ascii_run;
    using subs_t = pegtl::type_list<>;

    template <typename ParseInput>
    [[nodiscard]] static bool match(ParseInput& in) noexcept {
        const char* begin = in.current();
        const char* p = begin;
        const char* end = in.end();
        while (p != end && kAsciiText[static_cast<unsigned char>(*p)])
            ++p;
        if (p == begin)
            return false;
        in.bump_in_this_line(static_cast<std::size_t>(p - begin));
        return true;
    }
};
// escaped_char = ? printable ASCII ? | utf8_multibyte ;
struct escaped_char : sor<range<'!', '~'>, utf8_multibyte> {};
// escape = "\" escaped_char ;
struct escape : seq<one<'\\'>, escaped_char> {};
// word = ( ascii_run | utf8_multibyte | escape ) { ascii_run | utf8_multibyte | escape } ;
struct word : plus<sor<ascii_run, utf8_multibyte, escape>> {};

// ---- emblems ---------------------------------------------------------------------------------

// token_char = ? printable ASCII except "{" and "}" ? | utf8_multibyte ;
struct token_char : sor<ranges<'!', 'z', '|', '|', '~'>, utf8_multibyte> {};
// token = token_char { token_char } ;
struct token : plus<token_char> {};
// token_end = &( blank | "}" | eol | eof ) ;
struct token_end : at<sor<blank, one<'}'>, eol, eof>> {};

// number = digit { digit } [ "." digit { digit } ] ;
struct number : seq<plus<digit>, opt<one<'.'>, plus<digit>>> {};
// time_unit = "ms" | "s" ;
struct time_unit : sor<string<'m', 's'>, one<'s'>> {};

// intensity = number "%" token_end ;
struct intensity : seq<number, one<'%'>, token_end> {};
// intensity_letter = ( "A" | "B" | "C" | "D" | "E" ) token_end ;
struct intensity_letter : seq<range<'A', 'E'>, token_end> {};
// side = ( "L" | "R" ) token_end ;
struct side : seq<one<'L', 'R'>, token_end> {};
// modifier_end = token_end ;
struct modifier_end : token_end {};
// duration_number = number ;
struct duration_number : number {};
// duration_unit = time_unit ;
struct duration_unit : time_unit {};
// duration = "~" ^duration_number ^duration_unit ^modifier_end ;
struct duration : if_must<one<'~'>, duration_number, duration_unit, modifier_end> {};
// shift_number = number ;
struct shift_number : number {};
// shift_unit = time_unit ;
struct shift_unit : time_unit {};
// shift = ( "+" | "-" ) ^shift_number ^shift_unit ^modifier_end ;
struct shift : if_must<one<'+', '-'>, shift_number, shift_unit, modifier_end> {};
// bare_duration = number time_unit token_end ;
struct bare_duration : seq<number, time_unit, token_end> {};
// unknown_modifier = token ;
struct unknown_modifier : token {};
// modifier = intensity | bare_duration | intensity_letter | side | duration | shift
//          | unknown_modifier ;
struct modifier
    : sor<intensity, bare_duration, intensity_letter, side, duration, shift, unknown_modifier> {};

// facs_start = [ "L" | "R" | "l" | "r" ] [ ( "A" | "a" ) ( "U" | "u" ) ] digit ;
struct facs_start : seq<opt<one<'L', 'R', 'l', 'r'>>, opt<one<'A', 'a'>, one<'U', 'u'>>, digit> {};
// facs_head = &facs_start token ;
struct facs_head : seq<at<facs_start>, token> {};
// pause_head = "pause" token_end ;
struct pause_head : seq<string<'p', 'a', 'u', 's', 'e'>, token_end> {};
// name_head = token ;
struct name_head : token {};
// close_target = facs_head | name_head ;
struct close_target : sor<facs_head, name_head> {};
// close_mark = "/" ;
struct close_mark : one<'/'> {};
// close_head = close_mark ^close_target ;
struct close_head : if_must<close_mark, close_target> {};
// emblem_head = close_head | pause_head | facs_head | name_head ;
struct emblem_head : sor<close_head, pause_head, facs_head, name_head> {};

// emblem_close = "}" ;
struct emblem_close : one<'}'> {};
// emblem_body = { blank } ^emblem_head { gap modifier } { blank } ^emblem_close ;
struct emblem_body
    : seq<star<blank>, must<emblem_head>, star<gap, modifier>, star<blank>, must<emblem_close>> {};
// emblem_skip = { any byte except "{", "}", "\n" and "\r" } [ "}" ] ;
struct emblem_skip : seq<star<not_one<'{', '}', '\n', '\r'>>, opt<one<'}'>>> {};
// emblem_open = "{" ;
struct emblem_open : one<'{'> {};
// emblem = emblem_open ( emblem_body | emblem_skip ) ;  (* emblem_skip after an error *)
struct emblem : seq<emblem_open, sor<recover<emblem_body>, emblem_skip>> {};

// ---- text lines ------------------------------------------------------------------------------

// stray_close = "}" ;
struct stray_close : one<'}'> {};
// lone_backslash = "\" ;  (* nothing it could escape follows *)
struct lone_backslash : one<'\\'> {};
// bad_char = ? any byte except "\n" and "\r": a control character or a byte of invalid UTF-8 ? ;
struct bad_char : not_one<'\n', '\r'> {};
// segment = emblem | word | stray_close | lone_backslash | bad_char ;
struct segment : sor<emblem, word, stray_close, lone_backslash, bad_char> {};
// text_piece = gap [ comment ] | segment ;
struct text_piece : sor<seq<gap, opt<comment>>, segment> {};
// text_line = ( comment | text_piece { text_piece } ) line_end ;
struct text_line : seq<sor<comment, plus<text_piece>>, line_end> {};

// ---- directives ------------------------------------------------------------------------------

// directive_name = letter { letter | digit | "_" | "-" } ;
struct directive_name : seq<alpha, star<sor<alnum, one<'_', '-'>>>> {};
// quote_close = '"' ;
struct quote_close : one<'"'> {};
// quoted_argument = '"' { any byte except '"', "\n" and "\r" } ^quote_close ;
struct quoted_argument : seq<one<'"'>, star<not_one<'"', '\n', '\r'>>, must<quote_close>> {};
// argument_char = ? printable ASCII ? | utf8_multibyte ;
struct argument_char : sor<range<'!', '~'>, utf8_multibyte> {};
// bare_argument = !"#" argument_char { argument_char } ;
struct bare_argument : seq<not_at<one<'#'>>, plus<argument_char>> {};
// argument = quoted_argument | bare_argument ;
struct argument : sor<quoted_argument, bare_argument> {};
// directive_end = &line_end ;
struct directive_end : at<line_end> {};
// directive_body = ^directive_name { gap argument } [ gap ] [ comment ] ^directive_end ;
struct directive_body
    : seq<must<directive_name>, star<gap, argument>, opt<gap>, opt<comment>, must<directive_end>> {
};
// rest_of_line = { any byte except "\n" and "\r" } ;
struct rest_of_line : star<not_one<'\n', '\r'>> {};
// directive_at = "@" ;
struct directive_at : one<'@'> {};
// directive_line = { blank } directive_at ( directive_body | rest_of_line ) line_end ;
//                  (* rest_of_line after an error *)
struct directive_line
    : seq<star<blank>, directive_at, sor<recover<directive_body>, rest_of_line>, line_end> {};

// ---- the script ------------------------------------------------------------------------------

// blank_line = { blank } eol ;
struct blank_line : seq<star<blank>, eol> {};
// line = blank_line | directive_line | text_line ;
struct line : sor<blank_line, directive_line, text_line> {};
// script = [ bom ] { line } eof ;
struct script : seq<opt<pegtl::utf8::bom>, star<line>, eof> {};

}  // namespace mien::grammar

// ascii_run consumes at least one byte when it matches: what the grammar analysis must know.
template <typename Name>
struct tao::pegtl::analyze_traits<Name, mien::grammar::ascii_run>
    : tao::pegtl::analyze_any_traits<> {};

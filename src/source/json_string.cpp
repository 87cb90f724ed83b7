#include "source/json_string.h"

#include "source/utf8.h"

namespace mien {
namespace {

// Four hexadecimal digits at `at`, or -1.
long hex4(std::string_view body, std::size_t at) {
    if (at + 4 > body.size())
        return -1;
    long code = 0;
    for (std::size_t i = at; i < at + 4; ++i) {
        const char c = body[i];
        const int digit = c >= '0' && c <= '9'   ? c - '0'
                          : c >= 'a' && c <= 'f' ? c - 'a' + 10
                          : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                 : -1;
        if (digit < 0)
            return -1;
        code = code * 16 + digit;
    }
    return code;
}

}  // namespace

JsonStringRead read_json_string(std::string_view body, std::string& out) {
    JsonStringRead read;
    const auto fail = [&](Span span, std::string error, std::string hint = {}) {
        read.error_span = span;
        read.error = std::move(error);
        read.hint = std::move(hint);
        return read;
    };
    std::size_t at = 0;
    while (at < body.size() && body[at] != '"') {
        const char c = body[at];
        if (static_cast<unsigned char>(c) < 0x20)
            return fail({at, at + 1}, "a control character inside a string",
                        "write it escaped: \\t, \\n or \\u00XX");
        if (c != '\\') {
            out += c;
            ++at;
            continue;
        }
        const std::size_t escape = at;
        if (at + 1 >= body.size()) {
            at = body.size();  // the text ends inside the escape: unclosed
            break;
        }
        const char e = body[at + 1];
        at += 2;
        switch (e) {
            case '"':
            case '\\':
            case '/':
                out += e;
                break;
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
                break;
            case 'n':
                out += '\n';
                break;
            case 'r':
                out += '\r';
                break;
            case 't':
                out += '\t';
                break;
            case 'u': {
                long code = hex4(body, at);
                if (code < 0)
                    return fail({at, std::min(at + 4, body.size())},
                                "\\u wants four hexadecimal digits");
                at += 4;
                // A high surrogate and the low one after it are one code point; a lone half is
                // written as it is (as other readers do).
                if (code >= 0xD800 && code < 0xDC00 && body.substr(at, 2) == "\\u") {
                    const long low = hex4(body, at + 2);
                    if (low >= 0xDC00 && low < 0xE000) {
                        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
                        at += 6;
                    }
                }
                append_utf8(out, static_cast<std::uint32_t>(code));
                break;
            }
            default:
                return fail({escape, escape + 2}, "an unknown escape in a string",
                            "JSON's escapes are \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX");
        }
    }
    if (at >= body.size()) {
        read.unclosed = true;
        return fail({0, 0}, "this string is never closed");
    }
    read.ok = true;
    read.close = at;
    return read;
}

}  // namespace mien

// The XML reader alone (read_xml promises to terminate and never throw, whatever the bytes, and
// to stop at kXmlNestingDepth), with its error formatted as `mien check` prints it.

#include "bml/xml_document.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::XmlRead read = mien::read_xml(mien::fuzz::source_of(data, size, "fuzz.xml"));
    // A document and an error never come together.
    if (read.document.has_value() == !read.diagnostics.empty())
        __builtin_trap();
    mien::fuzz::format_all(read.diagnostics);
    return 0;
}

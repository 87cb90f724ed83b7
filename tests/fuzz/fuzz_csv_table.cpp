// A CSV table read by column name: mien's own AU tracks (`tracks --csv`) and OpenFace 2.x output.

#include "blend/openface_csv.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::CsvRead read = mien::read_csv_table(mien::fuzz::source_of(data, size, "fuzz.csv"));
    mien::fuzz::format_all(read.diagnostics);
    for (const std::string& column : read.table.columns)
        (void)read.table.values(column);
    return 0;
}

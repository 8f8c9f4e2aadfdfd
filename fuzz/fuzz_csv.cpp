// libFuzzer: any bytes as the CSV of `snakesweep series`, by name of a column and without.
// A SeriesInputError is the expected answer to bad input; anything else is a finding.
#include "sweeps/file/series_input.hpp"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    for (const char* column : {"", "x"}) {
        std::istringstream in(text);
        std::vector<double> x, t;
        std::string name;
        try {
            snake::read_series_csv(in, "fuzz.csv", column, x, t, name);
        } catch (const snake::SeriesInputError&) {
        }
    }
    return 0;
}

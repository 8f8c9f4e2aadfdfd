// libFuzzer: any bytes as a sweep config. A ConfigError is the expected answer to bad input;
// anything else (a crash, a sanitizer report, another exception) is a finding.
#include "sweeps/config/config.hpp"
#include "sweeps/config/config_toml.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const snake::SweepConfig c = snake::parse_config(text, "fuzz.toml");
        if (c.run_count() > 0) (void)c.run_spec(0);
    } catch (const snake::ConfigError&) {
    }
    return 0;
}

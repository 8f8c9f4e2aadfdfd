#include "sweeps/cli/cli_checks.hpp"

#include <cmath>
#include <cstdlib>

#include <cstdio>

namespace snake {

std::string non_finite_argument(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const char* s = argv[i];
        char* end = nullptr;
        const double v = std::strtod(s, &end);
        if (end == s || *end != '\0' || std::isfinite(v)) continue;
        const std::string flag = i > 1 && argv[i - 1][0] == '-' ? std::string(argv[i - 1]) + " " : std::string();
        return flag + s + ": expected a finite number (NaN and Inf are refused)";
    }
    return {};
}

}  // namespace snake

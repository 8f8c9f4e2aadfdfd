#include "output/run_data.hpp"

namespace snake::out {

std::string check_array(const Array& a) {
    if (a.name.empty() || a.name.find('/') != std::string::npos) return "array name '" + a.name + "' is not a plain name";
    if (a.data.size() != a.rows * a.cols)
        return "array " + a.name + " holds " + std::to_string(a.data.size()) + " values, not rows x cols = " +
               std::to_string(a.rows) + " x " + std::to_string(a.cols);
    if (!a.column_names.empty() && a.column_names.size() != a.cols)
        return "array " + a.name + " names " + std::to_string(a.column_names.size()) + " columns of " +
               std::to_string(a.cols);
    return {};
}

}  // namespace snake::out

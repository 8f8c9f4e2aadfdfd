#include "output/run_data.hpp"

#include <sys/stat.h>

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

std::string string_attr(const Attrs& attrs, const std::string& key) {
    const auto it = attrs.find(key);
    return it != attrs.end() && std::holds_alternative<std::string>(it->second) ? std::get<std::string>(it->second) : "";
}

bool file_exists(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0;
}

}  // namespace snake::out

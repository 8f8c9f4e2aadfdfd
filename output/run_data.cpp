#include "output/run_data.hpp"

#include "base/fnv1a.hpp"
#include "base/format.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <limits>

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

std::string stored_data_hash(const std::vector<Array>& arrays) {
    std::vector<const Array*> sorted;
    for (const Array& a : arrays) sorted.push_back(&a);
    std::sort(sorted.begin(), sorted.end(), [](const Array* x, const Array* y) { return x->name < y->name; });
    Fnv1a h;
    for (const Array* a : sorted) {
        h.add(a->name);
        const std::uint64_t shape[2] = {a->rows, a->cols};
        h.add(shape, sizeof shape);
        for (double v : a->data) {
            double stored = a->float32 ? static_cast<double>(static_cast<float>(v)) : v;
            if (std::isnan(stored)) stored = std::numeric_limits<double>::quiet_NaN();  // one NaN, whatever its payload
            h.add(&stored, sizeof stored);
        }
    }
    return hex16(h.value());
}

std::string attr_json(const AttrValue& v) {
    if (const double* d = std::get_if<double>(&v)) return json_number(*d);
    if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
    return json_string(std::get<std::string>(v));
}

double number_attr(const Attrs& attrs, const std::string& key, double fallback) {
    const auto it = attrs.find(key);
    if (it == attrs.end()) return fallback;
    if (const double* d = std::get_if<double>(&it->second)) return *d;
    if (const std::int64_t* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
    return fallback;
}

std::string string_attr(const Attrs& attrs, const std::string& key) {
    const auto it = attrs.find(key);
    return it != attrs.end() && std::holds_alternative<std::string>(it->second) ? std::get<std::string>(it->second) : "";
}

bool file_exists(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0;
}

std::string attr_csv(const AttrValue& v) {
    if (const double* d = std::get_if<double>(&v)) return exact(*d);
    if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
    const std::string& s = std::get<std::string>(v);
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string summary_csv(const std::vector<Column>& columns, const std::vector<Row>& rows) {
    std::string t;
    for (std::size_t c = 0; c < columns.size(); ++c) t += (c ? "," : "") + attr_csv(std::string(columns[c].name));
    t += "\n";
    for (const Row& r : rows) {
        for (std::size_t c = 0; c < r.size(); ++c) t += (c ? "," : "") + attr_csv(r[c]);
        t += "\n";
    }
    return t;
}

std::string summary_json(const std::vector<Column>& columns, const std::vector<Row>& rows) {
    std::string t = "[";
    for (std::size_t r = 0; r < rows.size(); ++r) {
        t += r ? ",\n {" : "\n {";
        for (std::size_t c = 0; c < columns.size() && c < rows[r].size(); ++c)
            t += (c ? ", " : "") + attr_json(std::string(columns[c].name)) + ": " + attr_json(rows[r][c]);
        t += "}";
    }
    return t + "\n]\n";
}

std::vector<std::string> column_names(const Attrs& dataset_attrs) {
    const std::string joined = string_attr(dataset_attrs, "columns");
    std::vector<std::string> names;
    for (std::size_t at = 0; !joined.empty() && at <= joined.size();) {
        const std::size_t comma = std::min(joined.find(',', at), joined.size());
        names.push_back(joined.substr(at, comma - at));
        at = comma + 1;
    }
    return names;
}

}  // namespace snake::out

// A table of results (see csv_table.h).
#include "csv_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace bench {

CsvTable& CsvTable::row() {
    rows_.emplace_back();
    return *this;
}

CsvTable& CsvTable::cell(const std::string& text) {
    if (rows_.empty()) rows_.emplace_back();
    rows_.back().push_back(text);
    return *this;
}

CsvTable& CsvTable::cell(double value, int precision) {
    if (!std::isfinite(value)) return cell(std::string(std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf")));
    char text[64];
    std::snprintf(text, sizeof text, "%.*g", precision, value);
    return cell(std::string(text));
}

CsvTable& CsvTable::cell(long long value) { return cell(std::to_string(value)); }

bool CsvTable::writeCsv(const std::string& path, const std::string& title, const MachineInfo& machine) const {
    std::ofstream out(path);
    if (!out) return false;
    out << "# " << title << "\n";
    out << "# machine: " << describe(machine) << "\n";
    for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c];
    out << "\n";
    for (const auto& r : rows_) {
        for (std::size_t c = 0; c < r.size(); ++c) out << (c ? "," : "") << r[c];
        out << "\n";
    }
    return static_cast<bool>(out);
}

std::string CsvTable::format() const {
    std::vector<std::size_t> width(columns_.size());
    for (std::size_t c = 0; c < columns_.size(); ++c) width[c] = columns_[c].size();
    for (const auto& r : rows_)
        for (std::size_t c = 0; c < r.size() && c < width.size(); ++c) width[c] = std::max(width[c], r[c].size());
    std::ostringstream out;
    auto line = [&](const std::vector<std::string>& cells) {
        for (std::size_t c = 0; c < cells.size() && c < width.size(); ++c) {
            out << (c ? "  " : "") << cells[c] << std::string(width[c] - cells[c].size(), ' ');
        }
        out << "\n";
    };
    line(columns_);
    for (const auto& r : rows_) line(r);
    return out.str();
}

bool makeFolder(const std::string& path) {
    std::error_code error;
    std::filesystem::create_directories(path, error);
    if (error) {
        std::cerr << "fluid-bench: cannot create " << path << ": " << error.message() << "\n";
        return false;
    }
    return true;
}

}  // namespace bench

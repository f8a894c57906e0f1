// A table of results: printed aligned on stdout and written as CSV with the machine in its header.
#pragma once

#include <string>
#include <vector>

#include "machine_info.h"

namespace bench {

class CsvTable {
public:
    explicit CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

    /// Starts a row; cells are added in column order.
    CsvTable& row();
    CsvTable& cell(const std::string& text);
    CsvTable& cell(double value, int precision = 4);
    CsvTable& cell(long long value);
    CsvTable& cell(int value) { return cell(static_cast<long long>(value)); }
    CsvTable& cell(bool value) { return cell(std::string(value ? "yes" : "no")); }

    /// Writes `# key: value` lines (title, machine), the header and the rows; false when the file cannot
    /// be written.
    bool writeCsv(const std::string& path, const std::string& title, const MachineInfo& machine) const;
    /// The table with aligned columns.
    std::string format() const;

    const std::vector<std::vector<std::string>>& rows() const { return rows_; }

private:
    std::vector<std::string> columns_;
    std::vector<std::vector<std::string>> rows_;
};

/// Creates the folder and its parents; false (with a message on stderr) when it cannot.
bool makeFolder(const std::string& path);

}  // namespace bench

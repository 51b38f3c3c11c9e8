#pragma once
// Numeric CSV files with a header row, read by column name: the recorded tests that
// piezoctl and the GUI identify from.
#include <optional>
#include <string>
#include <vector>

namespace piezo::data {

// One column asked of a CSV file.
struct ColumnRequest {
    std::string name;  // matched case-insensitively against the trimmed, unquoted header
    bool required = true;
    // Names taken, in order, when `name` is not in the header (a run's CSV export names
    // its columns t_s, dac_code, counts); messages then name the column found.
    std::vector<std::string> alternatives = {};
};

// The sample columns of a run's CSV export (store/session_export.cpp) that a recorded test
// is read from: device time in s, the DAC code, the raw sensor reading.
inline constexpr const char* kExportTimeColumn = "t_s";
inline constexpr const char* kExportCodeColumn = "dac_code";
inline constexpr const char* kExportCountsColumn = "counts";

// The requested columns of a CSV file, in the order asked.
struct CsvColumns {
    std::vector<std::string> header;          // every header cell, trimmed and unquoted
    std::vector<bool> found;                  // per request
    std::vector<std::string> names;           // per request: the name (or alternative) found
    std::vector<std::vector<double>> values;  // per request; empty when not found
    std::vector<int> lines;                   // 1-based file line of each data row
};

// Parses CSV text. The delimiter (',', ';' or tab) is the first of them in the header line;
// blank lines and lines starting with '#' are skipped; other columns are never parsed.
// On error returns std::nullopt and one line in *error naming the source, the line (row)
// and the column: "run.csv:17: column 'u' (3rd): 'abc' is not a number".
std::optional<CsvColumns> parseCsvColumns(const std::string& text, const std::string& source,
                                          const std::vector<ColumnRequest>& columns,
                                          std::string* error);
// The same for a file; error "FILE: cannot be read (...)" when it cannot be opened.
std::optional<CsvColumns> readCsvColumns(const std::string& path,
                                         const std::vector<ColumnRequest>& columns,
                                         std::string* error);

}  // namespace piezo::data

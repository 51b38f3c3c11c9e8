#pragma once
// Loading identification records (t, u, y) from CSV with the checks of issue 4: missing
// columns, non-numeric or non-finite cells, non-monotonic or uneven time, each reported in
// one line naming the file, the row and the column.
#include "ident/estimator.h"

#include <optional>
#include <string>

namespace piezo::ident {

// Which CSV columns hold the record; ts > 0 replaces a time column.
struct RecordColumns {
    std::string t = "t";
    std::string u = "u";
    std::string y = "y";
    std::optional<double> ts;  // seconds; when set, no time column is needed or read
};

// Uneven sampling beyond this relative deviation of one step from the median step is an error.
constexpr double kMaxSampleJitter = 0.01;

std::optional<IdentData> loadRecordCsv(const std::string& path, const RecordColumns& columns,
                                       std::string* error);
std::optional<IdentData> parseRecordCsv(const std::string& text, const std::string& source,
                                        const RecordColumns& columns, std::string* error);

}  // namespace piezo::ident

#pragma once
// Loading identification records (t, u, y) from CSV with the checks of issue 4: missing
// columns, non-numeric or non-finite cells, non-monotonic or uneven time, each reported in
// one line naming the file, the row and the column.
#include "ident/estimator.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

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

// Whether time stamps (at least 2, increasing) are evenly sampled: the median step is the
// reference, so one gap is reported where it is instead of shifting the reference and
// blaming the regular steps. The record reader and the online model both use it.
struct SamplingCheck {
    double medianStep = 0.0;
    // Index k >= 1 of the first stamp whose step t[k] - t[k-1] differs from the median by
    // more than kMaxSampleJitter of it; 0 when every step is within that.
    std::size_t firstUneven = 0;
    // When even: the mean step, (t[n-1] - t[0]) / (n - 1), the more precise sample time.
    double ts = 0.0;
    bool even() const { return firstUneven == 0; }
};
SamplingCheck checkSampling(const std::vector<double>& t);

std::optional<IdentData> loadRecordCsv(const std::string& path, const RecordColumns& columns,
                                       std::string* error);
std::optional<IdentData> parseRecordCsv(const std::string& text, const std::string& source,
                                        const RecordColumns& columns, std::string* error);

}  // namespace piezo::ident

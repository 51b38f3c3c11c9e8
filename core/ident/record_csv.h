#pragma once
// Loading identification records (t, u, y) from CSV with the checks of issue 4: missing
// columns, non-numeric or non-finite cells, non-monotonic or uneven time, each reported in
// one line naming the file, the row and the column.
#include "ident/estimator.h"

#include <cstddef>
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

// The sample time of time stamps t[0..n-1] (n >= 2): their mean step, when every step is
// positive and within kMaxSampleJitter of the median step. Otherwise std::nullopt, *bad the
// index k of the first offending sample (t[k] - t[k-1] is the bad step) and *why one clause
// ("time 3.5 is not after the previous 3.5 (time must increase)", "step 0.02 s differs from
// the sample time 0.01 s by more than 1% (uneven sampling)"). The record reader, stored
// runs and the online model's windows all check their sampling with it.
std::optional<double> uniformSampleTime(const double* t, std::size_t n, std::size_t* bad,
                                        std::string* why);

std::optional<IdentData> loadRecordCsv(const std::string& path, const RecordColumns& columns,
                                       std::string* error);
std::optional<IdentData> parseRecordCsv(const std::string& text, const std::string& source,
                                        const RecordColumns& columns, std::string* error);

}  // namespace piezo::ident

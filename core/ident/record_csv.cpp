#include "ident/record_csv.h"

#include "data/csv.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace piezo::ident {

namespace {

std::optional<IdentData> toRecord(const std::optional<data::CsvColumns>& csv,
                                  const std::string& source, const RecordColumns& columns,
                                  std::string* error) {
    if (!csv)
        return std::nullopt;
    std::string dummy;
    std::string& err = error ? *error : dummy;
    const auto& uv = csv->values[1];
    const auto& yv = csv->values[2];
    const std::size_t n = uv.size();
    if (n < 2) {
        err = source + ": " + std::to_string(n) + " data rows; at least 2 are needed";
        return std::nullopt;
    }
    IdentData d;
    d.u = Eigen::Map<const Eigen::VectorXd>(uv.data(), static_cast<Eigen::Index>(n));
    d.y = Eigen::Map<const Eigen::VectorXd>(yv.data(), static_cast<Eigen::Index>(n));
    if (columns.ts) {
        if (!(*columns.ts > 0.0) || !std::isfinite(*columns.ts)) {
            err = source + ": the sample time " + formatNumber(*columns.ts) +
                  " s is not a positive number of seconds";
            return std::nullopt;
        }
        d.ts = *columns.ts;
        return d;
    }
    const auto& tv = csv->values[0];
    const std::string col = "column '" + csv->names[0] + "'";
    for (std::size_t k = 1; k < n; ++k)
        if (!(tv[k] > tv[k - 1])) {
            err = source + ":" + std::to_string(csv->lines[k]) + ": " + col + ": time " +
                  formatNumber(tv[k], 10) + " is not after the previous row's " +
                  formatNumber(tv[k - 1], 10) + " (time must increase)";
            return std::nullopt;
        }
    const SamplingCheck sampling = checkSampling(tv);
    if (!sampling.even()) {
        const std::size_t k = sampling.firstUneven;
        err = source + ":" + std::to_string(csv->lines[k]) + ": " + col + ": step " +
              formatNumber(tv[k] - tv[k - 1], 6) + " s differs from the sample time " +
              formatNumber(sampling.medianStep, 6) + " s by more than 1% (uneven sampling)";
        return std::nullopt;
    }
    d.ts = sampling.ts;
    return d;
}

// Under the default names, a run's CSV export (t_s, dac_code, counts) reads as it is.
std::vector<data::ColumnRequest> requests(const RecordColumns& c) {
    const RecordColumns defaults;
    auto alternative = [](const std::string& name, const std::string& byDefault,
                          const char* exported) {
        return name == byDefault ? std::vector<std::string>{exported} : std::vector<std::string>{};
    };
    return {{c.t, !c.ts.has_value(), alternative(c.t, defaults.t, data::kExportTimeColumn)},
            {c.u, true, alternative(c.u, defaults.u, data::kExportCodeColumn)},
            {c.y, true, alternative(c.y, defaults.y, data::kExportCountsColumn)}};
}

}  // namespace

SamplingCheck checkSampling(const std::vector<double>& t) {
    SamplingCheck c;
    const std::size_t n = t.size();
    if (n < 2)
        return c;
    std::vector<double> steps(n - 1);
    for (std::size_t k = 1; k < n; ++k)
        steps[k - 1] = t[k] - t[k - 1];
    std::vector<double> sorted(steps);
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                     sorted.end());
    c.medianStep = sorted[sorted.size() / 2];
    for (std::size_t k = 1; k < n; ++k)
        if (!(std::fabs(steps[k - 1] - c.medianStep) <= kMaxSampleJitter * c.medianStep)) {
            c.firstUneven = k;
            return c;
        }
    c.ts = (t[n - 1] - t[0]) / double(n - 1);
    return c;
}

std::optional<IdentData> loadRecordCsv(const std::string& path, const RecordColumns& columns,
                                       std::string* error) {
    return toRecord(data::readCsvColumns(path, requests(columns), error), path, columns, error);
}

std::optional<IdentData> parseRecordCsv(const std::string& text, const std::string& source,
                                        const RecordColumns& columns, std::string* error) {
    return toRecord(data::parseCsvColumns(text, source, requests(columns), error), source, columns,
                    error);
}

}  // namespace piezo::ident

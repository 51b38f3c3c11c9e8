#pragma once
// Shared fixtures of the identification tests: TABLE I rows and paper-like step records.
#include "ident/estimator.h"
#include "ident/table_io.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace piezo::ident::testing {

// One row of the paper's TABLE I (3p0z misprint corrected, as the JSON file records).
struct PaperRow {
    Structure structure;
    TransferFunction model;
    double fitPercent = 0.0;
};

inline std::vector<PaperRow> paperRows() {
    QFile f(QStringLiteral(PIEZO_SOURCE_DIR "/tests/ident/data/paper-table-I.json"));
    if (!f.open(QIODevice::ReadOnly))
        throw std::runtime_error("cannot open tests/ident/data/paper-table-I.json");
    const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
    std::vector<PaperRow> rows;
    for (const auto& v : root.value(QStringLiteral("rows")).toArray()) {
        const QJsonObject o = v.toObject();
        // The rows are model objects of the table JSON (ident/table_io.h).
        const IdentifiedModel m = identifiedModelFromJson(o);
        PaperRow r;
        r.structure = m.structure;
        r.model = m.model;
        r.fitPercent = o.value(QStringLiteral("fit_percent")).toDouble();
        rows.push_back(r);
    }
    return rows;
}

// The paper's dynamic test: a DAC step 15322 -> 44927 after one second at rest, sampled
// every 10 ms; y in sensor counts with eq. (2)'s intercept.
inline IdentData paperStep(const TransferFunction& g, int samples = 30000, double ts = 0.01,
                           double uLow = 15322.0, double uHigh = 44927.0) {
    IdentData d;
    d.ts = ts;
    d.u = Eigen::VectorXd::Constant(samples, uHigh);
    d.u.head(100).setConstant(uLow);
    d.y = simulate(g, d.u, ts, uLow).array() - 2634.6;
    return d;
}

// Adds white Gaussian noise at the given SNR (variance of the noise-free output's
// variation over the noise variance).
inline Eigen::VectorXd addNoise(const Eigen::VectorXd& y, double snrDb, unsigned seed) {
    const double var = (y.array() - y.mean()).square().mean();
    const double sigma = std::sqrt(var / std::pow(10.0, snrDb / 10.0));
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0.0, sigma);
    Eigen::VectorXd out = y;
    for (Eigen::Index k = 0; k < out.size(); ++k)
        out(k) += n(rng);
    return out;
}

}  // namespace piezo::ident::testing

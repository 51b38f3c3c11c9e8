// Identification of the paper's nine TABLE I structures from core's own exact simulation:
// recovery of the coefficients, noise behaviour, and the fractional delay.
#include "ident/estimator.h"
#include "ident_test_data.h"
#include "support/paper_models.h"

#include <QString>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace piezo::ident;
using piezo::ident::testing::addNoise;
using piezo::ident::testing::paperRows;
using piezo::ident::testing::paperStep;

namespace {

double relErr(double est, double truth) {
    return std::fabs(est - truth) / std::fabs(truth);
}

// Every coefficient (num, den[1..], delay) of est against truth, relative.
double worstCoefficientError(const TransferFunction& est, const TransferFunction& truth) {
    double worst = 0.0;
    for (std::size_t i = 0; i < truth.num.size(); ++i)
        worst = std::max(worst, relErr(est.num.at(i), truth.num[i]));
    for (std::size_t i = 1; i < truth.den.size(); ++i)
        worst = std::max(worst, relErr(est.den.at(i), truth.den[i]));
    if (truth.delay > 0.0)
        worst = std::max(worst, relErr(est.delay, truth.delay));
    return worst;
}

}  // namespace

// Fit % and R² % of a record whose residuals are known, against their definitions
// evaluated here by hand: y = 1..5 (mean 3, |y - mean|^2 = 10), e = +-0.5 on four samples
// (|e|^2 = 1), so fit = 100 (1 - sqrt(0.1)) and R² = 100 (1 - 0.1) = 90.
TEST(IdentFigures, FitAndRSquaredOfKnownResidualsAreTheirDefinitions) {
    Eigen::VectorXd y(5), e(5);
    y << 1, 2, 3, 4, 5;
    e << 0.5, -0.5, 0.0, 0.5, -0.5;
    const FitFigures f = computeFigures(y, y - e, 2);
    EXPECT_NEAR(f.fitPercent, 68.377223398316207, 1e-12);
    EXPECT_NEAR(f.r2Percent, 90.0, 1e-12);
    EXPECT_NEAR(f.mse, 0.2, 1e-15);
    EXPECT_NEAR(r2PercentFromFit(f.fitPercent), f.r2Percent, 1e-12);

    // A longer record with random residuals: both figures against the sums written out.
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    const int len = 1000;
    Eigen::VectorXd y2(len), yhat2(len);
    for (int k = 0; k < len; ++k) {
        y2(k) = 100.0 * std::sin(0.01 * k) + 30.0 + n(rng);
        yhat2(k) = y2(k) - 3.0 * n(rng);
    }
    double mean = 0.0;
    for (int k = 0; k < len; ++k)
        mean += y2(k) / len;
    double sse = 0.0, sst = 0.0;
    for (int k = 0; k < len; ++k) {
        sse += (y2(k) - yhat2(k)) * (y2(k) - yhat2(k));
        sst += (y2(k) - mean) * (y2(k) - mean);
    }
    const FitFigures g = computeFigures(y2, yhat2, 3);
    EXPECT_NEAR(g.fitPercent, 100.0 * (1.0 - std::sqrt(sse) / std::sqrt(sst)), 1e-9);
    EXPECT_NEAR(g.r2Percent, 100.0 * (1.0 - sse / sst), 1e-9);
    EXPECT_NEAR(r2PercentFromFit(g.fitPercent), g.r2Percent, 1e-9);
    EXPECT_GT(g.r2Percent, g.fitPercent);  // R² > fit whenever 0 < fit < 100

    // Worse than the mean: both negative, R² more so, and the relation still holds.
    const FitFigures bad = computeFigures(y, Eigen::VectorXd::Constant(5, 10.0), 0);
    const double sseBad = 81 + 64 + 49 + 36 + 25;
    EXPECT_NEAR(bad.fitPercent, 100.0 * (1.0 - std::sqrt(sseBad / 10.0)), 1e-12);
    EXPECT_NEAR(bad.r2Percent, 100.0 * (1.0 - sseBad / 10.0), 1e-12);
    EXPECT_NEAR(r2PercentFromFit(bad.fitPercent), bad.r2Percent, 1e-9);

    // A constant record: 100 when matched, 0 otherwise, in both measures.
    const Eigen::VectorXd flat = Eigen::VectorXd::Constant(4, 7.0);
    EXPECT_EQ(computeFigures(flat, flat, 0).fitPercent, 100.0);
    EXPECT_EQ(computeFigures(flat, flat, 0).r2Percent, 100.0);
    EXPECT_EQ(computeFigures(flat, flat.array() + 1.0, 0).fitPercent, 0.0);
    EXPECT_EQ(computeFigures(flat, flat.array() + 1.0, 0).r2Percent, 0.0);
}

// A figure short of 100 never prints as "100.00": the R² of a 99.65 % fit is 99.998775 %.
TEST(IdentEstimator, PercentsShortOfAHundredKeepTheirDecimals) {
    EXPECT_EQ(percentDecimals(90.35), 2);  // TABLE I's precision
    EXPECT_EQ(percentDecimals(99.99), 2);
    EXPECT_EQ(percentDecimals(-12.5), 2);
    EXPECT_EQ(percentDecimals(100.0), 2);  // a perfect fit is 100.00
    const double r2 = r2PercentFromFit(99.65);
    EXPECT_EQ(percentDecimals(r2), 3);
    EXPECT_EQ(QString::number(r2, 'f', percentDecimals(r2)), QStringLiteral("99.999"));
    EXPECT_EQ(percentDecimals(99.9996), 4);  // 99.9996, not 100.000
    EXPECT_EQ(percentDecimals(99.999999), 6);
    EXPECT_EQ(percentDecimals(100.0 - 1e-12), 2);  // 100 to 6 decimals: "100.00"
}

TEST(IdentEstimator, NoiseFreePaperStructuresAreRecovered) {
    for (const auto& row : paperRows()) {
        const IdentData data = paperStep(row.model);
        const IdentifiedModel m = estimate(data, row.structure);
        SCOPED_TRACE(row.structure.label() + " -> " + m.model.toString());
        EXPECT_GE(m.figures.fitPercent, 99.9);
        ASSERT_EQ(m.model.num.size(), row.model.num.size());
        ASSERT_EQ(m.model.den.size(), row.model.den.size());
        EXPECT_LT(worstCoefficientError(m.model, row.model), 1e-3);
        std::printf("%-7s fit %.6f%%  worst rel err %.2e  LM %d SRIVC %d  %.1f ms\n",
                    row.structure.label().c_str(), m.figures.fitPercent,
                    worstCoefficientError(m.model, row.model), m.iterations, m.srivcIterations,
                    m.wallMs);
    }
}

// 30 dB white output noise, 20 seeds: the estimate fits the noisy data at least as well as
// the true model (minus 0.1 point), and its reported standard deviations cover the truth.
// One test per TABLE I row, so that ctest runs them in parallel and names the structure.
class IdentNoise : public ::testing::TestWithParam<int> {};

TEST_P(IdentNoise, ThirtyDbFitAndCoverage) {
    const auto row = paperRows().at(static_cast<std::size_t>(GetParam()));
    const IdentData clean = paperStep(row.model);
    int covered = 0, total = 0;
    double worstFitGap = 1e9;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        IdentData noisy = clean;
        noisy.y = addNoise(clean.y, 30.0, seed);
        const IdentifiedModel m = estimate(noisy, row.structure);
        const double truthFit = computeFigures(noisy.y, clean.y, 0).fitPercent;
        worstFitGap = std::min(worstFitGap, m.figures.fitPercent - truthFit);
        EXPECT_GE(m.figures.fitPercent, truthFit - 0.1) << "seed " << seed;
        std::vector<double> truth(row.model.num);
        truth.insert(truth.end(), row.model.den.begin() + 1, row.model.den.end());
        std::vector<double> est(m.model.num);
        est.insert(est.end(), m.model.den.begin() + 1, m.model.den.end());
        if (row.structure.delay) {
            truth.push_back(row.model.delay);
            est.push_back(m.model.delay);
        }
        ASSERT_EQ(est.size(), m.paramStd.size());
        for (std::size_t i = 0; i < truth.size(); ++i) {
            ++total;
            if (std::fabs(est[i] - truth[i]) <= 3.0 * m.paramStd[i])
                ++covered;
        }
    }
    std::printf("%-7s 30 dB: fit - truth fit >= %+.4f points, 3-sigma coverage %d/%d\n",
                row.structure.label().c_str(), worstFitGap, covered, total);
    EXPECT_GE(covered, 0.95 * total);
}

INSTANTIATE_TEST_SUITE_P(PaperRows, IdentNoise, ::testing::Range(0, 9),
                         [](const ::testing::TestParamInfo<int>& info) {
                             std::string name =
                                 paperRows().at(std::size_t(info.param)).structure.label();
                             std::replace(name.begin(), name.end(), '+', '_');
                             return name;
                         });

// The delay is continuous: 1.37 samples is found as such, not rounded to 1.
TEST(IdentEstimator, FractionalDelayIsRecovered) {
    const double ts = 0.01;
    const TransferFunction models[] = {
        {{0.0499}, {1, 0.0373}, 1.37 * ts},
        piezo::test::eq1(1.37 * ts),
        {{8.3876e-4}, {1, 0.1161, 0.0149, 6.2622e-4}, 1.37 * ts},
        {{20.0}, {1, 6.0, 10.0}, 1.37 * ts},
    };
    for (const auto& g : models) {
        const IdentData data = paperStep(g, 30000, ts);
        const Structure s{g.poles(), g.zeros(), true};
        const IdentifiedModel m = estimate(data, s);
        EXPECT_NEAR(m.model.delay / ts, 1.37, 0.05) << g.toString();
        std::printf("%-7s delay %.5f samples (truth 1.37)\n", s.label().c_str(),
                    m.model.delay / ts);
    }
}

// Not only steps: staircase, PRBS, chirp and random excitation identify the same way.
TEST(IdentEstimator, ArbitraryExcitationsIdentifyTheSameWay) {
    const double ts = 0.01;
    const int n = 40000;
    std::mt19937 rng(11);
    std::vector<std::pair<std::string, Eigen::VectorXd>> inputs;
    Eigen::VectorXd stairs(n), prbs(n), chirp(n), random(n);
    double level = 0.0;
    for (int k = 0; k < n; ++k) {
        stairs(k) = 15000.0 + 6000.0 * std::floor(k / 8000.0);
        if (k % 1500 == 0)
            level = (rng() & 1) ? 44927.0 : 15322.0;
        prbs(k) = k < 100 ? 15322.0 : level;
        const double t = k * ts;
        chirp(k) = 30000.0 + 10000.0 * std::sin(2 * M_PI * (0.002 * t + 0.5 * 0.0002 * t * t));
        if (k % 700 == 0)
            random(k) = 15000.0 + 30000.0 * std::uniform_real_distribution<double>()(rng);
        else
            random(k) = random(k - 1);
    }
    inputs = {{"staircase", stairs}, {"prbs", prbs}, {"chirp", chirp}, {"random", random}};
    const TransferFunction truths[] = {
        piezo::test::eq1(),
        {{-0.0175, 0.0021}, {1, 0.1602, 0.0286, 0.0016}, 0.01},
    };
    for (const auto& g : truths) {
        const Structure s{g.poles(), g.zeros(), g.delay > 0.0};
        for (const auto& [name, u] : inputs) {
            IdentData d;
            d.ts = ts;
            d.u = u;
            d.y = simulate(g, u, ts, u(0)).array() + 1234.5;
            const IdentifiedModel m = estimate(d, s);
            EXPECT_GE(m.figures.fitPercent, 99.9) << name << " " << s.label();
            EXPECT_LT(worstCoefficientError(m.model, g), 1e-3)
                << name << " " << s.label() << ": " << m.model.toString();
            IdentData noisy = d;
            noisy.y = addNoise(d.y, 30.0, 99);
            const IdentifiedModel mn = estimate(noisy, s);
            EXPECT_GE(mn.figures.fitPercent, computeFigures(noisy.y, d.y, 0).fitPercent - 0.1)
                << name << " " << s.label();
        }
    }
}

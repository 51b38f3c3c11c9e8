// Residual analysis (issue 13): whiteness and independence of the input with 99% bounds,
// on synthetic residuals and on fits of a known plant.
#include "ident/estimator.h"
#include "ident/residuals.h"
#include "ident_test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace piezo::ident;
using piezo::ident::testing::addNoise;

namespace {

Eigen::VectorXd whiteNoise(int n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::VectorXd e(n);
    for (int k = 0; k < n; ++k)
        e(k) = g(rng);
    return e;
}

// A PRBS between 0 and 1 with a clock of `clock` samples, 0 for the first 50 samples.
Eigen::VectorXd prbs(int n, int clock, unsigned seed) {
    std::mt19937 rng(seed);
    Eigen::VectorXd u(n);
    double level = 0.0;
    for (int k = 0; k < n; ++k) {
        if (k >= 50 && k % clock == 0)
            level = (rng() & 1) ? 1.0 : 0.0;
        u(k) = level;
    }
    return u;
}

}  // namespace

TEST(IdentResiduals, ChiSquareQuantiles) {
    // Tabulated 99% points: chi2(1) 6.635, chi2(10) 23.209, chi2(25) 44.314, chi2(26) 45.642.
    EXPECT_NEAR(chiSquareQuantile99(1), 6.635, 0.01);
    EXPECT_NEAR(chiSquareQuantile99(10), 23.209, 0.05);
    EXPECT_NEAR(chiSquareQuantile99(25), 44.314, 0.05);
    EXPECT_NEAR(chiSquareQuantile99(26), 45.642, 0.05);
}

// White residuals independent of the input pass; colored or input-driven ones do not.
TEST(IdentResiduals, SyntheticResiduals) {
    const int n = 5000;
    const Eigen::VectorXd u = prbs(n, 7, 1);
    int whitePass = 0, independentPass = 0;
    for (unsigned seed = 1; seed <= 10; ++seed) {
        const ResidualAnalysis r = analyzeResiduals(whiteNoise(n, seed), u);
        ASSERT_TRUE(r.computed());
        ASSERT_EQ(r.autocorrelation.size(), 26u);
        ASSERT_EQ(r.crossCorrelation.size(), 26u);
        EXPECT_DOUBLE_EQ(r.autocorrelation[0], 1.0);
        EXPECT_NEAR(r.autoBound, 2.5758 / std::sqrt(double(n)), 1e-4);
        whitePass += r.white ? 1 : 0;
        independentPass += r.independent ? 1 : 0;
    }
    // At 1% significance, 10 white records all pass but for the rare false alarm.
    EXPECT_GE(whitePass, 9);
    EXPECT_GE(independentPass, 9);

    // Colored: e[k] = 0.3 e[k-1] + w[k].
    Eigen::VectorXd w = whiteNoise(n, 77), ar(n);
    ar(0) = w(0);
    for (int k = 1; k < n; ++k)
        ar(k) = 0.3 * ar(k - 1) + w(k);
    const ResidualAnalysis colored = analyzeResiduals(ar, u);
    EXPECT_FALSE(colored.white) << colored.whiteStatistic << " vs " << colored.whiteLimit;
    EXPECT_GT(colored.autoOutside, 0);

    // White, but with a trace of the input 4 samples earlier left in it.
    Eigen::VectorXd leak = whiteNoise(n, 78);
    for (int k = 4; k < n; ++k)
        leak(k) += 0.3 * (u(k - 4) - 0.5);
    const ResidualAnalysis dependent = analyzeResiduals(leak, u);
    EXPECT_TRUE(dependent.white);
    EXPECT_FALSE(dependent.independent)
        << dependent.independenceStatistic << " vs " << dependent.independenceLimit;
    EXPECT_GT(std::fabs(dependent.crossCorrelation[4]), dependent.crossBound);
}

// The check: a 1-pole fit of a 2-pole plant is flagged as not white; the true
// structure passes at 30 dB SNR (white and independent of the input), on every seed.
TEST(IdentResiduals, UnderModelledFitIsFlaggedTrueStructurePasses) {
    const TransferFunction g{{0.8}, {1.0, 0.6, 0.16}, 0.0};  // wn 0.4 rad/s, zeta 0.75
    const double ts = 0.1;
    for (unsigned seed = 1; seed <= 5; ++seed) {
        IdentData d;
        d.ts = ts;
        d.u = prbs(5000, 40, seed);
        d.y = addNoise(simulate(g, d.u, ts, 0.0), 30.0, seed + 100);
        const IdentifiedModel under = estimate(d, Structure{1, 0, false});
        const IdentifiedModel truth = estimate(d, Structure{2, 0, false});
        std::printf(
            "seed %u: 1p0z fit %.2f%% Q %.1f (limit %.1f) white %d; 2p0z fit %.2f%% Q "
            "%.1f white %d, S %.1f (limit %.1f, %d dof) independent %d\n",
            seed, under.figures.fitPercent, under.residuals.whiteStatistic,
            under.residuals.whiteLimit, under.residuals.white, truth.figures.fitPercent,
            truth.residuals.whiteStatistic, truth.residuals.white,
            truth.residuals.independenceStatistic, truth.residuals.independenceLimit,
            truth.residuals.independenceDof, truth.residuals.independent);
        EXPECT_FALSE(under.residuals.white) << "seed " << seed;
        EXPECT_TRUE(truth.residuals.white) << "seed " << seed;
        EXPECT_TRUE(truth.residuals.independent) << "seed " << seed;
        EXPECT_GT(under.residuals.autoOutside, 10);
    }
}

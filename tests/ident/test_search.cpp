// The multi-start output-error search and the handling of unstable fits (issue 13).
#include "ident/estimator.h"
#include "ident/model_table.h"
#include "ident_test_data.h"
#include "math/polynomial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

using namespace piezo::ident;
using piezo::ident::testing::addNoise;

namespace {

// Two lightly damped modes, as a sum of second-order terms: 80 rad/s (zeta 0.01) with the
// larger static gain, and 300 rad/s (zeta 0.005, 0.8 of it) with the sharper peak. A
// 2-pole fit must describe one of them; the single SVF -> SRIVC start locks onto the
// 80 rad/s mode at a fit of 7-17%, the better basin is the 300 rad/s one.
TransferFunction twoModes() {
    const double w1 = 80.0, z1 = 0.01, w2 = 300.0, z2 = 0.005, r = 0.8;
    const std::vector<double> a1{1.0, 2.0 * z1 * w1, w1 * w1}, a2{1.0, 2.0 * z2 * w2, w2 * w2};
    TransferFunction g;
    // w1^2 a2 + r w2^2 a1 over a1 a2.
    g.num = {0.0, 0.0, 0.0};
    for (int i = 0; i < 3; ++i)
        g.num[std::size_t(i)] = w1 * w1 * a2[std::size_t(i)] + r * w2 * w2 * a1[std::size_t(i)];
    g.den.assign(5, 0.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            g.den[std::size_t(i + j)] += a1[std::size_t(i)] * a2[std::size_t(j)];
    return g;
}

// 0.1 s at rest, then a PRBS of +/-1 with a clock of 3 samples, 2 ms sampling, 12 s.
IdentData twoModeRecord(unsigned seed, double snrDb) {
    const double ts = 0.002;
    const int n = 6000;
    std::mt19937 rng(seed);
    Eigen::VectorXd u(n);
    double level = 0.0;
    for (int k = 0; k < n; ++k) {
        if (k >= 50 && k % 3 == 0)
            level = (rng() & 1) ? 1.0 : -1.0;
        u(k) = level;
    }
    IdentData d;
    d.ts = ts;
    d.u = u;
    const Eigen::VectorXd clean = simulate(twoModes(), u, ts, 0.0);
    d.y = addNoise(clean, snrDb, seed + 1000);
    return d;
}

// A random stable two-pole denominator: a pair with log-uniform frequency in
// [5, 2000] rad/s and damping in [0.005, 1], or two real poles in that band.
TransferFunction randomStart(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    auto logUni = [&](double lo, double hi) { return lo * std::pow(hi / lo, uni(rng)); };
    std::vector<std::complex<double>> roots;
    if (uni(rng) < 0.7) {
        const double w = logUni(5.0, 2000.0), z = logUni(0.005, 1.0);
        const std::complex<double> r(-z * w, w * std::sqrt(std::max(0.0, 1.0 - z * z)));
        roots = {r, std::conj(r)};
    } else {
        roots = {{-logUni(5.0, 2000.0), 0.0}, {-logUni(5.0, 2000.0), 0.0}};
    }
    TransferFunction g;
    g.den = piezo::math::polynomialFromRoots(roots);
    g.num = {0.0, 1.0};
    return g;
}

}  // namespace

// The second record: a 2p1z fit of the two-mode plant. The default multi-start
// search reaches at least the best of 20 random-start output-error runs made here, for
// every one of 10 seeds (PRBS and noise), at 20 to 40 dB.
TEST(IdentMultiStart, TwoModePlantReachesTheBestOfTwentyRandomStarts) {
    const Structure s{2, 1, false};
    int singleWorse = 0;
    for (unsigned seed = 1; seed <= 10; ++seed) {
        const double snr = 20.0 + 20.0 * (seed - 1) / 9.0;
        const IdentData d = twoModeRecord(seed, snr);
        const IdentifiedModel m = estimate(d, s);
        EstimationOptions one;
        one.starts = 1;
        const IdentifiedModel single = estimate(d, s, one);
        std::mt19937_64 rng(seed * 7919);
        double bestRandom = -1e9;
        for (int r = 0; r < 20; ++r) {
            const IdentifiedModel x = refine(d, s, randomStart(rng));
            bestRandom = std::max(bestRandom, x.figures.fitPercent);
        }
        double wPeak = 0.0;
        for (const auto& p : m.model.poleValues())
            wPeak = std::max(wPeak, std::abs(p));
        std::printf(
            "seed %2u, %.1f dB: multi-start fit %.2f%% (%d/%d converged, %d at best, "
            "|pole| %.1f rad/s), one start %.2f%%, best of 20 random %.2f%%\n",
            seed, snr, m.figures.fitPercent, m.startsConverged, m.starts, m.startsAtBest, wPeak,
            single.figures.fitPercent, bestRandom);
        EXPECT_GE(m.figures.fitPercent, bestRandom - 0.01) << "seed " << seed;
        EXPECT_EQ(m.starts, 8);
        EXPECT_GE(m.startsConverged, 1);
        EXPECT_TRUE(m.stable);
        singleWorse += single.figures.fitPercent < m.figures.fitPercent - 1.0 ? 1 : 0;
    }
    std::printf("one start was more than a point worse on %d of 10 seeds\n", singleWorse);
    // The record does defeat a single start (otherwise this test would prove nothing).
    EXPECT_GT(singleWorse, 0);
}

// The number of starts is an option: 1 reproduces the single SVF -> SRIVC start, and it
// is refused below 1 with the value named.
TEST(IdentMultiStart, StartsOption) {
    const IdentData d = twoModeRecord(3, 30.0);
    EstimationOptions o;
    o.starts = 1;
    EXPECT_EQ(estimate(d, Structure{2, 1, false}, o).starts, 1);
    o.starts = 3;
    EXPECT_LE(estimate(d, Structure{2, 1, false}, o).starts, 3);
    o.starts = 0;
    try {
        estimate(d, Structure{2, 1, false}, o);
        ADD_FAILURE() << "0 starts must be refused";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("at least 1, not 0"), std::string::npos) << e.what();
    }
}

namespace {

// Closed-loop data around an unstable plant 1/((s - 0.05)(s + 2)) with u = 3 (r - y): the
// output-error optimum for u -> y is the unstable plant itself. (The simulation error of a
// strongly unstable model over a long record is too ill-conditioned for any output-error
// search; a slow unstable pole, like a drifting integrator's, is what such data shows.)
IdentData closedLoopRecord() {
    const TransferFunction g{{1.0}, {1.0, 1.95, -0.1}, 0.0};
    const double ts = 0.01;
    const int n = 3000;
    ZohSimulator plant(g, ts);
    plant.reset(0.0);
    std::mt19937 rng(5);
    double r = 0.0;
    IdentData d;
    d.ts = ts;
    d.u.resize(n);
    d.y.resize(n);
    for (int k = 0; k < n; ++k) {
        if (k >= 20 && k % 40 == 0)
            r = (rng() & 1) ? 1.0 : -1.0;
        d.y(k) = plant.output();
        d.u(k) = 3.0 * (r - d.y(k));
        plant.step(d.u(k));
    }
    return d;
}

}  // namespace

// An unstable fit is never recommended; by default the best stable fit is kept instead,
// and allowUnstable keeps the unstable one in the table, flagged.
TEST(IdentUnstable, ClosedLoopAroundAnUnstablePlant) {
    const IdentData d = closedLoopRecord();
    const Structure s{2, 0, false};
    EstimationOptions keep;
    keep.allowUnstable = true;
    const IdentifiedModel unstable = estimate(d, s, keep);
    const IdentifiedModel stable = estimate(d, s);
    std::printf("closed loop: allowUnstable %s fit %.4f%%; default %s fit %.2f%%\n",
                unstable.model.toString().c_str(), unstable.figures.fitPercent,
                stable.model.toString().c_str(), stable.figures.fitPercent);
    EXPECT_FALSE(unstable.stable);
    EXPECT_GE(unstable.figures.fitPercent, 99.9);
    EXPECT_NEAR(unstable.model.den[2], -0.1, 1e-4);
    EXPECT_TRUE(stable.stable);
    EXPECT_LT(stable.figures.fitPercent, unstable.figures.fitPercent);

    TableOptions to;
    to.estimation.allowUnstable = true;
    const ModelTable t = identifyTable(d, *parseStructures("1:0,2:0", nullptr), to);
    ASSERT_EQ(t.models.size(), 2u);
    EXPECT_FALSE(t.models[1].stable);
    EXPECT_NE(t.recommended, 1) << t.reason;
    EXPECT_TRUE(t.recommended < 0 || t.models[std::size_t(t.recommended)].stable) << t.reason;
    EXPECT_TRUE(t.reason.find("unstable model") != std::string::npos ||
                t.reason.find("No identified model is stable") != std::string::npos)
        << t.reason;
    const ModelTable def = identifyTable(d, *parseStructures("1:0,2:0", nullptr));
    for (const auto& m : def.models)
        EXPECT_TRUE(m.stable) << m.structure.label();
}

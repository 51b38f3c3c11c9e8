// Step, impulse and frequency responses and the exact ZOH conversions c2d / d2c.
#include "ident/lti.h"
#include "support/paper_models.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace piezo::ident;

namespace {
const TransferFunction kPaper = piezo::test::eq1();
}

TEST(IdentLti, ImpulseIsTheDerivativeOfTheStep) {
    TransferFunction g{{8.3876e-4}, {1, 0.1161, 0.0149, 6.2622e-4}, 0.0137};
    const double ts = 0.01;
    const Eigen::VectorXd s = stepResponse(g, ts, 20001);
    const Eigen::VectorXd h = impulseResponse(g, ts, 20001);
    EXPECT_EQ(h(0), 0.0);
    EXPECT_EQ(h(1), 0.0);  // before the 1.37-sample delay
    for (int k = 100; k < 20000; k += 997)
        EXPECT_NEAR((s(k + 1) - s(k - 1)) / (2 * ts), h(k), 1e-7) << k;
    EXPECT_NEAR(s(20000) / g.dcGain(), 1.0, 2e-3);  // nearly settled after 200 s
}

TEST(IdentLti, BodeOfTheChosenModel) {
    const auto pts = bode(kPaper, logFrequencies(1e-4, 10.0, 200));
    ASSERT_EQ(pts.size(), 200u);
    EXPECT_NEAR(pts.front().magnitudeDb, 20 * std::log10(1.32267), 1e-3);
    EXPECT_NEAR(pts.front().phaseDeg, 0.0, 1.0);
    // A right-half-plane zero over two stable poles: the phase ends at -270 degrees and
    // the gain at 0.024 / omega.
    EXPECT_NEAR(pts.back().phaseDeg, -270.0, 1.0);
    EXPECT_NEAR(pts.back().magnitudeDb, 20 * std::log10(0.024 / 10.0), 0.01);
    for (std::size_t i = 1; i < pts.size(); ++i)
        EXPECT_LT(std::fabs(pts[i].phaseDeg - pts[i - 1].phaseDeg), 30.0);
}

// The identification page's grid and step length: two decades beyond every model's poles,
// ten of the slowest time constants plus the delay.
TEST(IdentLti, ModelFrequenciesSpanTheModelsPolesAndTheStepHorizonTheirSlowestDecay) {
    const TransferFunction fast{{10.0}, {1.0, 10.0}, 0.0};  // pole at -10
    const auto w = modelFrequencies({&kPaper, &fast}, 300);
    ASSERT_EQ(w.size(), 300u);
    double lo = 1e300, hi = 0;
    for (const auto& p : kPaper.poleValues()) {
        lo = std::min(lo, std::abs(p));
        hi = std::max(hi, std::abs(p));
    }
    EXPECT_NEAR(w.front(), lo / 100, 1e-12 * lo);
    EXPECT_NEAR(w.back(), 10.0 * 100, 1e-9);
    const TransferFunction gain{{2.0}, {1.0}, 0.0};
    const auto none = modelFrequencies({&gain}, 5);
    EXPECT_NEAR(none.front(), 1e-4, 1e-16);
    EXPECT_NEAR(none.back(), 10.0, 1e-12);

    EXPECT_NEAR(stepHorizon(fast), 1.0, 1e-12);
    TransferFunction delayed = fast;
    delayed.delay = 0.5;
    EXPECT_NEAR(stepHorizon(delayed), 1.5, 1e-12);
    EXPECT_NEAR(stepHorizon(gain), 100.0, 1e-12);
    const TransferFunction unstable{{1.0}, {1.0, -1.0}, 0.0};
    EXPECT_NEAR(stepHorizon(unstable), 100.0, 1e-12);
}

TEST(IdentLti, C2dMatchesTheSimulatorAndD2cInvertsIt) {
    const double ts = 0.01;
    for (double delaySamples : {0.0, 2.0, 1.37}) {
        TransferFunction g = kPaper;
        g.delay = delaySamples * ts;
        const DiscreteTransferFunction h = c2d(g, ts);
        EXPECT_DOUBLE_EQ(h.den[0], 1.0);
        // Run the difference equation on a step and compare with the exact simulator.
        const int n = 3000;
        Eigen::VectorXd u = Eigen::VectorXd::Ones(n);
        const Eigen::VectorXd y = simulate(g, u, ts);
        Eigen::VectorXd yd = Eigen::VectorXd::Zero(n);
        for (int k = 0; k < n; ++k) {
            double acc = 0.0;
            for (std::size_t i = 0; i < h.num.size(); ++i)
                if (k - int(i) >= 0)
                    acc += h.num[i] * u(k - int(i));
            for (std::size_t i = 1; i < h.den.size(); ++i)
                if (k - int(i) >= 0)
                    acc -= h.den[i] * yd(k - int(i));
            yd(k) = acc;
        }
        EXPECT_LT((y - yd).cwiseAbs().maxCoeff(), 1e-9) << delaySamples;
        if (delaySamples == 1.37) {
            EXPECT_THROW(d2c(h), std::invalid_argument);
            continue;
        }
        const TransferFunction back = d2c(h);
        ASSERT_EQ(back.num.size(), g.num.size());
        ASSERT_EQ(back.den.size(), g.den.size());
        for (std::size_t i = 0; i < g.num.size(); ++i)
            EXPECT_NEAR(back.num[i] / g.num[i], 1.0, 1e-6);
        for (std::size_t i = 1; i < g.den.size(); ++i)
            EXPECT_NEAR(back.den[i] / g.den[i], 1.0, 1e-6);
        EXPECT_NEAR(back.delay, g.delay, 1e-15);
    }
    EXPECT_THROW(d2c(DiscreteTransferFunction{{0.0, 1.0}, {1.0, 0.5}, 0.01}),
                 std::invalid_argument);
}

// Margins, sensitivity peak, stability and Bode data against analytic values.
#include "control/loop_analysis.h"
#include "support/paper_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace piezo;
using namespace piezo::control;

namespace {

constexpr double kPi = 3.14159265358979323846;

PidGains proportional(double kp) {
    PidGains g;
    g.kp = kp;
    return g;
}

const ident::TransferFunction kThirdOrder{{1.0}, {1.0, 3.0, 3.0, 1.0}, 0.0};  // 1/(s+1)^3

}  // namespace

TEST(LoopMargins, ThirdOrderLagUnderProportionalControl) {
    // L = 2/(s+1)^3: -180 deg at sqrt(3) where |L| = 2/8, and |L| = 1 at
    // w = sqrt(2^(2/3) - 1).
    const LoopMargins m = loopMargins(kThirdOrder, proportional(2.0));
    EXPECT_NEAR(m.gainMarginDb, 20 * std::log10(4.0), 1e-6);
    EXPECT_NEAR(m.phaseCrossoverRadS, std::sqrt(3.0), 1e-6);
    const double wc = std::sqrt(std::pow(2.0, 2.0 / 3.0) - 1);
    EXPECT_NEAR(m.crossoverRadS, wc, 1e-6);
    EXPECT_NEAR(m.phaseMarginDeg, 180 - 3 * std::atan(wc) * 180 / kPi, 1e-6);
    // Ms by brute force on the analytic loop.
    double ms = 0;
    for (double w = 1e-3; w < 100; w *= 1.00001)
        ms = std::max(ms, 1 / std::abs(1.0 + 2.0 / std::pow(std::complex<double>(1, w), 3)));
    EXPECT_NEAR(m.ms, ms, 1e-6 * ms);
    EXPECT_TRUE(m.stable);
}

TEST(LoopMargins, IntegratorWithDelay) {
    // L = 2 e^{-0.1 s} / s: wc = 2, PM = 90 - 0.2 rad; -180 deg at w = pi / 0.2.
    const LoopMargins m = loopMargins({{1.0}, {1.0, 0.0}, 0.1}, proportional(2.0));
    EXPECT_NEAR(m.crossoverRadS, 2.0, 1e-6);
    EXPECT_NEAR(m.phaseMarginDeg, 90 - 0.2 * 180 / kPi, 1e-6);
    EXPECT_NEAR(m.phaseCrossoverRadS, kPi / 0.2, 1e-6);
    EXPECT_NEAR(m.gainMarginDb, 20 * std::log10(kPi / 0.2 / 2.0), 1e-6);
    EXPECT_TRUE(m.stable);
}

TEST(LoopMargins, StabilityFlipsAtTheGainMargin) {
    // 1/(s+1)^3 loses stability at kp = 8 (GM of kp = 1 is 8).
    EXPECT_TRUE(closedLoopStable(kThirdOrder, proportional(7.9)));
    EXPECT_FALSE(closedLoopStable(kThirdOrder, proportional(8.1)));
    // With a delay, through the Pade approximant: 1/s e^{-0.1 s} is stable for
    // kp < pi / 0.2.
    EXPECT_TRUE(closedLoopStable({{1.0}, {1.0, 0.0}, 0.1}, proportional(15.0)));
    EXPECT_FALSE(closedLoopStable({{1.0}, {1.0, 0.0}, 0.1}, proportional(16.5)));
}

TEST(LoopMargins, PaperLoopOnEq1) {
    PidGains k;
    k.kp = 0.25;
    k.ki = 0.005;
    k.kd = 1;
    const LoopMargins m = loopMargins(piezo::test::eq1(), k);
    EXPECT_TRUE(m.stable);
    EXPECT_NEAR(m.ms, 1.83, 0.01);
}

TEST(LoopBode, DataCrossesZeroDbAtTheCrossover) {
    const auto bode = loopBode(kThirdOrder, proportional(2.0), 2000);
    const LoopMargins m = loopMargins(kThirdOrder, proportional(2.0));
    for (std::size_t i = 1; i < bode.size(); ++i) {
        EXPECT_LT(std::abs(bode[i].phaseDeg - bode[i - 1].phaseDeg), 10.0);  // unwrapped
        if ((bode[i - 1].magnitudeDb > 0) != (bode[i].magnitudeDb > 0)) {
            EXPECT_LE(bode[i - 1].omega, m.crossoverRadS);
            EXPECT_GE(bode[i].omega, m.crossoverRadS);
        }
    }
    // Against the analytic loop at the first and last frequency.
    for (const BodePoint& p : {bode.front(), bode.back()}) {
        const std::complex<double> l = 2.0 / std::pow(std::complex<double>(1, p.omega), 3);
        EXPECT_NEAR(p.phaseDeg, -3 * std::atan(p.omega) * 180 / kPi, 1e-9);
        EXPECT_NEAR(p.magnitudeDb, 20 * std::log10(std::abs(l)), 1e-9);
        EXPECT_NEAR(p.sensitivityDb, 20 * std::log10(std::abs(1.0 / (1.0 + l))), 1e-9);
        EXPECT_NEAR(p.complementaryDb, 20 * std::log10(std::abs(l / (1.0 + l))), 1e-9);
    }
}

TEST(ClosedLoopTransferFunction, IntegralActionGivesUnitDcGain) {
    PidGains k;
    k.kp = 0.25;
    k.ki = 0.005;
    k.kd = 1;
    k.c = 1;
    const auto t = closedLoopTransferFunction(piezo::test::eq1(), k);
    EXPECT_NEAR(t.dcGain(), 1.0, 1e-12);
    EXPECT_EQ(t.poles(), 4);
}

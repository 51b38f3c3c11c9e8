// Tuning on eq. (1): the paper's baseline, the interpretation of its gains, and the
// automatic designs against the target.
#include "control/tuning.h"
#include "support/paper_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

using namespace piezo;
using namespace piezo::control;

namespace {

const ident::TransferFunction kEq1 = piezo::test::eq1();

void print(const char* what, const TuningResult& r) {
    std::cout << what << ": kp " << r.gains.kp << " ki " << r.gains.ki << " kd " << r.gains.kd
              << " n " << r.gains.n << " | settle " << r.step.settlingTime << " s, overshoot "
              << r.step.overshootPercent << " %, undershoot " << r.step.undershootPercent
              << " %, Ms " << r.margins.ms << ", PM " << r.margins.phaseMarginDeg << " deg\n";
}

}  // namespace

TEST(Tuning, PaperGainsGiveThePapersClosedLoopShape) {
    const TuningResult r = tunePid(kEq1, TuningMethod::Paper);
    print("paper", r);
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(r.margins.stable);
    EXPECT_NEAR(r.step.overshootPercent, 2.2, 0.3);
    EXPECT_NEAR(r.step.undershootPercent, 10.2, 1.0);  // the RHP zero's dip
    EXPECT_NEAR(r.step.settlingTime, 517, 10);
    EXPECT_NEAR(r.margins.ms, 1.83, 0.01);
}

TEST(Tuning, OnlyTheParallelFormInSecondsReproducesThePaper) {
    // The same three numbers read as the ideal form kp (1 + 1/(Ti s) + Td s) with Ti = 0.005
    // and Td = 1, or with time in 10 ms samples, give loops that are not the paper's.
    auto settleAndMs = [](const PidGains& k) {
        TuningResult r;
        predict(kEq1, k, 0.01, &r);
        return r;
    };
    PidGains ideal = paperGains();
    ideal.ki = 0.25 / 0.005;
    ideal.kd = 0.25 * 1.0;
    PidGains perSample = paperGains();
    perSample.ki = 0.005 / 0.01;
    perSample.kd = 1.0 * 0.01;
    EXPECT_FALSE(settleAndMs(ideal).margins.stable);
    EXPECT_FALSE(settleAndMs(perSample).margins.stable);
    // Derivative on the measurement (c = 0) keeps the margins but not the overshoot.
    PidGains onMeasurement = paperGains();
    onMeasurement.c = 0;
    const TuningResult m = settleAndMs(onMeasurement);
    EXPECT_NEAR(m.margins.ms, 1.83, 0.01);
    EXPECT_NEAR(m.step.overshootPercent, 3.2, 0.3);
}

TEST(Tuning, DefaultItaeDesignMeetsTheTargetAndBeatsThePaper) {
    const TuningResult r = tunePid(kEq1, TuningMethod::Itae);
    const TuningResult paper = tunePid(kEq1, TuningMethod::Paper);
    print("itae", r);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.margins.stable);
    // The target: 1.5x faster than the paper's 517 s, overshoot <= 5 %, Ms <= 1.83.
    EXPECT_LE(r.step.settlingTime, 345.0);
    EXPECT_LE(r.step.overshootPercent, 5.0);
    EXPECT_LE(r.margins.ms, 1.83);
    // The default bounds the RHP zero's dip to the paper's own: no deeper inverse
    // response, a gentler input and more robustness than the paper's gains.
    EXPECT_LE(r.step.undershootPercent, paper.step.undershootPercent);
    EXPECT_LT(r.step.overshootPercent, paper.step.overshootPercent);
    EXPECT_LT(r.margins.ms, paper.margins.ms);
    EXPECT_GT(r.margins.gainMarginDb, paper.margins.gainMarginDb);
    EXPECT_LT(r.step.itae, paper.step.itae);
    EXPECT_LT(r.step.peakU, paper.step.peakU);
}

TEST(Tuning, ItaeWithoutTheUndershootBoundTradesADeepDipForSpeed) {
    TuningOptions o;
    o.maxUndershootPercent = std::numeric_limits<double>::infinity();
    o.maxMs = 1.8;
    const TuningResult r = tunePid(kEq1, TuningMethod::Itae, o);
    const TuningResult bounded = tunePid(kEq1, TuningMethod::Itae);
    print("itae, undershoot unbounded, Ms <= 1.8", r);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(bounded.ok) << bounded.error;
    EXPECT_LE(r.margins.ms, 1.8);
    EXPECT_LT(r.step.settlingTime, 0.7 * bounded.step.settlingTime);
    EXPECT_GT(r.step.undershootPercent, 3.0 * bounded.step.undershootPercent);
}

TEST(Tuning, PhaseMarginDesignHoldsItsMargins) {
    const TuningResult r = tunePid(kEq1, TuningMethod::PhaseMargin);
    print("pm", r);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.margins.phaseMarginDeg, 59.5);
    EXPECT_LE(r.margins.ms, 1.8);
    // A lightly damped 1 kHz resonance sampled at 10 kHz: still a stable design.
    const double wn = 2 * 3.14159265358979 * 1000;
    TuningOptions fast;
    fast.ts = 1e-4;
    const TuningResult s =
        tunePid({{wn * wn}, {1, 2 * 0.05 * wn, wn * wn}, 0.0}, TuningMethod::PhaseMargin, fast);
    ASSERT_TRUE(s.ok) << s.error;
    EXPECT_TRUE(s.margins.stable);
    EXPECT_LE(s.margins.ms, 1.8);
}

TEST(Tuning, SimcFollowsItsRulesOnAFirstOrderPlusDelayPlant) {
    const ident::TransferFunction g{{0.4}, {1.0, 0.2}, 1.0};  // 2 e^{-s} / (5 s + 1)
    const Fopdt f = fitFopdt(g);
    EXPECT_NEAR(f.gain, 2.0, 1e-9);
    EXPECT_NEAR(f.timeConstant, 5.0, 0.05);
    EXPECT_NEAR(f.delay, 1.0, 0.02);
    const TuningResult r = tunePid(g, TuningMethod::Simc);
    ASSERT_TRUE(r.ok) << r.error;
    // tau_c = theta: kc = tau / (K 2 theta) = 1.25, Ti = min(tau, 8 theta) = 5.
    EXPECT_NEAR(r.gains.kp, 1.25, 0.02);
    EXPECT_NEAR(r.gains.ki, 0.25, 0.005);
    EXPECT_EQ(r.gains.kd, 0.0);
    EXPECT_TRUE(r.margins.stable);
}

TEST(Tuning, MethodNamesRoundTrip) {
    for (TuningMethod m :
         {TuningMethod::Paper, TuningMethod::PhaseMargin, TuningMethod::Itae, TuningMethod::Simc}) {
        TuningMethod back{};
        ASSERT_TRUE(parseTuningMethod(tuningMethodName(m), &back));
        EXPECT_EQ(back, m);
    }
    TuningMethod x{};
    EXPECT_FALSE(parseTuningMethod("ziegler", &x));
}

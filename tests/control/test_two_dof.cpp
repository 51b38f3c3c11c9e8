// The limit a right-half-plane zero sets, the reference path beside the Pid, and the
// two-degree-of-freedom design on eq. (1) against that limit and the 1-DOF ITAE design.
#include "control/closed_loop.h"
#include "control/linear_program.h"
#include "control/performance_limits.h"
#include "control/reference_shaper.h"
#include "control/tuning.h"
#include "support/paper_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace piezo;
using namespace piezo::control;

namespace {

const ident::TransferFunction kEq1 = piezo::test::eq1();

void print(const char* what, const TuningResult& r) {
    std::cout << what << ": kp " << r.gains.kp << " ki " << r.gains.ki << " kd " << r.gains.kd
              << " n " << r.gains.n << " | settle " << r.step.settlingTime << " s, overshoot "
              << r.step.overshootPercent << " %, undershoot " << r.step.undershootPercent
              << " %, peak u " << r.step.peakU << ", Ms " << r.margins.ms << ", limit "
              << r.limit.settlingTime << " s | load step: peak " << r.disturbance.peakPercent
              << " %, recovery " << r.disturbance.recoveryTime << " s, IAE " << r.disturbance.iae
              << " | " << r.note << "\n";
}

}  // namespace

TEST(PerformanceLimits, BoundIsTheClosedFormAndItsInverse) {
    const double z = 5.7117e-4 / 0.024;
    EXPECT_NEAR(smallestRhpRealZero(kEq1), z, 1e-12);
    // The figures: 10.2 % -> about 99 s, 20 % -> about 75 s.
    EXPECT_NEAR(settlingTimeBound(z, 0.102), std::log(1 + 0.98 / 0.102) / z, 1e-9);
    EXPECT_NEAR(settlingTimeBound(z, 0.102), 99.2, 0.1);
    EXPECT_NEAR(settlingTimeBound(z, 0.20), 74.6, 0.1);
    for (double ts : {10.0, 99.0, 300.0})
        EXPECT_NEAR(undershootBound(z, settlingTimeBound(z, undershootBound(z, ts))),
                    undershootBound(z, ts), 1e-12);
    EXPECT_NEAR(undershootBound(z, 99.2), 0.98 / (std::exp(z * 99.2) - 1), 1e-15);
    // No zero, no bound.
    const ident::TransferFunction minimumPhase{{1, 2}, {1, 3, 2}, 0.0};
    EXPECT_TRUE(std::isnan(smallestRhpRealZero(minimumPhase)));
    EXPECT_EQ(undershootBound(smallestRhpRealZero(minimumPhase), 1.0), 0.0);
    EXPECT_EQ(settlingLimit(minimumPhase, 10).settlingTime, 0.0);
    // The smallest of two RHP zeros: (s - 1)(s - 3).
    const ident::TransferFunction two{{1, -4, 3}, {1, 6, 11, 6}, 0.0};
    EXPECT_NEAR(smallestRhpRealZero(two), 1.0, 1e-9);
}

// G = (1 - s/z) / (tau s + 1) under the PI ki = 1 / (1/p + 1/z), kp = tau ki gives exactly
// T = (1 - s/z) / (1 + s/p): y(t) = 1 - (1 + p/z) e^{-p t}, an undershoot of p/z at t = 0+
// and 2 % settling at ln((1 + p/z) / 0.02) / p. The bound from the model's zero is the
// closed form with that z, the simulated loop shows the closed-form response (the plant
// gets a pole far faster than the loop so that the ZOH simulation can run it), and the
// closed form respects the bound for every p.
TEST(PerformanceLimits, FirstOrderPlantWithARhpZeroMeetsTheClosedForm) {
    const double z = 0.5, tau = 2.0;
    const ident::TransferFunction first{{-1.0 / (z * tau), 1.0 / tau}, {1.0, 1.0 / tau}, 0.0};
    EXPECT_NEAR(smallestRhpRealZero(first), z, 1e-12);
    for (double ts : {1.0, 5.0, 20.0})
        EXPECT_NEAR(undershootBound(smallestRhpRealZero(first), ts),
                    0.98 / (std::exp(z * ts) - 1.0), 1e-12);
    for (double p : {0.05, 0.2, 0.5, 1.0, 2.0}) {
        // The extra pole, for the ZOH simulation: the loop's fast mode it adds decays at
        // z / ((z + p) eps); it must be done before the slow mode (p) has risen by a
        // visible part of the dip p/z, i.e. eps << z / (z + p)^2.
        const double eps = 1e-3 * z / ((z + p) * (z + p));
        const ident::TransferFunction g{{-1.0 / (z * tau * eps), 1.0 / (tau * eps)},
                                        {1.0, 1.0 / tau + 1.0 / eps, 1.0 / (tau * eps)},
                                        0.0};
        const double ki = 1.0 / (1.0 / p + 1.0 / z);
        PidGains c;
        c.kp = tau * ki;
        c.ki = ki;
        c.kd = 0;
        c.b = 1;
        c.c = 1;
        LoopOptions o;
        o.ts = eps / 10.0;
        o.duration = 12.0 / p;
        const StepMetrics m = stepMetrics(simulateClosedLoop(g, c, o));
        const double undershoot = p / z, settle = std::log((1 + p / z) / 0.02) / p;
        EXPECT_NEAR(m.undershootPercent / 100.0, undershoot, 0.01 * undershoot) << p;
        EXPECT_NEAR(m.settlingTime, settle, 2e-3 * settle) << p;
        // The closed form obeys the bound, strictly.
        EXPECT_GT(undershoot, undershootBound(z, settle)) << p;
        EXPECT_GT(settle, settlingTimeBound(z, undershoot)) << p;
        EXPECT_GE(m.undershootPercent / 100.0, undershootBound(z, m.settlingTime)) << p;
    }
}

TEST(LinearProgram, SolvesSmallProblemsAndSaysWhenItCannot) {
    // max x + y st x + 2y <= 4, 3x + y <= 6 -> (1.6, 1.2)
    Eigen::MatrixXd a(2, 2);
    a << 1, 2, 3, 1;
    Eigen::VectorXd b(2), c(2);
    b << 4, 6;
    c << -1, -1;
    auto r = solveLinearProgram(c, a, b);
    ASSERT_EQ(r.status, LinearProgramResult::Status::Optimal);
    EXPECT_NEAR(r.x(0), 1.6, 1e-9);
    EXPECT_NEAR(r.x(1), 1.2, 1e-9);
    // With x + y >= 1 (a negative right-hand side) and min x + 3y: (1, 0).
    Eigen::MatrixXd a2(3, 2);
    a2 << 1, 2, 3, 1, -1, -1;
    Eigen::VectorXd b2(3), c2(2);
    b2 << 4, 6, -1;
    c2 << 1, 3;
    r = solveLinearProgram(c2, a2, b2);
    ASSERT_EQ(r.status, LinearProgramResult::Status::Optimal);
    EXPECT_NEAR(r.x(0), 1.0, 1e-9);
    EXPECT_NEAR(r.x(1), 0.0, 1e-9);
    // x + y >= 5 cannot hold with x + 2y <= 4, 3x + y <= 6.
    b2(2) = -5;
    EXPECT_EQ(solveLinearProgram(c2, a2, b2).status, LinearProgramResult::Status::Infeasible);
    // min -x with only x - y <= 1: unbounded.
    Eigen::MatrixXd a3(1, 2);
    a3 << 1, -1;
    Eigen::VectorXd b3(1), c3(2);
    b3 << 1;
    c3 << -1, 0;
    EXPECT_EQ(solveLinearProgram(c3, a3, b3).status, LinearProgramResult::Status::Unbounded);
}

TEST(ReferenceShaper, OffIsAPassThroughAndOnStartsAtRest) {
    ReferenceShaper off;
    EXPECT_FALSE(off.active());
    EXPECT_EQ(off.update(3.0).setpoint, 3.0);
    EXPECT_EQ(off.update(3.0).feedforward, 0.0);

    ReferenceFilter f;
    f.setpoint = {{1.0}, {1.0, 1.0}, 0.0};          // 1/(s+1)
    f.feedforward = {{2.0, 1.0}, {1.0, 1.0}, 0.0};  // (2s+1)/(s+1), biproper
    f.impulses = {{0.0, 0.5}, {1.0, 0.5}};
    ReferenceShaper s(f, 0.001);
    s.reset(10.0);
    auto o = s.update(10.0);
    EXPECT_EQ(o.setpoint, 10.0);
    EXPECT_EQ(o.feedforward, 0.0);
    // A unit step: the shaped input is 0.5 for 1 s, then 1.
    o = s.update(11.0);
    EXPECT_NEAR(o.setpoint, 10.0, 1e-12);    // strictly proper: moves from the next sample
    EXPECT_NEAR(o.feedforward, 1.0, 1e-12);  // direct term 2 x 0.5
    double t = 0;
    for (int k = 1; k <= 999; ++k) {
        o = s.update(11.0);
        t = k * 0.001;
    }
    EXPECT_NEAR(o.setpoint, 10.0 + 0.5 * (1 - std::exp(-t)), 1e-9);
    EXPECT_NEAR(o.feedforward, 0.5 * (1 + std::exp(-t)), 1e-9);
    for (int k = 0; k < 20000; ++k)
        o = s.update(11.0);
    EXPECT_NEAR(o.setpoint, 11.0, 1e-6);
    EXPECT_NEAR(o.feedforward, 1.0, 1e-6);

    // Refused: amplitudes not summing to 1, an unstable filter, a DC gain other than 1.
    ReferenceFilter bad = f;
    bad.impulses[1].amplitude = 0.6;
    EXPECT_NE(validateReferenceFilter(bad).find("sum to 1"), std::string::npos);
    bad = f;
    bad.setpoint = {{-1.0}, {1.0, -1.0}, 0.0};
    EXPECT_NE(validateReferenceFilter(bad).find("not stable"), std::string::npos);
    bad = f;
    bad.setpoint = {{2.0}, {1.0, 1.0}, 0.0};
    EXPECT_NE(validateReferenceFilter(bad).find("DC gain"), std::string::npos);
    EXPECT_THROW(ReferenceShaper(bad, 0.01), std::invalid_argument);
}

// The closed-loop experiment and simulate-pid read the shaper as T:A,T:A,...: what
// shaperImpulsesText writes comes back to the last bit, and a bad pair is named.
TEST(ReferenceShaper, ImpulsesTextRoundTripsAndABadPairIsNamed) {
    const std::vector<ShaperImpulse> impulses{{0, 1.50705622486964},
                                              {3.9692734217085457, -1.1912570978144208},
                                              {139.0, 0.68420081294477}};
    const std::string text = shaperImpulsesText(impulses);
    std::string why;
    const auto back = parseShaperImpulses(text, &why);
    ASSERT_TRUE(back) << why;
    ASSERT_EQ(back->size(), impulses.size());
    for (std::size_t i = 0; i < impulses.size(); ++i) {
        EXPECT_EQ((*back)[i].time, impulses[i].time);
        EXPECT_EQ((*back)[i].amplitude, impulses[i].amplitude);
    }
    EXPECT_EQ(parseShaperImpulses(" 0 : 0.5 , 10:0.5 ", &why)->size(), 2u);
    EXPECT_TRUE(parseShaperImpulses("", &why)->empty());
    EXPECT_FALSE(parseShaperImpulses("0:0.5,10", &why));
    EXPECT_EQ(why, "'10' is not T:A (a time in s and an amplitude)");
    EXPECT_FALSE(parseShaperImpulses("0:0.5,x:0.5", &why));
    EXPECT_FALSE(parseShaperImpulses("0:inf", &why));
    EXPECT_EQ(lastImpulseTime({{}, {}, impulses}), 139.0);
}

TEST(ReferenceShaper, SwitchingTheReferencePathOnARunningLoopIsBumpless) {
    // The loop on eq. (1) in the middle of a step, switched to a shaper and back: the
    // output continues within rounding.
    PidGains g = paperGains();
    Pid pid(g, {-1e9, 1e9, 0}, 0.01);
    ReferenceShaper shaper;
    LinearPlant plant(kEq1, 0.01);
    plant.reset(0);
    pid.initialize(0, 0, 0);
    ReferenceFilter f;
    f.setpoint = {{0.1}, {1.0, 0.1}, 0.0};
    f.feedforward = {{0.5}, {1.0}, 0.0};
    double last = 0;
    double worst = 0;
    for (int k = 0; k < 30000; ++k) {
        if (k == 10000)
            switchReferencePath(pid, shaper, ReferenceShaper(f, 0.01), 1000.0, plant.output());
        if (k == 20000)
            switchReferencePath(pid, shaper, ReferenceShaper(), 1000.0, plant.output());
        const double u = servoUpdate(pid, shaper, 1000.0, plant.output());
        if (k == 10000 || k == 20000)
            worst = std::max(worst, std::abs(u - last));
        plant.step(u);
        last = u;
    }
    EXPECT_LT(worst, 1e-9);
}

TEST(TwoDof, SettlesEq1WithinOneAndAHalfTimesTheBound) {
    TuningOptions o;  // undershoot <= 10.2 %, overshoot <= 5 %, Ms <= 1.6, input <= 3x
    const TuningResult r = tunePid(kEq1, TuningMethod::TwoDof, o);
    print("2dof", r);
    ASSERT_TRUE(r.ok) << r.error;
    const TuningResult itae = tunePid(kEq1, TuningMethod::Itae, o);
    print("itae", itae);
    EXPECT_FALSE(r.reference.empty());
    EXPECT_NEAR(r.limit.zeroRadS, 0.0238, 1e-4);
    EXPECT_LE(r.step.undershootPercent, 10.2);
    EXPECT_LE(r.step.overshootPercent, 5.0);
    EXPECT_LE(r.margins.ms, 1.6 + 1e-3);
    EXPECT_TRUE(r.margins.stable);
    EXPECT_LE(r.step.settlingTime, 150.0);
    EXPECT_LE(r.step.settlingTime, 1.5 * settlingTimeBound(r.limit.zeroRadS, 0.102));
    EXPECT_GE(r.step.settlingTime, r.limit.settlingTime) << "beats the RHP-zero bound";
    // The feedforward stays within [0, 3] x its final value (1/K per unit step).
    EXPECT_LE(r.step.peakU, 3.0 / kEq1.dcGain() * 1.001);
    // The feedback rejects a load step no worse than the 1-DOF ITAE design's.
    EXPECT_LE(r.disturbance.iae, itae.disturbance.iae * 1.001);
    EXPECT_LE(r.margins.ms, 1.6 + 1e-3);
    // Same reference path on the simulated loop with the output limited to the input's
    // range: the design's input never needs more, so nothing changes.
    LoopOptions lo;
    lo.ts = 0.01;
    lo.duration = 600;
    lo.referenceFilter = r.reference;
    lo.limits = {0.0, 3.0 / kEq1.dcGain() * 1.01, 0};
    const StepMetrics limited = stepMetrics(simulateClosedLoop(kEq1, r.gains, lo));
    EXPECT_NEAR(limited.settlingTime, r.step.settlingTime, 0.5);
}

// No design the tuner returns beats the bound, on random second-order plants with one
// RHP zero, for every method (the bound holds for any linear controller).
TEST(TwoDof, NoDesignBeatsTheBoundOnRandomPlantsWithOneRhpZero) {
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> logU(std::log(0.3), std::log(3.0));
    std::uniform_real_distribution<double> zeta(0.3, 1.2);
    int checked = 0;
    for (int i = 0; i < 4; ++i) {
        const double wn = std::exp(logU(rng)), zr = std::exp(logU(rng)) * wn,
                     k = std::exp(logU(rng));
        const double ze = zeta(rng);
        // k (1 - s/z) wn^2 / (s^2 + 2 zeta wn s + wn^2)
        const ident::TransferFunction g{
            {-k * wn * wn / zr, k * wn * wn}, {1, 2 * ze * wn, wn * wn}, 0};
        for (TuningMethod m :
             {TuningMethod::TwoDof, TuningMethod::PhaseMargin, TuningMethod::Paper}) {
            TuningOptions o;
            o.ts = 0.002 / wn;
            const TuningResult r = tunePid(g, m, o);
            if (!r.ok || !r.margins.stable)
                continue;
            ASSERT_TRUE(std::isfinite(r.step.settlingTime)) << tuningMethodName(m);
            const double bound = undershootBound(zr, r.step.settlingTime);
            EXPECT_GE(r.step.undershootPercent / 100.0, bound * 0.99)
                << tuningMethodName(m) << " on " << g.toString();
            EXPECT_GE(r.step.settlingTime, r.limit.settlingTime * 0.99);
            if (m == TuningMethod::TwoDof) {
                EXPECT_LE(r.step.undershootPercent, 10.2 + 0.05);
                EXPECT_LE(r.step.overshootPercent, 5.0);
            }
            ++checked;
        }
    }
    EXPECT_GE(checked, 8);
}

// Issue 22: a 10 um step (40,000 counts) from rest at 0 V on eq. (1), u within the DAC's
// 0..65535 codes. The design made for the range keeps its simulated input inside (no
// sample saturated, in the prediction and in a simulation of the absolute step) and
// settles within 20 % of the 122 s an in-range linear program reaches; the design made
// without the range (3x the final input, 90,700 codes) saturates on the same step.
TEST(TwoDof, DesignsTheTenMicronStepFromZeroVoltsInsideTheDacRange) {
    TuningOptions o;
    o.restOutput = 0;
    o.step = 40000;
    const TuningResult r = tunePid(kEq1, TuningMethod::TwoDof, o);
    print("2dof in range", r);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.headroom.known);
    EXPECT_EQ(r.headroom.above, 65535);
    EXPECT_EQ(r.headroom.below, 0);
    EXPECT_NEAR(r.headroom.finalChange, 40000 / kEq1.dcGain(), 1e-6);
    EXPECT_FALSE(r.step.saturates()) << saturationText(r.step);
    EXPECT_TRUE(r.rangeLimited.empty()) << r.rangeLimited;
    EXPECT_LE(r.step.undershootPercent, 10.2);
    EXPECT_LE(r.step.settlingTime, 1.2 * 122.0);
    EXPECT_GE(r.step.settlingTime, r.limit.settlingTime);
    // The step itself, in codes and counts about the rest point, the device's limits.
    LoopOptions lo;
    lo.ts = 0.01;
    lo.duration = 600;
    lo.reference.amplitude = 40000;
    lo.referenceFilter = r.reference;
    lo.limits = {0.0, 65535.0, 0.0};
    const LoopResponse step = simulateClosedLoop(kEq1, r.gains, lo);
    EXPECT_EQ(step.saturatedSamples, 0);
    EXPECT_GE(step.u.minCoeff(), 0.0);
    EXPECT_LE(step.u.maxCoeff(), 65535.0);
    EXPECT_NEAR(stepMetrics(step).settlingTime, r.step.settlingTime, 0.5);
    // The design of old (no range: feedforward up to 3x its final value) on the same step.
    const TuningResult free = tunePid(kEq1, TuningMethod::TwoDof, TuningOptions{});
    ASSERT_TRUE(free.ok);
    lo.referenceFilter = free.reference;
    const LoopResponse old = simulateClosedLoop(kEq1, free.gains, lo);
    const StepMetrics oldMetrics = stepMetrics(old);
    std::cout << "2dof without the range on the same step: " << saturationText(oldMetrics)
              << ", settling " << oldMetrics.settlingTime << " s\n";
    EXPECT_GT(old.upperSamples, 100) << "the design of old saturated at 65535";
}

// Where the range forbids the bound's pace or the undershoot asked, the design says so and
// is the best in range, never one that saturates.
TEST(TwoDof, SaysWhatTheRangeCostsAndStaysInsideIt) {
    TuningOptions o;
    o.restOutput = 0;
    o.step = 4 * 21000;  // 21 um: the final input 63,500 codes, 3 % below the top
    const TuningResult r = tunePid(kEq1, TuningMethod::TwoDof, o);
    print("2dof, 21 um from 0 V", r);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.step.saturates()) << saturationText(r.step);
    EXPECT_NE(r.rangeLimited.find("settles in"), std::string::npos) << r.rangeLimited;
    EXPECT_NE(r.note.find(r.rangeLimited), std::string::npos);
    EXPECT_LE(r.step.undershootPercent, 10.2);
    EXPECT_GT(r.step.settlingTime, 140.0);  // slower than the 10 um design: the range's cost
    o.step = 4 * 21600;
    o.maxUndershootPercent = 0.5;
    const TuningResult tight = tunePid(kEq1, TuningMethod::TwoDof, o);
    print("2dof, 21.6 um from 0 V, undershoot <= 0.5 %", tight);
    ASSERT_TRUE(tight.ok) << tight.error;
    EXPECT_FALSE(tight.step.saturates());
    EXPECT_NE(tight.rangeLimited.find("undershoot <= 0.5 %"), std::string::npos)
        << tight.rangeLimited;
    EXPECT_GT(tight.step.undershootPercent, 0.5);
}

// Through a hysteresis inverse the stack cannot come back below a target that code 0 gives
// after a rise (TuningOptions::returnMin): the design keeps its feedforward above it, where
// the design without it dips below; a return limit outside the range or past the step's
// end is refused naming it.
TEST(TwoDof, KeepsItsFeedforwardOffTheTargetsTheStackCannotComeBackTo) {
    TuningOptions o;
    o.restOutput = 0;
    o.step = 40000;
    const TuningResult free = tunePid(kEq1, TuningMethod::TwoDof, o);
    o.returnMin = 4600;  // codes: ~15 % of the step's final input, as the paper profile's loop
    const TuningResult kept = tunePid(kEq1, TuningMethod::TwoDof, o);
    print("2dof with a return limit", kept);
    ASSERT_TRUE(free.ok && kept.ok) << free.error << kept.error;
    EXPECT_NEAR(kept.headroom.returnRatioMin, 4600 / kept.headroom.finalChange, 1e-12);
    EXPECT_EQ(free.headroom.returnRatioMin, free.headroom.ratioMin);
    // The step in codes about rest: after the input's first rise past the return limit, the
    // least input, against the limit less the Pid's 3 % share.
    auto leastAfterTheRise = [&](const TuningResult& r) {
        LoopOptions lo;
        lo.ts = 0.01;
        lo.duration = 600;
        lo.reference.amplitude = 40000;
        lo.referenceFilter = r.reference;
        const LoopResponse step = simulateClosedLoop(kEq1, r.gains, lo);
        Eigen::Index k = 0;
        while (k < step.u.size() && step.u(k) < 4600)
            ++k;
        EXPECT_LT(k, step.u.size());
        return step.u.tail(step.u.size() - k).minCoeff();
    };
    const double slack = 0.03 * kept.headroom.finalChange;
    EXPECT_LT(leastAfterTheRise(free), 4600 - slack) << "the free design never came back low";
    EXPECT_GE(leastAfterTheRise(kept), 4600 - slack);
    EXPECT_LE(kept.step.settlingTime, 1.2 * 122.0);
    o.returnMin = 70000;
    TuningResult bad = tunePid(kEq1, TuningMethod::TwoDof, o);
    EXPECT_FALSE(bad.ok);
    EXPECT_NE(bad.error.find("return limit (70000 codes) must lie within 0..65535"),
              std::string::npos)
        << bad.error;
    o.returnMin = 40000;
    bad = tunePid(kEq1, TuningMethod::TwoDof, o);
    EXPECT_NE(bad.error.find("beyond the step's final input"), std::string::npos) << bad.error;
}

// A small step from the bottom through an inverse: the return limit after a rise to the top
// lies beyond the step's end (refused), the one after the rise the design may make (3 x
// the step, designThroughInverse caps the feedforward there) does not.
TEST(TwoDof, ASmallStepThroughTheInverseTakesTheReturnLimitOfItsOwnRise) {
    const PrandtlIshlinskii loop = PrandtlIshlinskii::withLoopWidth(10, 65535.0, 0.12);
    TuningOptions o;
    o.step = 4000;  // 1 um
    const InverseDesign toTheTop = designThroughInverse(
        kEq1, 1.0, hysteresisTargetRange(loop, 0, 0, 65535), 0, HysteresisMode::Feedforward, o);
    const TuningResult refused = tunePid(toTheTop.model, TuningMethod::TwoDof, toTheTop.options);
    EXPECT_FALSE(refused.ok);
    EXPECT_NE(refused.error.find("beyond the step's final input"), std::string::npos)
        << refused.error;
    const InverseDesign own =
        designThroughInverse(kEq1, 1.0, hysteresisTargetRange(loop, 0, 0, 65535, 3 * o.step), 0,
                             HysteresisMode::Feedforward, o);
    EXPECT_NEAR(own.options.maxInputRatio, 3.0 * kEq1.dcGain(), 1e-6);
    const TuningResult r = tunePid(own.model, TuningMethod::TwoDof, own.options);
    print("2dof, 1 um from the bottom through an inverse", r);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GT(r.headroom.returnRatioMin, r.headroom.ratioMin);
    EXPECT_FALSE(r.step.saturates());
}

// Every method's prediction simulates the range with the device's anti-windup and says
// where it saturates; bad ranges are refused naming the field.
TEST(Tuning, PredictionsSimulateTheRangeAndSayWhereTheySaturate) {
    TuningOptions o;
    o.restOutput = 0;
    o.step = 40000;
    // The paper's gains kick the derivative of a 40,000-count error step into 65535.
    const TuningResult paper = tunePid(kEq1, TuningMethod::Paper, o);
    ASSERT_TRUE(paper.ok);
    EXPECT_TRUE(paper.step.saturates());
    EXPECT_EQ(paper.step.saturationStart, 0.0);
    EXPECT_GT(paper.step.timeAtUpperLimit, 0.0);
    EXPECT_NE(paper.note.find("saturates at the upper limit"), std::string::npos) << paper.note;
    // The same gains on a unit step with no range known: unlimited, as before.
    const TuningResult free = tunePid(kEq1, TuningMethod::Paper, TuningOptions{});
    EXPECT_FALSE(free.step.saturates());
    EXPECT_FALSE(free.headroom.known);
    EXPECT_EQ(free.note.find("saturates"), std::string::npos);

    TuningOptions bad = o;
    bad.restOutput = 70000;
    TuningResult r = tunePid(kEq1, TuningMethod::PhaseMargin, bad);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("rest output"), std::string::npos) << r.error;
    bad = o;
    bad.restOutput = 40000;  // + 30,242 codes: beyond 65535
    r = tunePid(kEq1, TuningMethod::TwoDof, bad);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("final input"), std::string::npos) << r.error;
    bad = o;
    bad.step = 0;
    r = tunePid(kEq1, TuningMethod::Itae, bad);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("step"), std::string::npos) << r.error;
}

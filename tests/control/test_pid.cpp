// The discrete PID: convergence to the continuous loop, anti-windup, bumpless changes,
// limits and the guards a servo loop relies on.
#include "control/closed_loop.h"
#include "control/loop_analysis.h"
#include "control/pid.h"
#include "support/paper_models.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace piezo;
using namespace piezo::control;

namespace {

const ident::TransferFunction kEq1 = piezo::test::eq1();

PidGains gains(double kp, double ki, double kd, double n = 100, double b = 1, double c = 1) {
    return {kp, ki, kd, n, b, c};
}

// Max |y_discrete - y_continuous| over the samples of the discrete run, the continuous
// loop's step response being exact at any sample time under a held step.
double maxDeviation(const ident::TransferFunction& g, const PidGains& k, double ts,
                    double duration) {
    LoopOptions o;
    o.ts = ts;
    o.duration = duration;
    const LoopResponse d = simulateClosedLoop(g, k, o);
    const Eigen::VectorXd c =
        ident::simulate(closedLoopTransferFunction(g, k), Eigen::VectorXd::Ones(d.t.size()), ts);
    return (d.y - c).cwiseAbs().maxCoeff();
}

}  // namespace

TEST(Pid, DiscreteLoopConvergesToContinuousAsTsShrinks) {
    // With n ts small (the asymptotic regime) the error is first order in ts, for the
    // derivative on the measurement (c = 0) and on the error (c = 1).
    for (double c : {0.0, 1.0}) {
        const PidGains k = gains(0.25, 0.005, 1.0, 1.0, 1, c);
        const double e1 = maxDeviation(kEq1, k, 1.0, 2000);
        const double e01 = maxDeviation(kEq1, k, 0.1, 2000);
        const double e001 = maxDeviation(kEq1, k, 0.01, 2000);
        EXPECT_NEAR(e1 / e01, 10.0, 3.0) << "c=" << c;
        EXPECT_NEAR(e01 / e001, 10.0, 3.0) << "c=" << c;
        EXPECT_LT(e001, 1e-3) << "c=" << c;
    }
    // The paper's n = 100 rad/s: at 10 ms and 1 ms already within 0.02 % of the step.
    const PidGains paper = gains(0.25, 0.005, 1.0, 100.0, 1, 1);
    const double e001 = maxDeviation(kEq1, paper, 0.01, 2000);
    const double e0001 = maxDeviation(kEq1, paper, 0.001, 2000);
    EXPECT_LT(e0001, e001);
    EXPECT_LT(e001, 2e-4);
}

TEST(Pid, AntiWindupBoundsOvershootWhereAPlainPidWindsUp) {
    // A first-order plant and a PI whose output saturates on a step: the integrator of a
    // plain PID charges up during saturation and overshoots on release.
    const ident::TransferFunction g{{1.0}, {1.0, 0.1}, 0.0};  // 10 / (10 s + 1)
    LoopOptions o;
    o.ts = 0.01;
    o.duration = 200;
    o.limits = PidLimits{0.0, 0.15, 0.0};  // the steady state needs u = 0.1
    const PidGains k = gains(2.0, 1.0, 0.0);
    double overshoot[3];
    const AntiWindup modes[] = {AntiWindup::None, AntiWindup::Clamping,
                                AntiWindup::BackCalculation};
    for (int i = 0; i < 3; ++i) {
        o.antiWindup = modes[i];
        const StepMetrics m = stepMetrics(simulateClosedLoop(g, k, o));
        overshoot[i] = m.overshootPercent;
        EXPECT_GT(m.timeInSaturation, 1.0);
        EXPECT_NEAR(m.steadyStateError, 0.0, 1e-3);
    }
    EXPECT_GT(overshoot[0], 20.0);  // wound up
    EXPECT_LT(overshoot[1], 2.0);
    EXPECT_LT(overshoot[2], 2.0);
}

TEST(Pid, GainChangeIsBumpless) {
    // While the loop moves (kd kept, so both derivative terms evolve alike) and at rest
    // (everything changed): the first output after setGains continues the old one.
    struct Case {
        double seconds;
        PidGains next;
    };
    const Case cases[] = {{50.0, gains(0.6, 0.01, 1.0, 100, 0.5, 1.0)},
                          {3000.0, gains(0.6, 0.01, 8.0, 0.5, 0.5, 0.0)}};
    for (const Case& c : cases) {
        Pid a(gains(0.25, 0.005, 1.0), PidLimits{-1e9, 1e9, 0}, 0.01);
        ident::ZohSimulator plant(kEq1, 0.01);
        for (int k = 0; k < static_cast<int>(c.seconds / 0.01); ++k)
            plant.step(a.update(1.0, plant.output()));
        const double y = plant.output();
        a.update(1.0, y);
        Pid b = a;
        b.setGains(c.next);
        const double ua = a.update(1.0, y);
        const double ub = b.update(1.0, y);
        EXPECT_NEAR(ub, ua, 1e-9) << c.seconds;
        // Not trivially so: the new gains' P term alone differs by this much.
        const double jump = (c.next.kp * (c.next.b - y) - 0.25 * (1.0 - y));
        EXPECT_GT(std::abs(jump), 0.05) << c.seconds;
    }
}

TEST(Pid, OpenToClosedTransferStartsFromTheHeldOutput) {
    Pid pid(gains(2.0, 1.0, 0.5), PidLimits{0, 150, 0}, 0.001);
    pid.reset(37.5, 10.0);
    EXPECT_DOUBLE_EQ(pid.update(12.0, 10.0), 37.5);
    const double next = pid.update(12.0, 10.0);
    EXPECT_NEAR(next, 37.5 + 1.0 * 0.001 * 2.0, 1e-9);  // only the integrator moves
}

TEST(Pid, LimitsAndSlewAreRespected) {
    const double ts = 0.001, slew = 200.0;
    Pid pid(gains(50.0, 100.0, 0.1), PidLimits{0, 150, slew}, ts);
    double prev = pid.output();
    for (int k = 0; k < 3000; ++k) {
        const double r = k < 1500 ? 1000.0 : -1000.0;
        const double u = pid.update(r, 0.0);
        EXPECT_GE(u, 0.0);
        EXPECT_LE(u, 150.0);
        EXPECT_LE(std::abs(u - prev), slew * ts + 1e-9);
        prev = u;
    }
    EXPECT_TRUE(pid.saturated());
}

TEST(Pid, NonFiniteInputHoldsTheOutput) {
    Pid pid(gains(1.0, 1.0, 0.0), PidLimits{0, 150, 0}, 0.01);
    const double u = pid.update(10.0, 0.0);
    const double integral = pid.integral();
    EXPECT_EQ(pid.update(10.0, std::nan("")), u);
    EXPECT_EQ(pid.update(INFINITY, 0.0), u);
    EXPECT_EQ(pid.integral(), integral);
}

TEST(Pid, FeedforwardPassesThroughZeroGainsWithinLimits) {
    Pid pid(PidGains{}, PidLimits{0, 150, 0}, 0.01);
    EXPECT_DOUBLE_EQ(pid.update(0, 0, 42.0), 42.0);
    EXPECT_DOUBLE_EQ(pid.update(0, 0, 400.0), 150.0);
}

TEST(Pid, SetpointWeightsShapeOnlyTheReferencePath) {
    // b = 0, c = 0: a setpoint step moves the output only through the integrator.
    Pid pid(gains(3.0, 1.0, 2.0, 100, 0.0, 0.0), PidLimits{-1e9, 1e9, 0}, 0.01);
    pid.initialize(0.0, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0), 0.0);
    EXPECT_NEAR(pid.update(1.0, 0.0), 0.01, 1e-12);
    // The feedback path is the same whatever the weights: the margins do not change.
    EXPECT_DOUBLE_EQ(loopMargins(kEq1, gains(0.25, 0.005, 1, 100, 0, 0)).ms,
                     loopMargins(kEq1, gains(0.25, 0.005, 1, 100, 1, 1)).ms);
}

TEST(Pid, ValidationNamesTheBadValue) {
    EXPECT_EQ(validatePidGains(gains(0.25, 0.005, 1.0)), "");
    EXPECT_NE(validatePidGains(gains(std::nan(""), 0, 0)).find("kp"), std::string::npos);
    EXPECT_NE(validatePidGains(gains(1, -1, 0)).find("ki"), std::string::npos);
    EXPECT_NE(validatePidGains(gains(1, 0, 0, 0.0)).find("n"), std::string::npos);
    EXPECT_NE(validatePidLimits(PidLimits{5, 1, 0}), "");
    EXPECT_NE(validatePidLimits(PidLimits{0, 150, -1}), "");
}

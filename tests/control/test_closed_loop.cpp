// Step metrics against analytic first- and second-order responses, and the simulation's
// reference shapes, disturbances, noise and saturation.
#include "control/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace piezo;
using namespace piezo::control;

namespace {

constexpr double kPi = 3.14159265358979323846;

PidGains proportional(double kp) {
    PidGains g;
    g.kp = kp;
    return g;
}

LoopResponse run(const ident::TransferFunction& g, const PidGains& k, double duration,
                 double ts = 1e-4) {
    LoopOptions o;
    o.ts = ts;
    o.duration = duration;
    return simulateClosedLoop(g, k, o);
}

// First t in [a, b] where f crosses level (f monotonic there), by bisection.
double solve(const std::function<double(double)>& f, double level, double a, double b) {
    const bool rising = f(b) > f(a);
    for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (a + b);
        ((f(m) < level) == rising ? a : b) = m;
    }
    return 0.5 * (a + b);
}

void expectRel(double actual, double expected, double rel = 0.01) {
    EXPECT_NEAR(actual, expected, rel * std::abs(expected));
}

}  // namespace

TEST(StepMetrics, FirstOrderLoopMatchesAnalyticValues) {
    // 1/s under kp = 2: T(s) = 2 / (s + 2), tau = 0.5 s.
    const double tau = 0.5;
    const StepMetrics m = stepMetrics(run({{1.0}, {1.0, 0.0}, 0.0}, proportional(2.0), 10.0));
    expectRel(m.riseTime, tau * std::log(9.0));
    expectRel(m.settlingTime, tau * std::log(50.0));
    expectRel(m.iae, tau);
    expectRel(m.ise, tau / 2);
    expectRel(m.itae, tau * tau);
    EXPECT_NEAR(m.overshootPercent, 0.0, 1e-9);
    EXPECT_NEAR(m.undershootPercent, 0.0, 1e-9);
    EXPECT_NEAR(m.steadyStateError, 0.0, 1e-6);
    expectRel(m.peakU, 2.0);
}

TEST(StepMetrics, SecondOrderLoopMatchesAnalyticValues) {
    // wn^2 / (s (s + 2 zeta wn)) under kp = 1: the standard second-order loop.
    for (double zeta : {0.3, 0.5, 0.7}) {
        const double wn = 2.0;
        const ident::TransferFunction g{{wn * wn}, {1.0, 2 * zeta * wn, 0.0}, 0.0};
        const StepMetrics m = stepMetrics(run(g, proportional(1.0), 30.0));
        const double wd = wn * std::sqrt(1 - zeta * zeta), phi = std::acos(zeta);
        auto y = [&](double t) {
            return 1 -
                   std::exp(-zeta * wn * t) / std::sqrt(1 - zeta * zeta) * std::sin(wd * t + phi);
        };
        const double tPeak = kPi / wd;
        const double rise = solve(y, 0.9, 0, tPeak) - solve(y, 0.1, 0, tPeak);
        // Settling: the last crossing of the band edge, found on a fine scan then refined.
        double last = 0;
        for (double t = 0; t < 30; t += 1e-3)
            if (std::abs(y(t) - 1) > 0.02)
                last = t;
        const double edge = y(last) > 1 ? 1.02 : 0.98;
        const double settle = solve(y, edge, last, last + 1e-3);
        expectRel(m.overshootPercent, 100 * std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)));
        expectRel(m.riseTime, rise);
        expectRel(m.settlingTime, settle);
        expectRel(m.ise, (1 + 4 * zeta * zeta) / (4 * zeta * wn));
    }
    // Critically damped: e >= 0, so IAE = E(0) = 2 zeta / wn and ITAE = -E'(0).
    const double wn = 2.0;
    const StepMetrics m =
        stepMetrics(run({{wn * wn}, {1.0, 2 * wn, 0.0}, 0.0}, proportional(1), 30));
    expectRel(m.iae, 2.0 / wn);
    expectRel(m.itae, 3.0 / (wn * wn));
}

TEST(StepMetrics, SteadyStateErrorAndSaturationTimeMatchAnalyticValues) {
    // P control of 1/(s + 1): e_ss = 1 / (1 + K kp).
    EXPECT_NEAR(stepMetrics(run({{1.0}, {1.0, 1.0}, 0.0}, proportional(4.0), 20)).steadyStateError,
                0.2, 0.2 * 0.01);
    // 1/s, kp = 10, u <= 1: y = t until 10 (1 - y) = 1, i.e. 0.9 s in saturation.
    LoopOptions o;
    o.ts = 1e-4;
    o.duration = 5;
    o.limits = PidLimits{-1.0, 1.0, 0.0};
    const StepMetrics m =
        stepMetrics(simulateClosedLoop({{1.0}, {1.0, 0.0}, 0.0}, proportional(10), o));
    expectRel(m.timeInSaturation, 0.9);
    EXPECT_DOUBLE_EQ(m.peakU, 1.0);
}

TEST(StepMetrics, UnsettledResponseHasNoSettlingTime) {
    const StepMetrics m = stepMetrics(run({{1.0}, {1.0, 0.01}, 0.0}, proportional(0.001), 5, 0.01));
    EXPECT_TRUE(std::isnan(m.settlingTime));
}

TEST(Reference, ShapesHaveTheirDefinedValues) {
    Reference r;
    r.offset = 1;
    r.amplitude = 2;
    r.period = 4;
    r.start = 1;
    EXPECT_DOUBLE_EQ(r.value(0.5), 1);
    EXPECT_DOUBLE_EQ(r.value(1.5), 3);
    r.shape = ReferenceShape::Ramp;
    EXPECT_DOUBLE_EQ(r.value(3), 5);
    r.shape = ReferenceShape::Triangle;
    EXPECT_DOUBLE_EQ(r.value(2), 2);
    EXPECT_DOUBLE_EQ(r.value(3), 3);
    EXPECT_DOUBLE_EQ(r.value(4), 2);
    EXPECT_DOUBLE_EQ(r.value(5), 1);
    r.shape = ReferenceShape::Sine;
    EXPECT_NEAR(r.value(2), 3, 1e-12);
    EXPECT_NEAR(r.value(4), -1, 1e-12);
}

TEST(ClosedLoop, IntegralActionRejectsDisturbancesAndNoiseIsReproducible) {
    const ident::TransferFunction g{{1.0}, {1.0, 1.0}, 0.05};
    PidGains k;
    k.kp = 1;
    k.ki = 1;
    LoopOptions o;
    o.ts = 0.01;
    o.duration = 40;
    o.inputDisturbance = 0.5;
    o.inputDisturbanceTime = 10;
    o.outputDisturbance = -0.3;
    o.outputDisturbanceTime = 20;
    const LoopResponse clean = simulateClosedLoop(g, k, o);
    const Eigen::Index at10 = 999, at20 = 1999;
    EXPECT_NEAR(clean.y(at10), 1.0, 1e-3);
    EXPECT_GT(std::abs(clean.y(at10 + 150) - 1.0), 0.05);  // the disturbance shows
    EXPECT_NEAR(clean.y(at20), 1.0, 1e-3);                 // and is rejected
    EXPECT_NEAR(clean.y(clean.y.size() - 1), 1.0, 1e-3);

    o.noiseStd = 0.01;
    o.seed = 7;
    const LoopResponse a = simulateClosedLoop(g, k, o), b = simulateClosedLoop(g, k, o);
    EXPECT_EQ(a.ym, b.ym);
    const double sd = std::sqrt((a.ym - a.y).squaredNorm() / a.y.size());
    EXPECT_NEAR(sd, 0.01, 0.001);
    o.seed = 8;
    EXPECT_NE(simulateClosedLoop(g, k, o).ym, a.ym);
}

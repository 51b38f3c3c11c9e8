// The Prandtl-Ishlinskii model: the exact inverse, the loop width the plant asks for,
// identification by non-negative least squares.
#include "control/prandtl_ishlinskii.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace piezo::control;

namespace {

Eigen::VectorXd upDown(int pointsPerBranch, double range, int cycles = 1) {
    Eigen::VectorXd x(2 * pointsPerBranch * cycles + 1);
    for (Eigen::Index k = 0; k < x.size(); ++k) {
        const int p = static_cast<int>(k % (2 * pointsPerBranch));
        x(k) = range * (p <= pointsPerBranch ? p : 2 * pointsPerBranch - p) / pointsPerBranch;
    }
    return x;
}

}  // namespace

TEST(PrandtlIshlinskii, WithLoopWidthGivesTheRequestedLoop) {
    for (double f : {0.10, 0.12, 0.15}) {
        PrandtlIshlinskii m = PrandtlIshlinskii::withLoopWidth(10, 150, f);
        ASSERT_EQ(m.operators(), 10);
        EXPECT_NEAR(m.sweepLoopWidth(150), f, 1e-6);
        EXPECT_TRUE(m.invertible());
        m.reset(0);
        double top = 0;
        for (int i = 0; i <= 1000; ++i)
            top = m.update(0.15 * i);
        EXPECT_NEAR(top, 150, 1e-9);  // the virgin branch spans the input range
    }
    EXPECT_EQ(PrandtlIshlinskii::withLoopWidth(10, 150, 0.6).operators(), 0);  // unreachable
}

TEST(PrandtlIshlinskii, InverseIsExactOnAnyPath) {
    PrandtlIshlinskii m({0, 5, 12, 20, 31}, {0.8, 0.1, 0.05, 0.2, 0.07}, -3.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> target(-3.0, 150.0);
    m.reset(0);
    PrandtlIshlinskiiInverse inv = m.inverse();
    inv.reset(m.output());
    double worst = 0;
    for (int k = 0; k < 20000; ++k) {
        const double yd = target(rng);
        worst = std::max(worst, std::abs(m.update(inv.update(yd)) - yd));
    }
    EXPECT_LT(worst, 1e-9);
    // And the other way round: the inverse undoes the forward model.
    PrandtlIshlinskii f = m;
    f.reset(10);
    PrandtlIshlinskiiInverse g = f.inverse();
    g.reset(f.output());
    std::uniform_real_distribution<double> input(0.0, 100.0);
    worst = 0;
    for (int k = 0; k < 20000; ++k) {
        const double x = input(rng);
        worst = std::max(worst, std::abs(g.update(f.update(x)) - x));
    }
    EXPECT_LT(worst, 1e-9);
}

// Where a loop through the inverse can go: from rest at the bottom the rest is the least
// target, but once the input has been at the top, the bottom gives about half the loop's
// width more (every play keeps its threshold); the top is reached again.
TEST(PrandtlIshlinskii, TargetRangeSaysWhereTheStackCannotComeBack) {
    const PrandtlIshlinskii m = PrandtlIshlinskii::withLoopWidth(10, 150.0, 0.12);
    const HysteresisTargetRange bottom = hysteresisTargetRange(m, 0.0, 0.0, 150.0);
    EXPECT_DOUBLE_EQ(bottom.rest, bottom.min);
    EXPECT_NEAR(bottom.max - bottom.min, 150.0, 1e-9);  // unit average slope
    EXPECT_GT(bottom.returnMin - bottom.min, 0.04 * 150.0);
    EXPECT_LT(bottom.returnMin - bottom.min, 0.12 * 150.0);
    EXPECT_DOUBLE_EQ(bottom.returnMax, bottom.max);
    const HysteresisTargetRange mid = hysteresisTargetRange(m, 60.0, 0.0, 150.0);
    EXPECT_GT(mid.rest, mid.min);
    EXPECT_LT(mid.rest, mid.max);
    EXPECT_DOUBLE_EQ(mid.returnMin, bottom.returnMin);
    EXPECT_DOUBLE_EQ(bottom.peak, bottom.max);
    // A rise of 10 above the rest at the bottom: the peak is there, and code 0 then brings
    // the stack back nearer its start than after a rise to the top.
    const HysteresisTargetRange small = hysteresisTargetRange(m, 0.0, 0.0, 150.0, 10.0);
    EXPECT_NEAR(small.peak, small.rest + 10.0, 1e-9);
    EXPECT_GT(small.returnMin, small.min);
    EXPECT_LT(small.returnMin - small.min, 0.5 * (bottom.returnMin - bottom.min));
}

TEST(PrandtlIshlinskii, IsRateIndependent) {
    PrandtlIshlinskii a = PrandtlIshlinskii::withLoopWidth(10, 150, 0.12), b = a;
    a.reset(0);
    b.reset(0);
    const Eigen::VectorXd coarse = upDown(50, 150), fine = upDown(500, 150);
    for (Eigen::Index k = 0; k < coarse.size(); ++k) {
        const double ya = a.update(coarse(k));
        double yb = 0;
        for (Eigen::Index j = (k == 0 ? 0 : 10 * k - 9); j <= 10 * k; ++j)
            yb = b.update(fine(j));
        EXPECT_NEAR(ya, yb, 1e-9);
    }
}

TEST(PrandtlIshlinskii, IdentificationRecoversTheWeights) {
    const PrandtlIshlinskii base = PrandtlIshlinskii::withLoopWidth(10, 150, 0.12);
    PrandtlIshlinskii truth(base.thresholds(), base.weights(), -12.5);
    truth.reset(0);
    const Eigen::VectorXd x = upDown(1000, 150, 2);
    Eigen::VectorXd y(x.size());
    for (Eigen::Index k = 0; k < x.size(); ++k)
        y(k) = truth.update(x(k));
    const PrandtlIshlinskiiFit fit = fitPrandtlIshlinskii(x, y, 10);
    ASSERT_TRUE(fit.error.empty()) << fit.error;
    EXPECT_LT(fit.rmsError, 1e-9);
    EXPECT_NEAR(fit.model.offset(), -12.5, 1e-9);
    for (int i = 0; i < 10; ++i)
        EXPECT_NEAR(fit.model.weights()[i], truth.weights()[i], 1e-9);
    EXPECT_FALSE(fitPrandtlIshlinskii(Eigen::VectorXd::Zero(50), y.head(50), 10).error.empty());
}

TEST(NonNegativeLeastSquares, SatisfiesTheKktConditions) {
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0, 1);
    Eigen::MatrixXd a(40, 8);
    Eigen::VectorXd b(40);
    for (int i = 0; i < 40; ++i) {
        b(i) = n(rng);
        for (int j = 0; j < 8; ++j)
            a(i, j) = n(rng);
    }
    const Eigen::VectorXd w = nonNegativeLeastSquares(a, b);
    const Eigen::VectorXd grad = a.transpose() * (a * w - b);
    int active = 0;
    for (int j = 0; j < 8; ++j) {
        EXPECT_GE(w(j), 0.0);
        if (w(j) > 0) {
            EXPECT_NEAR(grad(j), 0.0, 1e-9);
        } else {
            EXPECT_GE(grad(j), -1e-9);
            ++active;
        }
    }
    EXPECT_GT(active, 0);  // random data: some constraint binds, so the test means something
}

// The inverse started from a model's present memory continues it exactly; one reset at
// rest (the memory forgotten) does not, which is why the device engages from its state.
TEST(PrandtlIshlinskii, InverseAtStateContinuesTheModelsMemory) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> input(0.0, 150.0);
    double worstAtState = 0, worstAtRest = 0;
    for (int trial = 0; trial < 50; ++trial) {
        PrandtlIshlinskii m = PrandtlIshlinskii::withLoopWidth(10, 150, 0.12);
        m.reset(input(rng));
        for (int k = 0; k < 7; ++k)  // a history with turning points
            m.update(input(rng));
        PrandtlIshlinskiiInverse fromState = m.inverseAtState();
        EXPECT_NEAR(fromState.output(), m.states()[0], 1e-9);  // the present input
        PrandtlIshlinskiiInverse atRest = m.inverse();
        atRest.reset(m.output());
        for (int k = 0; k < 20; ++k) {
            const double x = input(rng);
            const double y = m.update(x);
            worstAtState = std::max(worstAtState, std::abs(fromState.update(y) - x));
            worstAtRest = std::max(worstAtRest, std::abs(atRest.update(y) - x));
        }
    }
    EXPECT_LT(worstAtState, 1e-9);
    EXPECT_GT(worstAtRest, 1.0);  // volts: forgetting the memory is a visible error
}

TEST(HysteresisFeedforward, EngagesFromWhatItObserved) {
    const PrandtlIshlinskii model = PrandtlIshlinskii::withLoopWidth(10, 150, 0.12);
    HysteresisFeedforward ff(model, 0.0);
    PrandtlIshlinskii plant = model;
    plant.reset(0.0);
    // Driven by something else (a voltage, the Pid): the feedforward only watches.
    for (double u : {40.0, 120.0, 70.0, 95.0}) {
        ff.observe(u);
        plant.update(u);
    }
    ff.engage();
    double worst = 0;
    for (double target : {60.0, 110.0, 30.0, 80.0, 79.0})
        worst = std::max(worst, std::abs(plant.update(ff.inputFor(target)) - target));
    EXPECT_LT(worst, 1e-9);
    // Without a model it is the identity.
    HysteresisFeedforward none;
    EXPECT_FALSE(none.hasModel());
    EXPECT_EQ(none.inputFor(12.5), 12.5);
}

TEST(HysteresisFeedforward, ModelsTheDeviceCannotRunAreNamed) {
    const std::vector<double> r{0, 100, 200}, w{1, 0.1, 0.2};
    EXPECT_EQ(validateHysteresisModel(r, w, 5.0, 65535), "");
    EXPECT_NE(validateHysteresisModel({}, {}, 0, 65535).find("1 to 64 operators"),
              std::string::npos);
    EXPECT_NE(validateHysteresisModel({0, 200, 100}, w, 0, 65535).find("ascend (operator 2)"),
              std::string::npos);
    EXPECT_NE(validateHysteresisModel({1, 100, 200}, w, 0, 65535).find("first threshold"),
              std::string::npos);
    EXPECT_NE(validateHysteresisModel(r, {0, 0.1, 0.2}, 0, 65535).find("no inverse"),
              std::string::npos);
    EXPECT_NE(validateHysteresisModel(r, {1, -0.1, 0.2}, 0, 65535).find("(operator 1)"),
              std::string::npos);
    EXPECT_NE(validateHysteresisModel(r, w, 0, 150).find("beyond the input range"),
              std::string::npos);
    EXPECT_NE(validateHysteresisModel(r, w, NAN, 65535).find("offset"), std::string::npos);
    EXPECT_NE(validateHysteresisModel(r, {1, 0.1}, 0, 65535).find("its weight"), std::string::npos);
}

// At the input's limits the inverse gives the limit and remembers it, not the input beyond
// it the plant never got: after a target out of reach, every reachable one is met again.
TEST(HysteresisFeedforward, AtTheInputLimitsRemembersTheLimitNotTheRequest) {
    const PrandtlIshlinskii model = PrandtlIshlinskii::withLoopWidth(10, 150, 0.12);
    HysteresisFeedforward ff(model, 20.0, 0.0, 150.0);
    PrandtlIshlinskii plant = model;
    plant.reset(20.0);
    EXPECT_EQ(ff.inputFor(-40.0), 0.0);  // below what 0 V reaches from here
    plant.update(0.0);
    EXPECT_EQ(ff.inputFor(400.0), 150.0);
    plant.update(150.0);
    double worst = 0;
    for (double target : {100.0, 40.0, 90.0, 60.0, 61.0})
        worst = std::max(worst, std::abs(plant.update(ff.inputFor(target)) - target));
    EXPECT_LT(worst, 1e-9);
    // Unlimited, the same requests leave a memory of -40 and 400 and miss.
    HysteresisFeedforward free(model, 20.0);
    PrandtlIshlinskii other = model;
    other.reset(20.0);
    other.update(std::clamp(free.inputFor(-40.0), 0.0, 150.0));
    other.update(std::clamp(free.inputFor(400.0), 0.0, 150.0));
    worst = 0;
    for (double target : {100.0, 40.0, 90.0, 60.0, 61.0})
        worst = std::max(worst, std::abs(other.update(free.inputFor(target)) - target));
    EXPECT_GT(worst, 1.0);
}

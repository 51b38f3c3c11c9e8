// Hysteresis compensation on plants built from a PI model and a transfer function: the PI
// inverse against the linear inverse of eq. (7), alone and with the PID. (The figures on
// the virtual controller's own `stack` and `paper` plants: test_plant_compensation.cpp.)
#include "control/hysteresis_compensation.h"
#include "control/tuning.h"
#include "support/paper_models.h"

#include <gtest/gtest.h>
#include <Eigen/QR>

#include <iostream>

using namespace piezo;
using namespace piezo::control;

namespace {

struct Figures {
    double rms[4];
};

// Identifies the line and a 10-operator PI model from a staircase sweep of a plant whose
// true hysteresis has 25 operators (so the model is not the truth), tunes the PID on the
// linear part, and tracks a triangle over 80 % of the output range.
Figures compare(const char* name, const ident::TransferFunction& g, double ts, double dwell,
                double period) {
    const PrandtlIshlinskii truth = PrandtlIshlinskii::withLoopWidth(25, 150, 0.12);
    HysteresisPlant plant(truth, g, ts);
    const SweepRecord sweep = steadyStateSweep(plant, 0, 150, 101, dwell, ts);
    Eigen::MatrixXd a(sweep.u.size(), 2);
    a.col(0) = sweep.u;
    a.col(1).setOnes();
    const Eigen::Vector2d line = a.colPivHouseholderQr().solve(sweep.y);

    Compensator c;
    c.linear = OpenLoopInverse::fromLine(line(0), line(1), 0, 150);
    const PrandtlIshlinskiiFit fit = fitPrandtlIshlinskii(sweep.u, sweep.y, 10);
    EXPECT_TRUE(fit.error.empty()) << fit.error;
    c.hysteresis = fit.model;
    TuningOptions to;
    to.ts = ts;
    const TuningResult tuned = tunePid(g, TuningMethod::Itae, to);
    EXPECT_TRUE(tuned.ok) << tuned.error;
    c.gains = tuned.gains;

    const double lo = sweep.y.minCoeff(), range = sweep.y.maxCoeff() - lo;
    Reference tri;
    tri.shape = ReferenceShape::Triangle;
    tri.offset = lo + 0.1 * range;
    tri.amplitude = 0.8 * range;
    tri.period = period;
    Figures f{};
    const CompensationScheme schemes[] = {
        CompensationScheme::LinearInverse, CompensationScheme::HysteresisInverse,
        CompensationScheme::Pid, CompensationScheme::PidWithHysteresisInverse};
    std::cout << name << " (loop 12 %, PI fit " << fit.rmsErrorPercentOfRange
              << " % rms), RMS tracking error over the last period, % of range:\n";
    for (int i = 0; i < 4; ++i) {
        f.rms[i] = runCompensation(plant, c, schemes[i], tri, 3, ts, range).error.rmsPercent;
        std::cout << "  " << compensationSchemeName(schemes[i]) << ": " << f.rms[i] << "\n";
    }
    return f;
}

}  // namespace

TEST(HysteresisCompensation, PiInverseBeatsTheLinearInverseOnAStackLikePlant) {
    // Resonance at 1 kHz, damping 0.05, 10 kHz servo, 1 Hz triangle (quasi-static).
    const double wn = 2 * 3.14159265358979 * 1000;
    const Figures f =
        compare("stack-like", {{wn * wn}, {1, 2 * 0.05 * wn, wn * wn}, 0.0}, 1e-4, 0.02, 1.0);
    EXPECT_LE(f.rms[1] * 4, f.rms[0]);
    EXPECT_LT(f.rms[0], 5.0);       // the linear inverse is off by the loop's half-width or so
    EXPECT_LT(f.rms[3], f.rms[2]);  // feedforward helps the PID too
}

TEST(HysteresisCompensation, PiInverseOnEq1DynamicsAtAQuasiStaticRate) {
    // Eq. (1) with the triangle's period 20x its 322 s settling time.
    const Figures f = compare("eq. (1)", piezo::test::eq1(), 0.1, 400.0, 20 * 322.0);
    EXPECT_LT(f.rms[1], f.rms[0]);
    EXPECT_LT(f.rms[3], f.rms[2]);
}

#pragma once
// Hysteresis compensation (the paper's future work): the inverse of an identified
// Prandtl-Ishlinskii model as feedforward, alone or with the PID, compared with the
// linear open-loop inverse of eq. (7) and with the PID alone, on a triangle reference.
#include "control/closed_loop.h"
#include "control/open_loop_inverse.h"
#include "control/prandtl_ishlinskii.h"

#include <Eigen/Core>

namespace piezo::control {

// A piezo-like plant for simulation: PI hysteresis on the input, then linear dynamics
// (a Hammerstein model), stepped at the loop's sample time.
class HysteresisPlant final : public LoopPlant {
public:
    HysteresisPlant(PrandtlIshlinskii hysteresis, const ident::TransferFunction& g, double ts)
        : hysteresis_(std::move(hysteresis)), linear_(g, ts) {}
    double output() const override { return linear_.output(); }
    double step(double u) override { return linear_.step(hysteresis_.update(u)); }
    void reset(double u0) override {
        hysteresis_.reset(u0);
        linear_.reset(hysteresis_.output());
    }

private:
    PrandtlIshlinskii hysteresis_;
    ident::ZohSimulator linear_;
};

// An up-down staircase as the paper's steady-state procedure runs it: each level held for
// dwell seconds, y averaged over the last tenth of the dwell. The plant starts at rest
// at uMin.
struct SweepRecord {
    Eigen::VectorXd u, y;
};
SweepRecord steadyStateSweep(LoopPlant& plant, double uMin, double uMax, int pointsPerBranch,
                             double dwell, double ts);

enum class CompensationScheme {
    LinearInverse,             // open loop, u = (r - intercept) / slope
    HysteresisInverse,         // open loop, u = PI^-1(r)
    Pid,                       // PID alone
    PidWithHysteresisInverse,  // PID + PI^-1(r) as feedforward
};
const char* compensationSchemeName(CompensationScheme s);

struct Compensator {
    OpenLoopInverse linear;        // from the steady-state line
    PrandtlIshlinskii hysteresis;  // identified u -> y at steady state
    PidGains gains;                // for the two closed-loop schemes
    PidLimits limits{0.0, 150.0, 0.0};
};

struct CompensationRun {
    CompensationScheme scheme{};
    TrackingError error;  // over the last period, in % of outputRange
    LoopResponse response;
};

// Runs `periods` periods of the triangle reference through the scheme, the plant starting
// at rest under the input that the scheme's inverse (linear for the PID alone) gives for
// the reference's start value.
CompensationRun runCompensation(LoopPlant& plant, const Compensator& compensator,
                                CompensationScheme scheme, const Reference& triangle, int periods,
                                double ts, double outputRange);

}  // namespace piezo::control

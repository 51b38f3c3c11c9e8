#pragma once
// Hysteresis compensation (the paper's future work): the inverse of an identified
// Prandtl-Ishlinskii model as feedforward, alone or with the PID, compared with the
// linear open-loop inverse of eq. (7) and with the PID alone, on a triangle reference.
#include "control/closed_loop.h"
#include "control/open_loop_inverse.h"
#include "control/prandtl_ishlinskii.h"
#include "control/tuning.h"
#include "ident/estimator.h"

#include <Eigen/Core>

#include <array>
#include <string>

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

// An up-down sweep at the rate of use: `cycles` triangles uMin -> uMax -> uMin of the given
// period from rest at uMin, u changed every sample, (u, y at the end of its sample)
// recorded every few samples with the turning points kept. At a rate of use the record
// holds the loop as the triangle will meet it, creep's part included, which a staircase
// held to steady state does not.
SweepRecord triangleSweep(LoopPlant& plant, double uMin, double uMax, double period, int cycles,
                          int samplesPerBranch, double ts);

// The four figures on a plant the study knows only by stepping it, as an operator meets
// the device: the line (least squares) and a PI model (fitPrandtlIshlinskii) from the
// last cycles of one triangleSweep, a linear model from a step test (ident::estimate),
// the PID tuned on that model, then each scheme tracking a triangle of the same period
// over 80 % of the swept output range, the error taken over its last period. Cycle the
// sweep and the tracking until creep repeats itself from period to period (five time
// constants of its slowest term): a PI model fitted in one creep state and used in
// another is off by the difference, as an offset no rate-independent model removes.
struct CompensationStudyOptions {
    double ts = 1e-4;               // servo period, s
    double uMin = 0, uMax = 65535;  // the input range, swept fully (DAC codes)
    double period = 1.0;            // s, of the identification sweep and of the reference
    int sweepCycles = 2;
    int fitCycles = 1;            // the last ones, fitted
    int samplesPerBranch = 1000;  // recorded per sweep branch
    int operators = 10;           // of the identified PI model
    int periods = 3;              // tracked; the error is over the last
    // Step test: at rest at stepFrom, a step to stepTo (fractions of the input range) after
    // a tenth of stepDuration, recorded at about stepSamples samples. A small step: a
    // large one is slew-limited by the amplifier and hides a stack's resonance (a step of
    // 60 % of the range identifies the 1 kHz, zeta 0.05 `stack` as 440 Hz, zeta 0.65).
    ident::Structure structure{2, 0, false};
    double stepDuration = 0.05;  // s
    double stepFrom = 0.45, stepTo = 0.55;
    int stepSamples = 2000;
    // pm: on a lightly damped stack the itae design phase-stabilizes the resonance with its
    // derivative, and on the plant, whose resonance the identified model puts 5 % low, it
    // oscillates; pm's integrator is gain-stabilized (docs/control.md).
    TuningMethod method = TuningMethod::PhaseMargin;
    TuningOptions tuning;  // its ts is replaced by ts
};

struct CompensationStudy {
    std::string error;  // non-empty when a step failed; the figures are then not valid
    SweepRecord sweep;
    double slope = 0, intercept = 0;  // the line y = slope u + intercept
    PrandtlIshlinskiiFit fit;
    ident::IdentifiedModel model;           // from the step test
    TuningResult tuning;                    // on model.model
    double outputRange = 0;                 // of the sweep's output
    std::array<TrackingError, 4> errors{};  // indexed by CompensationScheme
    // |mean of y(t) - y(t - period)| over the last period, % of outputRange: how far the
    // tracking still was from repeating itself (creep still settling). A mean, so that
    // sensor noise averages out of it.
    std::array<double, 4> driftPercent{};
};
CompensationStudy runCompensationStudy(LoopPlant& plant, const CompensationStudyOptions& options);

}  // namespace piezo::control

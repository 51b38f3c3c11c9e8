#pragma once
// Closed-loop simulation of a plant under the one Pid (pid.h), with reference shapes,
// disturbance and measurement-noise injection and output saturation, and the step
// metrics of the response.
//
// Timing per sample k (t = k ts), the same as the servo loop on the device:
//   y = plant output at t (+ output disturbance), measured with noise;
//   u = servoUpdate(pid, shaper, r(t), y_measured, feedforward(t, r)) (the reference path,
//       a pass-through unless options.referenceFilter is set, then the Pid), or its
//       hysteresis form when options.hysteresis is set; u is held over [t, t + ts);
//   the plant advances one sample with u + input disturbance.
#include "control/pid.h"
#include "control/reference_shaper.h"
#include "ident/transfer_function.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace piezo::control {

enum class ReferenceShape { Step, Ramp, Triangle, Sine };

// r(t): offset before start; after it a step of amplitude, a ramp of slope amplitude per
// second, a triangle offset -> offset + amplitude -> offset of the given period, or a
// sine offset + amplitude sin(2 pi (t - start) / period).
struct Reference {
    ReferenceShape shape = ReferenceShape::Step;
    double amplitude = 1.0;
    double offset = 0.0;
    double period = 1.0;  // s; triangle and sine
    double start = 0.0;   // s
    double value(double t) const;
};

struct LoopOptions {
    static constexpr double inf = std::numeric_limits<double>::infinity();
    double ts = 0.01;       // s
    double duration = 1.0;  // s; the record has floor(duration / ts) + 1 samples
    Reference reference;
    PidLimits limits{-inf, inf, 0.0};  // unlimited unless saturation is under study
    AntiWindup antiWindup = AntiWindup::BackCalculation;
    double inputDisturbance = 0, inputDisturbanceTime = 0;    // step added to u
    double outputDisturbance = 0, outputDisturbanceTime = 0;  // step added to y
    double noiseStd = 0;  // Gaussian measurement noise, units of y
    std::uint64_t seed = 1;
    double initialInput = 0;  // the plant starts at rest under this input
    // The reference path of a two-degree-of-freedom design (reference_shaper.h); empty:
    // the Pid sees r itself. simulateClosedLoop throws std::invalid_argument for a
    // filter validateReferenceFilter refuses.
    ReferenceFilter referenceFilter;
    // The channel's hysteresis feedforward (HysteresisFeedforward, engaged from rest at
    // initialInput): the servo runs servoUpdate's hysteresis form, as the device does with
    // HYST:STAT 1, and a Feedforward argument is not called. No operators: none.
    PrandtlIshlinskii hysteresis;
};

struct LoopResponse {
    Eigen::VectorXd t, r, y, u;  // y without measurement noise; u as applied by the PID
    Eigen::VectorXd ym;          // y as the controller measured it
    int saturatedSamples = 0;
    // Of those, the samples whose output sat at the upper or the lower limit (the rest were
    // slew-limited), and the first and last saturated sample (-1: none).
    int upperSamples = 0, lowerSamples = 0;
    Eigen::Index firstSaturated = -1, lastSaturated = -1;
    double ts = 0;
    // Counts sample k as saturated (at the upper limit, the lower one, or neither: slew).
    void markSaturated(Eigen::Index k, bool upper, bool lower) {
        ++saturatedSamples;
        upperSamples += upper ? 1 : 0;
        lowerSamples += lower ? 1 : 0;
        if (firstSaturated < 0)
            firstSaturated = k;
        lastSaturated = k;
    }
    void clearSaturation() {
        saturatedSamples = upperSamples = lowerSamples = 0;
        firstSaturated = lastSaturated = -1;
    }
};

/// The response as CSV, "t,r,y,u" and one row a sample (12 significant digits): what
/// piezoctl simulate-pid and tune print with --format csv.
std::string loopResponseCsv(const LoopResponse& r);

// What the loop drives: one output per sample, advanced by one held input.
class LoopPlant {
public:
    virtual ~LoopPlant() = default;
    virtual double output() const = 0;
    virtual double step(double u) = 0;
    virtual void reset(double u0) = 0;
};

// A core/ident model as a LoopPlant (its exact ZOH discretization).
class LinearPlant final : public LoopPlant {
public:
    LinearPlant(const ident::TransferFunction& g, double ts) : sim_(g, ts) {}
    double output() const override { return sim_.output(); }
    double step(double u) override { return sim_.step(u); }
    void reset(double u0) override { sim_.reset(u0); }

private:
    ident::ZohSimulator sim_;
};

// f(t, r) -> feedforward added to the PID output before the limits. Called once with
// (-ts, r at rest) before the first sample, then once per sample in order, so a stateful
// feedforward (a hysteresis inverse) may keep its state.
using Feedforward = std::function<double(double t, double r)>;

// Runs the loop with a Pid built from gains and the options' limits; the plant is reset
// to rest under options.initialInput first. Throws std::invalid_argument from
// ident::ZohSimulator for a model it cannot simulate.
LoopResponse simulateClosedLoop(const ident::TransferFunction& g, const PidGains& gains,
                                const LoopOptions& options, const Feedforward& ff = {});
LoopResponse simulateClosedLoop(LoopPlant& plant, const PidGains& gains, const LoopOptions& options,
                                const Feedforward& ff = {});
// The same into a response kept by the caller: its vectors are reused when the length
// does not change, which is what makes a re-simulation per GUI slider move cheap (fresh
// buffers of 10,000 samples cost more in page faults than the simulation itself).
void simulateClosedLoop(LoopPlant& plant, const PidGains& gains, const LoopOptions& options,
                        LoopResponse* out, const Feedforward& ff = {});
void simulateClosedLoop(const ident::TransferFunction& g, const PidGains& gains,
                        const LoopOptions& options, LoopResponse* out, const Feedforward& ff = {});

struct StepMetrics {
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    double riseTime = nan;              // 10 % -> 90 % of the step, s (NaN: never reached)
    double overshootPercent = 0;        // above the final value, % of the step
    double undershootPercent = 0;       // below the initial value (against the step), %
    double settlingTime = nan;          // last exit from the 2 % band, s after the step (NaN:
                                        // still outside at the end of the record)
    double steadyStateError = 0;        // r - y at the end of the record (mean of the last 1 %)
    double iae = 0, ise = 0, itae = 0;  // of e = r - y, from the step on, t from the step
    double peakU = 0;                   // max |u|
    double timeInSaturation = 0;        // s
    // Where the output saturated: the first and the last saturated sample, s after the
    // step (NaN: never), and the time at each limit.
    double saturationStart = nan, saturationEnd = nan;
    double timeAtUpperLimit = 0, timeAtLowerLimit = 0;
    bool saturates() const { return timeInSaturation > 0; }
};

// "" when the metrics saw no saturation; otherwise e.g. "saturates at the upper limit
// from 0 s to 141.3 s (97.2 s in all)", the words piezoctl prints.
std::string saturationText(const StepMetrics& m);

// Metrics of a step response: the step at reference.start, from y(start) to final, the
// reference's final value (the setpoint) unless finalValue is given (open-loop responses).
StepMetrics stepMetrics(const LoopResponse& response, double stepTime = 0.0,
                        double finalValue = std::numeric_limits<double>::quiet_NaN(),
                        double band = 0.02);

// Root-mean-square and max of r - y over samples with t in [from, to], in % of range.
struct TrackingError {
    double rmsPercent = 0, maxPercent = 0;
};
TrackingError trackingError(const LoopResponse& response, double from, double to, double range);

}  // namespace piezo::control

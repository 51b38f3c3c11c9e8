#pragma once
// PID tuning from an identified core/ident model. Every method returns gains in the
// parallel form of pid.h with the setpoint weights b = c = 1 (the error-feedback form
// C(s) the paper's gains belong to, see docs/control.md) and the metrics it predicts:
// a simulated unit step of the discrete loop and the continuous loop's margins. The
// two-degree-of-freedom method adds a reference path (reference_shaper.h).
#include "control/closed_loop.h"
#include "control/loop_analysis.h"
#include "control/performance_limits.h"
#include "control/pid.h"
#include "control/prandtl_ishlinskii.h"
#include "control/reference_shaper.h"
#include "ident/transfer_function.h"

#include <limits>
#include <string>

namespace piezo::control {

enum class TuningMethod {
    Paper,        // kp = 0.25, ki = 0.005, kd = 1 (section IV-C), n = 100 rad/s
    PhaseMargin,  // pidtune-like: the widest crossover meeting the phase margin and Ms
    Itae,         // min ITAE of the step under overshoot and Ms constraints
    Simc,         // Skogestad's SIMC PI rules on a first-order-plus-delay reduction
    // Two degrees of freedom: the feedback (kp, ki, kd, n on the error) for the least IAE
    // after a step load disturbance at the plant input under Ms; the reference path
    // (ReferenceFilter: impulse shaper, Fr = G/K, Fu = 1/K) from a linear program over
    // the feedforward input, for the earliest settling under the undershoot, overshoot
    // and input-range limits. Needs a stable model.
    TwoDof,
};

// "paper", "pm", "itae", "simc", "2dof"; false for anything else.
bool parseTuningMethod(const std::string& text, TuningMethod* method);
const char* tuningMethodName(TuningMethod m);

struct TuningOptions {
    double phaseMarginDeg = 60;      // pm
    double maxOvershootPercent = 5;  // itae
    // itae: the inverse response a right-half-plane zero forces. ITAE alone weighs early
    // errors lightly and buys speed with the derivative kick of the error-feedback form:
    // on eq. (1) a 50 % dip and a peak input 5.5x the final one. The default is the
    // paper's own dip with its gains on eq. (1) (10.2 %), so the default design is no
    // worse there; infinity lifts the bound.
    double maxUndershootPercent = 10.2;
    // pm and itae; NaN = the method's default, defaultMaxMs().
    double maxMs = std::numeric_limits<double>::quiet_NaN();
    double ts = 0.01;  // s, of the discrete loop whose step is predicted
    // The actuator's range and where the loop starts in it: the output at rest before the
    // step (DAC codes; NaN: not known, the designs and predictions are unlimited as
    // before), the step asked (units of y, counts) and the range [uMin, uMax] (the DAC's
    // 0..65535). With a rest output every prediction is that step with the output clamped
    // to the range and the Pid's back-calculation anti-windup, as the device runs it
    // (metrics per unit step still: the loop is linear but for the limits, which scale
    // with the step); itae's search sees the same, and 2dof's reference path keeps its
    // feedforward inside the headroom (InputHeadroom) instead of maxInputRatio.
    double restOutput = std::numeric_limits<double>::quiet_NaN();
    double step = 1.0;
    double uMin = 0.0, uMax = 65535.0;
    // 2dof: the feedforward input of a step stays within [u0, u0 + maxInputRatio x (its
    // final change)] (it never moves against the step). NaN: 3 without a rest output;
    // with one, the headroom alone (a finite value then caps it as well).
    double maxInputRatio = std::numeric_limits<double>::quiet_NaN();
    // The least (returnMin) and the greatest (returnMax) output the loop can come back to
    // once it has moved in the step's direction, in the units of uMin/uMax; NaN: the range
    // itself. Through a hysteresis inverse (the cascade form) the plant has memory: after
    // a rise the least target code 0 reaches is above where the loop started from rest at
    // 0 V (hysteresisReturn gives it), and a feedforward asking for less is clamped on the
    // device though the linear prediction never saw a limit. 2dof keeps its feedforward
    // levels past the return limit of the step's direction.
    double returnMin = std::numeric_limits<double>::quiet_NaN();
    double returnMax = std::numeric_limits<double>::quiet_NaN();
};

// The room the range leaves a step from the rest output: codes above and below the rest
// output, the step's final input change (step / K, codes), and the range in units of that
// change (ratioMin <= 0 < 1 <= ratioMax: the input as a multiple of its final change, 0 at
// rest, 1 at the end). Unknown (known = false) without a rest output.
struct InputHeadroom {
    static constexpr double inf = std::numeric_limits<double>::infinity();
    bool known = false;
    double restOutput = 0, above = 0, below = 0;  // codes
    double finalChange = 0;                       // codes
    double dcGain = 1;                            // K of the model, counts per code
    double ratioMin = -inf, ratioMax = inf;
    // How far back the input may come after its first move (TuningOptions::returnMin/Max
    // of the side the step leaves), as a ratio: ratioMin, or above it through a hysteresis.
    double returnRatioMin = -inf;
    // The range as limits of a unit step's simulation (u about rest per unit of the step).
    PidLimits unitLimits() const;
    // The same in codes about the rest point for the step itself.
    PidLimits limits() const { return {-below, above, 0.0}; }
};
// Empty and known = false without a rest output; error set (naming the field) when the rest
// output lies outside the range, the step is zero or not finite, or the step's final input
// (rest + step / K) lies outside the range.
InputHeadroom inputHeadroom(const ident::TransferFunction& g, const TuningOptions& options,
                            std::string* error);

// A design through the channel's PI inverse, for the form the servo runs it in
// (SERV:HYST:MODE), from a model identified through the inverse (a step test by SOUR:POS,
// its input the sweep line's codes: target = slope x code + intercept) and the target
// range of the channel's PI model at its rest (hysteresisTargetRange):
//   Cascade      the Pid's output is a target: the model per target count (g / slope),
//                rest, range and return limit in counts of target;
//   Feedforward  the Pid's output is codes: the model as identified, the DAC's range about
//                the rest code, the return limit the same share of the step as a target.
// Either way a 2dof feedforward keeps off the targets the stack cannot come back to; when
// the range was taken for a rise below the top (range.peak < range.max), its feedforward
// also stays below that peak (maxInputRatio), for which that return limit holds.
struct InverseDesign {
    ident::TransferFunction model;
    TuningOptions options;
};
InverseDesign designThroughInverse(const ident::TransferFunction& lineModel, double slope,
                                   const HysteresisTargetRange& range, double restCode,
                                   HysteresisMode mode, TuningOptions options);

// The sensitivity-peak bound a method uses when TuningOptions::maxMs is NaN: 1.8 for pm
// (pidtune's robustness), 1.6 for itae and 2dof. ITAE under the undershoot bound and Ms <= 1.65 or
// more leaves a slow sag a little below the 2 % band on eq. (1) (settling ~500 s); at
// Ms <= 1.6 it stays inside and the design settles in 276 s (docs/control.md).
double defaultMaxMs(TuningMethod method);

// A first-order-plus-delay model K e^{-theta s} / (tau s + 1).
struct Fopdt {
    double gain = 0, timeConstant = 0, delay = 0;
};
// Least-squares fit of the FOPDT step response to the model's step response (DC gain
// kept exact). For an inverse response (RHP zero) the dip becomes part of the delay,
// as Skogestad's half rule would put it.
Fopdt fitFopdt(const ident::TransferFunction& g);

// The loop's answer to a unit step load disturbance at the plant input (u + 1 from t = 0,
// reference at rest), in % of the disturbance's open-loop static effect K x 1.
struct DisturbanceMetrics {
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    double peakPercent = nan;   // largest |y| deviation
    double recoveryTime = nan;  // s: last time |y| is above 2 % (NaN: not back in the record)
    double iae = nan;           // integral of |y| (units of y times s per unit of u)
};
DisturbanceMetrics disturbanceMetrics(const ident::TransferFunction& g, const PidGains& gains,
                                      double ts);

struct TuningResult {
    bool ok = false;
    std::string error;  // when !ok: why no design was found
    std::string note;   // how the design was reached (constraint active, model reduction)
    TuningMethod method = TuningMethod::Paper;
    PidGains gains;
    StepMetrics step;                // unit step, unlimited output, at options.ts
    LoopMargins margins;             // of sampledLoopModel(g, options.ts)
    double duration = 0;             // s, of the predicted step
    ReferenceFilter reference;       // 2dof: the reference path; empty for 1-DOF designs
    DisturbanceMetrics disturbance;  // of the feedback part
    // The RHP-zero limit (performance_limits.h) at the predicted step's undershoot: no
    // controller settles before limit.settlingTime with that undershoot.
    SettlingLimit limit;
    double undershootBoundPercent = 0;  // the least undershoot for the predicted settling
    // The range of TuningOptions (known with a rest output); step.saturates() says whether
    // the prediction saturated in it, saturationText(step) where and how long.
    InputHeadroom headroom;
    // 2dof: "" when the design met the undershoot bound at its pace within the range;
    // otherwise, in words, what the range cost (the best in-range design is returned).
    std::string rangeLimited;
};

PidGains paperGains();
// The paper's eq. (1), G(s) = (-0.024 s + 5.7117e-4) / (s^2 + 0.0277 s + 4.3183e-4), DAC
// codes -> sensor counts, time in seconds: the model its gains were tuned on.
ident::TransferFunction paperModel();

// The model the margins of a loop sampled every ts are computed on: g with the ZOH's
// half sample of extra delay.
ident::TransferFunction sampledLoopModel(const ident::TransferFunction& g, double ts);

// suggestedStepDuration of the feedback gains, after the reference path's last impulse
// (a step through the shaper arrives in parts until then).
double suggestedStepDuration(const ident::TransferFunction& g, const PidGains& gains,
                             const ReferenceFilter& reference);

// The predicted metrics of any gains, as the tuning methods report them: the step of the
// discrete loop at ts, the margins of sampledLoopModel(g, ts).
void predict(const ident::TransferFunction& g, const PidGains& gains, double ts,
             TuningResult* result);
// The same with a reference path (empty: as above).
void predict(const ident::TransferFunction& g, const PidGains& gains,
             const ReferenceFilter& reference, double ts, TuningResult* result);
// The same with the output limited (a unit step's limits, InputHeadroom::unitLimits) and
// the Pid's back-calculation anti-windup, as the device runs it.
void predict(const ident::TransferFunction& g, const PidGains& gains,
             const ReferenceFilter& reference, double ts, const PidLimits& unitLimits,
             TuningResult* result);

// What an operator tuning by hand looks at for one set of gains (the tuning page of the
// GUI redraws it on every edit): the discrete loop's step response with the device's
// output limits, its metrics, the margins of sampledLoopModel(g, ts) and the loop's Bode
// and sensitivity curves on the same model.
// The longest record predictLoop simulates, samples: long enough for eq. (1)'s slow loop
// at 10 ms, short enough to redraw on every edit.
inline constexpr int kMaxPredictionSamples = 200000;
struct PredictionOptions {
    static constexpr double inf = std::numeric_limits<double>::infinity();
    double ts = 0.01;                  // s, the servo's sample time
    double duration = 0;               // s; 0: suggestedStepDuration of the gains and path
    double amplitude = 1.0;            // the step, units of y (counts)
    PidLimits limits{-inf, inf, 0.0};  // the output range about the rest point (codes)
    AntiWindup antiWindup = AntiWindup::BackCalculation;
    int bodePoints = 300;
    // The reference path the step goes through (2dof designs); empty: the Pid sees the
    // step itself. It changes the step only: margins and Bode are the feedback's.
    ReferenceFilter reference;
};
struct LoopPrediction {
    LoopResponse step;  // t from the step, r, y, u about the rest point
    StepMetrics metrics;
    LoopMargins margins;
    std::vector<BodePoint> bode;
    double duration = 0;
};
// Reuses out's buffers when the length does not change (a re-prediction per slider move).
// Throws std::invalid_argument for gains validatePidGains refuses, a reference path
// validateReferenceFilter refuses or a model the ZOH simulation cannot take.
void predictLoop(const ident::TransferFunction& g, const PidGains& gains,
                 const PredictionOptions& options, LoopPrediction* out);

TuningResult tunePid(const ident::TransferFunction& g, TuningMethod method,
                     const TuningOptions& options = {});

}  // namespace piezo::control

#pragma once
// Rate-independent hysteresis as a Prandtl-Ishlinskii model: a weighted sum of play
// (backlash) operators,
//   y = offset + sum_i w_i z_i,   z_i[k] = max(x[k] - r_i, min(x[k] + r_i, z_i[k-1])),
// with r_0 = 0 < r_1 < ... (the r_0 operator is the linear part) and w_0 > 0, w_i >= 0,
// which makes the model invertible; its inverse is again a PI model (Kuhnen 2003) and
// is computed exactly, not by iteration. The plant of the virtual controller calls
// update() on every servo tick: it allocates nothing.
#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace piezo::control {

class PrandtlIshlinskiiInverse;

// The forward hysteresis model: input (volts or DAC codes) -> output (displacement).
class PrandtlIshlinskii {
public:
    // thresholds ascending from 0, weights of the same size; returns an empty model
    // (operators() == 0, update() returns offset) when they do not fit together.
    PrandtlIshlinskii(std::vector<double> thresholds, std::vector<double> weights,
                      double offset = 0.0);
    PrandtlIshlinskii() = default;

    // Thresholds r_i = i range / (2 operators): a play of width 2 r is only ever
    // reversed inside a sweep of the full range when r < range / 2.
    static std::vector<double> uniformThresholds(int operators, double inputRange);

    // A model whose first 0 -> inputRange -> 0 sweep from reset(0) rises from 0 to
    // inputRange (unit average slope) and shows a loop whose widest vertical opening
    // is loopWidthFraction of that output range. Weights: w_0 for the linear part and
    // an equal weight for every other operator, their ratio found by bisection.
    // Returns an empty model when the fraction cannot be reached with that many
    // operators (at most about 0.5 - 1/(2 operators)).
    static PrandtlIshlinskii withLoopWidth(int operators, double inputRange,
                                           double loopWidthFraction);

    double update(double input);
    void reset(double input);  // every play at rest at input: no memory of earlier motion
    double output() const { return output_; }

    int operators() const { return static_cast<int>(thresholds_.size()); }
    const std::vector<double>& thresholds() const { return thresholds_; }
    const std::vector<double>& weights() const { return weights_; }
    const std::vector<double>& states() const { return states_; }
    double offset() const { return offset_; }
    bool invertible() const;  // w_0 > 0 and every other weight >= 0
    // The exact inverse, at rest at this model's offset (reset(0)'s output).
    PrandtlIshlinskiiInverse inverse() const;
    // The exact inverse in the state that continues this model's present memory: fed the
    // outputs this model would give from here on, it returns their inputs, turning points
    // of the past included. An inverse reset at rest would forget them (Kuhnen 2003: the
    // inverse play i holds S_i z_i + sum_{j>i} w_j z_j, S_i = w_0 + ... + w_i).
    PrandtlIshlinskiiInverse inverseAtState() const;
    // The same into an inverse of this model (inverse() or inverseAtState() of it), without
    // allocating: its states are set to continue this model's present memory.
    void continueInverse(PrandtlIshlinskiiInverse& inverse) const;

    // Widest vertical opening between the descending and the ascending branch of a
    // 0 -> inputRange -> 0 sweep from reset(0), as a fraction of the sweep's output
    // range. Runs on a copy; the model's state is untouched.
    double sweepLoopWidth(double inputRange, int pointsPerBranch = 2000) const;

private:
    std::vector<double> thresholds_, weights_, states_;
    double offset_ = 0;
    double output_ = 0;
};

// The exact inverse: desired output -> the input that makes the forward model produce
// it. Same update()/reset() contract as the forward model, allocation-free too.
class PrandtlIshlinskiiInverse {
public:
    PrandtlIshlinskiiInverse() = default;
    // An empty inverse (operators() == 0) returns its offset-free input unchanged.
    double update(double desiredOutput);
    // Consistent with PrandtlIshlinskii::reset(x): reset(forward output at rest at x)
    // makes the next update() start from input x.
    void reset(double desiredOutput);
    int operators() const { return static_cast<int>(thresholds_.size()); }
    const std::vector<double>& thresholds() const { return thresholds_; }
    const std::vector<double>& weights() const { return weights_; }
    double output() const { return output_; }

private:
    friend class PrandtlIshlinskii;
    std::vector<double> thresholds_, weights_, states_;
    double offset_ = 0;  // of the forward model, removed before the inverse plays
    double output_ = 0;
};

// Empty when a model can run on the device as a channel's hysteresis feedforward: 1 to
// kMaxHysteresisOperators operators, thresholds finite, ascending from 0 and within
// [0, inputRange], weights finite with w_0 > 0 and the others >= 0 (invertible), a finite
// offset. Otherwise one sentence naming the first value that is wrong.
constexpr int kMaxHysteresisOperators = 64;
std::string validateHysteresisModel(const std::vector<double>& thresholds,
                                    const std::vector<double>& weights, double offset,
                                    double inputRange);

// Where the targets of a loop through the inverse can go from rest at `restInput`, the
// rest approached from below (from rest at inputMin: a stack that rose to where it
// stands). Every figure is an output of the model (counts on the device):
//   rest       the target at rest;
//   min, max   what the range reaches on the loading curve (HysteresisFeedforward's
//              reachableMin/Max);
//   returnMin  the least target once the input has been at inputMax: inputMin then leaves
//              every play at its threshold, so the stack does not come back to where it
//              started from rest (after a rise over the whole range, by about half the
//              loop's width). A loop asking for less gets inputMin and a static error;
//   returnMax  the same at the top after a fall (equal to max for a PI model);
//   peak       the target the rise went to: rest + riseAbove on the loading curve, or max
//              (riseAbove NaN or beyond it). A small step's loop rises less than the range
//              allows and comes back further: returnMin is then nearer the start.
struct HysteresisTargetRange {
    double rest = 0, min = 0, max = 0, returnMin = 0, returnMax = 0, peak = 0;
};
HysteresisTargetRange hysteresisTargetRange(
    const PrandtlIshlinskii& model, double restInput, double inputMin, double inputMax,
    double riseAbove = std::numeric_limits<double>::quiet_NaN());

// A channel's hysteresis feedforward: the exact inverse of its PI model (input in the
// plant's input units, DAC codes on the device; output in its output units, sensor
// counts), one implementation for the device's servo and every simulation.
//   - observe(u) every sample with the input the plant was given keeps a copy of the
//     forward model in the plant's memory, whatever drove it (a voltage, a sequence, the
//     Pid);
//   - engage() starts the inverse from that memory (PrandtlIshlinskii::inverseAtState),
//     so switching the feedforward on does not forget the loop's past turning points;
//   - inputFor(target) is then the input whose steady state is target, within the input's
//     limits: a target beyond what the limits reach gives the limit, and the inverse's
//     memory then holds the limit too (not an input the plant could never be given, which
//     would bend every later branch).
// Allocation-free after construction, engage() aside.
class HysteresisFeedforward {
public:
    HysteresisFeedforward() = default;  // no model: inputFor(target) returns target
    // The model at rest at `input` (no memory of earlier motion); inputs limited to
    // [inputMin, inputMax] (the device: its DAC's 0..65535).
    HysteresisFeedforward(PrandtlIshlinskii model, double input,
                          double inputMin = -std::numeric_limits<double>::infinity(),
                          double inputMax = std::numeric_limits<double>::infinity());

    bool hasModel() const { return model_.operators() > 0; }
    const PrandtlIshlinskii& model() const { return model_; }
    void observe(double appliedInput);
    void engage();
    double inputFor(double target);
    // The displacement the model gives at the inputs applied so far (what the cascade form's
    // Pid hands over from), and the targets the input range can reach at all: from rest at
    // inputMin to inputMax on the loading curve (finite limits only; else +-infinity).
    double presentOutput() const { return model_.output(); }
    double reachableMin() const;
    double reachableMax() const;

private:
    PrandtlIshlinskii model_;      // follows the applied inputs
    PrandtlIshlinskii commanded_;  // follows what inputFor returned since engage()
    PrandtlIshlinskiiInverse inverse_;
    double inputMin_ = -std::numeric_limits<double>::infinity();
    double inputMax_ = std::numeric_limits<double>::infinity();
};

// Result of fitting a PI model to a measured input/output record.
struct PrandtlIshlinskiiFit {
    PrandtlIshlinskii model;
    double rmsError = 0;  // same units as y
    double rmsErrorPercentOfRange = 0;
    std::string error;  // non-empty when the fit was impossible
};

// Identification from an up-down sweep (x, y sampled along it, the actuator at rest at
// x[0] before the first sample): thresholds uniform over the sweep's range, weights by
// non-negative least squares (Lawson-Hanson), a free offset. w_0 is kept >= 1e-3 of
// the total weight so that the inverse exists. The plays run over the whole record but
// only samples from firstFitted on enter the least squares (and rmsError): a sweep cycled
// until creep repeats itself is fitted on its last cycles, with the play states its
// first cycles left, which a record cut to those cycles would lose.
PrandtlIshlinskiiFit fitPrandtlIshlinskii(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                                          int operators = 10, Eigen::Index firstFitted = 0);

// Lawson-Hanson non-negative least squares: min |A w - b| subject to w >= 0.
Eigen::VectorXd nonNegativeLeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

}  // namespace piezo::control

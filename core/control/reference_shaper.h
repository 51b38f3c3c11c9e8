#pragma once
// The reference path of a two-degree-of-freedom servo, beside the one Pid: the operator's
// setpoint r passes through an impulse shaper S (a sum of delayed copies of r) and then
// two filters,
//   S:                  rs(t) = sum_j a_j r(t - t_j), sum_j a_j = 1
//   setpoint filter     Fr(s): rs -> the Pid's setpoint  (DC gain 1)
//   feedforward filter  Fu(s): rs -> added to the Pid's output
// so that u = Pid(Fr S r, y) + Fu S r. With Fr = G Fu for the plant's model G, the model's
// output follows Fr S r exactly and the Pid only corrects what the model misses; the
// feedback (margins, Ms, disturbance rejection) is the Pid's alone. The shaper's delays
// are rounded to whole samples; it keeps the last max(t_j) / ts samples of r.
//
// Both filters are exact ZOH discretizations (ident::ZohSimulator) of the setpoint held
// between samples, as the device changes it; a biproper filter is split into its direct
// term and a strictly proper rest. They work on r - r0 from the point r0 they were reset
// at, so switching the path on adds nothing while the setpoint rests: Fr gives r0 and Fu
// gives 0 there.
//
// The firmware's servo and every simulation (simulateClosedLoop) run servoUpdate(); a
// change of the reference path on a running loop goes through switchReferencePath(),
// which is bumpless (the next output continues the present one).
#include "control/pid.h"
#include "control/prandtl_ishlinskii.h"
#include "ident/transfer_function.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace piezo::control {

struct ShaperImpulse {
    double time = 0;       // s, >= 0
    double amplitude = 1;  // any sign; the amplitudes of a shaper sum to 1
};

struct ReferenceFilter {
    ident::TransferFunction setpoint;     // Fr; empty den: the filter is off (pass-through)
    ident::TransferFunction feedforward;  // Fu, in the units of u per unit of r; may be biproper
    std::vector<ShaperImpulse> impulses;  // S; empty: one impulse of 1 at t = 0 (no shaping)
    bool empty() const { return setpoint.den.empty(); }
};

// The same filter to the digits the device prints (times 12, amplitudes 15 significant):
// setpoint and feedforward coefficients and delays and the impulses, each relative 1e-9;
// two empty filters are the same. What a read-back is compared with, and what the tuning
// page calls an edit.
bool sameReferenceFilter(const ReferenceFilter& a, const ReferenceFilter& b);

// The most impulses and the longest shaper a filter may have.
constexpr std::size_t kMaxShaperImpulses = 256;
constexpr double kMaxShaperTimeS = 1e4;

// Empty when the filter can run: impulses at 0..kMaxShaperTimeS s with finite amplitudes
// summing to 1 (to 1e-9), at most kMaxShaperImpulses; both filters proper with finite coefficients,
// stable, any delay on Fr only and >= 0, Fr's DC gain 1 (to 1e-6) so the setpoint is reached, Fu's
// finite. Otherwise one sentence naming what is wrong. An empty filter (off) is valid.
std::string validateReferenceFilter(const ReferenceFilter& f);

// "NUM/DEN[:DELAY]" of a filter part (ident::parseTransferFunction's syntax, which also
// accepts biproper parts here), for the device's SCPI and piezoctl.
std::string referenceFilterText(const ident::TransferFunction& part);

// Parses what referenceFilterText writes: ident::parseTransferFunction's NUM/DEN[:DELAY],
// or a constant "A/B" (a degree-0 filter, e.g. Fu = 1/K). nullopt and one sentence in
// *error otherwise.
std::optional<ident::TransferFunction> parseReferenceFilterPart(const std::string& text,
                                                                std::string* error);

// The shaper's impulses as "T:A,T:A,..." (time in s, amplitude), every digit a double
// needs; empty for none. piezoctl's --impulses and the closed-loop experiment's `impulses`.
std::string shaperImpulsesText(const std::vector<ShaperImpulse>& impulses);

// Parses what shaperImpulsesText writes (blanks around the numbers allowed; empty text: no
// impulses). nullopt and one sentence naming the pair in *error otherwise. Whether the
// impulses can run is validateReferenceFilter's to say.
std::optional<std::vector<ShaperImpulse>> parseShaperImpulses(const std::string& text,
                                                              std::string* error);

// The time of the shaper's last impulse, s (0 without impulses): how much longer than
// the feedback's own response a step through the path takes.
double lastImpulseTime(const ReferenceFilter& f);

class ReferenceShaper {
public:
    ReferenceShaper() = default;  // off: update(r) returns {r, 0}
    // Throws std::invalid_argument with validateReferenceFilter's sentence, or when the
    // shaper would keep more than 2e6 samples.
    ReferenceShaper(const ReferenceFilter& f, double ts);

    bool active() const { return active_; }
    const ReferenceFilter& filter() const { return filter_; }

    // At rest at r: the next update(r) returns {r, 0}.
    void reset(double r);

    struct Output {
        double setpoint = 0, feedforward = 0;
    };
    // One sample with r held until the next; allocation-free. A non-finite r holds the
    // last output.
    Output update(double r);

    // The displacement an output's feedforward aims at: r0 + Fu S (r - r0) / Fu(0), the
    // feedforward in units of r (what a static inverse of the plant turns into an input);
    // the setpoint when the path is off or Fu has no DC gain.
    double feedforwardTarget(const Output& o) const {
        return feedforwardDcGain_ != 0.0 ? r0_ + o.feedforward / feedforwardDcGain_ : o.setpoint;
    }

private:
    struct Part {
        std::optional<ident::ZohSimulator> dynamic;  // strictly proper rest, none if zero
        double direct = 0;                           // the biproper part's direct term
        double step(double x);
        void reset();
    };
    static Part makePart(const ident::TransferFunction& g, double ts);

    double shaped(double x);

    ReferenceFilter filter_;
    Part setpoint_, feedforward_;
    std::vector<double> history_;  // ring of r - r0, newest at head_
    std::vector<std::size_t> lags_;
    std::size_t head_ = 0;
    bool active_ = false;
    double r0_ = 0;
    double feedforwardDcGain_ = 0;  // Fu(0); 0 when off or Fu has none
    Output last_;
};

// One servo sample: the reference path, then the Pid (extraFeedforward: added to the
// Pid's output, e.g. a study's own feedforward). The device's servo tick and
// simulateClosedLoop call exactly this.
inline double servoUpdate(Pid& pid, ReferenceShaper& shaper, double r, double y,
                          double extraFeedforward = 0.0) {
    const ReferenceShaper::Output s = shaper.update(r);
    return pid.update(s.setpoint, y, s.feedforward + extraFeedforward);
}

// The same with the channel's hysteresis feedforward engaged: the reference path's
// feedforward, as the displacement it aims at (feedforwardTarget), goes through the exact
// PI inverse, which gives the whole input the plant needs for it; the Pid adds only what
// the models miss (u = Pid(Fr S r, y) + PI^-1(r0 + Fu S (r - r0) / Fu(0)); without a
// reference path, u = Pid(r, y) + PI^-1(r)).
inline double servoUpdate(Pid& pid, ReferenceShaper& shaper, HysteresisFeedforward& hysteresis,
                          double r, double y) {
    const ReferenceShaper::Output s = shaper.update(r);
    return pid.update(s.setpoint, y, hysteresis.inputFor(shaper.feedforwardTarget(s)));
}

// How the channel's PI inverse joins the Pid (SERV<n>:HYST:MODE):
// - Feedforward: the form above, u = Pid(Fr S r, y) + PI^-1(target): the Pid's output, in
//   input units (DAC codes), bypasses the inverse, so the loop sees the stack's local slope
//   and it differs between operating points (steep at the loop's corners).
// - Cascade: u = PI^-1(target + Pid(Fr S r, y)): the Pid works in displacement units (its
//   output is counts of target) and the inverse gets the sum, so the loop sees the
//   compensated, near-linear plant at every operating point; design it on the plant
//   identified through the inverse (target counts -> counts). Its limits are the targets
//   the input range reaches (HysteresisFeedforward::reachableMin/Max).
enum class HysteresisMode { Feedforward, Cascade };
inline double servoUpdateCascade(Pid& pid, ReferenceShaper& shaper,
                                 HysteresisFeedforward& hysteresis, double r, double y) {
    const ReferenceShaper::Output s = shaper.update(r);
    return hysteresis.inputFor(pid.update(s.setpoint, y, shaper.feedforwardTarget(s)));
}

// Replaces the reference path of a running loop without a bump: the new path starts at
// rest at the present setpoint r, and the Pid hands over from its present output (its
// next output equals the last, before the limits and the slew). Gains go through
// Pid::setGains, which is bumpless by itself.
void switchReferencePath(Pid& pid, ReferenceShaper& shaper, ReferenceShaper next, double r,
                         double y);

}  // namespace piezo::control

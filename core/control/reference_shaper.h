#pragma once
// The reference path of a two-degree-of-freedom servo, beside the one Pid: the operator's
// setpoint r passes through two filters with one input,
//   setpoint filter     Fr(s): r -> the Pid's setpoint  (DC gain 1)
//   feedforward filter  Fu(s): r -> added to the Pid's output
// so that u = Pid(Fr r, y) + Fu r. With Fr = G Fu for the plant's model G, the model's
// output follows Fr r exactly and the Pid only corrects what the model misses; the
// feedback (margins, Ms, disturbance rejection) is the Pid's alone.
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
#include "ident/transfer_function.h"

#include <optional>
#include <string>

namespace piezo::control {

struct ReferenceFilter {
    ident::TransferFunction setpoint;     // Fr; empty den: the filter is off (pass-through)
    ident::TransferFunction feedforward;  // Fu, in the units of u per unit of r; may be biproper
    bool empty() const { return setpoint.den.empty(); }
};

// Empty when the filter can run: both proper with finite coefficients, stable, any delay
// on Fr only and >= 0, Fr's DC gain 1 (to 1e-6) so the setpoint is reached, Fu's finite.
// Otherwise one sentence naming what is wrong. An empty filter (off) is valid.
std::string validateReferenceFilter(const ReferenceFilter& f);

// "NUM/DEN[:DELAY]" of a filter part (ident::parseTransferFunction's syntax, which also
// accepts biproper parts here), for the device's SCPI and piezoctl.
std::string referenceFilterText(const ident::TransferFunction& part);

class ReferenceShaper {
public:
    ReferenceShaper() = default;  // off: update(r) returns {r, 0}
    // Throws std::invalid_argument with validateReferenceFilter's sentence.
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

private:
    struct Part {
        std::optional<ident::ZohSimulator> dynamic;  // strictly proper rest, none if zero
        double direct = 0;                           // the biproper part's direct term
        double step(double x);
        void reset();
    };
    static Part makePart(const ident::TransferFunction& g, double ts);

    ReferenceFilter filter_;
    Part setpoint_, feedforward_;
    bool active_ = false;
    double r0_ = 0;
    Output last_;
};

// One servo sample: the reference path, then the Pid (extraFeedforward: e.g. a hysteresis
// inverse). The device's servo tick and simulateClosedLoop call exactly this.
inline double servoUpdate(Pid& pid, ReferenceShaper& shaper, double r, double y,
                          double extraFeedforward = 0.0) {
    const ReferenceShaper::Output s = shaper.update(r);
    return pid.update(s.setpoint, y, s.feedforward + extraFeedforward);
}

// Replaces the reference path of a running loop without a bump: the new path starts at
// rest at the present setpoint r, and the Pid hands over from its present output (its
// next output equals the last, before the limits and the slew). Gains go through
// Pid::setGains, which is bumpless by itself.
void switchReferencePath(Pid& pid, ReferenceShaper& shaper, ReferenceShaper next, double r,
                         double y);

}  // namespace piezo::control

#include "control/tuning.h"

#include <QCoreApplication>
#include <QString>

#include "control/reference_design.h"
#include "math/enum_names.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace piezo::control {

namespace {
// The designs' notes in the window's language (lupdate reads this file).
struct TuningText {
    Q_DECLARE_TR_FUNCTIONS(piezo::control::Tuning)
};
QString num(double v, int digits = 6) {
    return QString::fromStdString(ident::formatNumber(v, digits));
}
}  // namespace

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Nelder-Mead on R^d; returns the best point found within maxEvals evaluations.
template <std::size_t D>
std::array<double, D> nelderMead(const std::function<double(const std::array<double, D>&)>& f,
                                 std::array<double, D> start, double step, int maxEvals) {
    using P = std::array<double, D>;
    std::array<P, D + 1> x;
    std::array<double, D + 1> fx;
    for (std::size_t i = 0; i <= D; ++i) {
        x[i] = start;
        if (i > 0)
            x[i][i - 1] += step;
        fx[i] = f(x[i]);
    }
    int evals = static_cast<int>(D) + 1;
    auto lerp = [](const P& a, const P& b, double t) {
        P r;
        for (std::size_t k = 0; k < D; ++k)
            r[k] = a[k] + t * (b[k] - a[k]);
        return r;
    };
    while (evals < maxEvals) {
        std::array<std::size_t, D + 1> idx;
        for (std::size_t i = 0; i <= D; ++i)
            idx[i] = i;
        std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return fx[a] < fx[b]; });
        const std::size_t best = idx[0], worst = idx[D], second = idx[D - 1];
        if (std::abs(fx[worst] - fx[best]) <= 1e-10 * (std::abs(fx[best]) + 1e-30)) {
            double spread = 0;
            for (std::size_t k = 0; k < D; ++k)
                spread = std::max(spread, std::abs(x[worst][k] - x[best][k]));
            if (spread < 1e-8)
                break;
        }
        P centroid{};
        for (std::size_t i = 0; i <= D; ++i)
            if (i != worst)
                for (std::size_t k = 0; k < D; ++k)
                    centroid[k] += x[i][k] / D;
        const P xr = lerp(centroid, x[worst], -1.0);
        const double fr = f(xr);
        ++evals;
        if (fr < fx[best]) {
            const P xe = lerp(centroid, x[worst], -2.0);
            const double fe = f(xe);
            ++evals;
            if (fe < fr) {
                x[worst] = xe;
                fx[worst] = fe;
            } else {
                x[worst] = xr;
                fx[worst] = fr;
            }
        } else if (fr < fx[second]) {
            x[worst] = xr;
            fx[worst] = fr;
        } else {
            const bool outside = fr < fx[worst];
            const P xc = lerp(centroid, outside ? xr : x[worst], 0.5);
            const double fc = f(xc);
            ++evals;
            if (fc < std::min(fr, fx[worst])) {
                x[worst] = xc;
                fx[worst] = fc;
            } else {
                for (std::size_t i = 0; i <= D; ++i)
                    if (i != best) {
                        x[i] = lerp(x[best], x[i], 0.5);
                        fx[i] = f(x[i]);
                        ++evals;
                    }
            }
        }
    }
    std::size_t best = 0;
    for (std::size_t i = 1; i <= D; ++i)
        if (fx[i] < fx[best])
            best = i;
    return x[best];
}

// Slowest decay rate of the plant (rad/s), its time scale for horizons: |Re p|, so that a
// lightly damped resonance counts by its decay, not by its frequency.
double plantRate(const ident::TransferFunction& g) {
    double slowest = kInf;
    for (const auto& p : g.poleValues()) {
        const double rate = std::abs(p.real()) > 0 ? std::abs(p.real()) : std::abs(p);
        if (rate > 0)
            slowest = std::min(slowest, rate);
    }
    if (!std::isfinite(slowest))
        slowest = g.delay > 0 ? 1.0 / g.delay : 1.0;
    return slowest;
}

// The derivative filter of a design: a tenth of the derivative time (Nstd = 10), within
// what the sample rate can represent.
double designFilter(double kp, double kd, double ts) {
    const double nyquist = kPi / ts;
    if (kd <= 0 || kp <= 0)
        return std::min(100.0, nyquist);
    return std::min(10.0 * kp / kd, nyquist);
}

PidGains errorFeedback(double kp, double ki, double kd, double n) {
    PidGains g;
    g.kp = kp;
    g.ki = ki;
    g.kd = kd;
    g.n = n;
    g.b = 1;
    g.c = 1;
    return g;
}

// The searches' parameterization: log kp, log ki, log kd, with the design's filter.
PidGains logGainFeedback(const std::array<double, 3>& p, double ts) {
    const double kp = std::exp(p[0]), ki = std::exp(p[1]), kd = std::exp(p[2]);
    return errorFeedback(kp, ki, kd, designFilter(kp, kd, ts));
}

/// What the itae and 2dof searches make of one stable candidate: the figure it minimises
/// and how far the candidate is outside the bounds (0: inside). A violation of nullopt
/// means "not a candidate": the figure is the cost as it stands and the candidate is never
/// the result (a step that does not settle, say, still steers the search towards ones
/// that do).
struct CandidateCost {
    double figure = 0;
    std::optional<double> violation;
};

/// The shape of a log-gain search: the simplex of the first round and of the two after it,
/// and the iterations of each.
struct LogGainSearch {
    double firstStep = 0.5;
    double laterStep = 0.15;
    int iterations = 300;
};

/// The itae and 2dof designs' search: Nelder-Mead over log(kp, ki, kd) from each seed with
/// ki > 0 (a zero kp or kd starts small instead), three rounds each. An unstable loop on
/// the delayed model `gd` costs 1e30; a stable one its figure, times 1 + 200 v + 1e4 v^2
/// for a violation v. The result is the least figure with no violation (nullopt: none).
std::optional<PidGains> searchLogGains(const std::vector<PidGains>& seeds, double rate, double ts,
                                       const ident::TransferFunction& gd,
                                       const LogGainSearch& shape,
                                       const std::function<CandidateCost(const PidGains&)>& eval) {
    double bestJ = kInf;
    std::optional<PidGains> best;
    auto cost = [&](const std::array<double, 3>& p) {
        const PidGains c = logGainFeedback(p, ts);
        if (!closedLoopStable(gd, c))
            return 1e30;
        const CandidateCost k = eval(c);
        if (!k.violation)
            return k.figure;
        const double v = *k.violation;
        const double j = k.figure * (1.0 + 200.0 * v + 1e4 * v * v);
        if (v == 0 && j < bestJ) {
            bestJ = j;
            best = c;
        }
        return j;
    };
    for (const PidGains& c : seeds) {
        if (!(c.ki > 0))
            continue;
        const double kp = c.kp > 0 ? c.kp : 1e-3 * c.ki / rate;
        const double kd = c.kd > 0 ? c.kd : 0.01 * kp / rate;
        std::array<double, 3> p{std::log(kp), std::log(c.ki), std::log(kd)};
        for (int round = 0; round < 3; ++round)
            p = nelderMead<3>(cost, p, round == 0 ? shape.firstStep : shape.laterStep,
                              shape.iterations);
    }
    return best;
}

}  // namespace

constexpr math::EnumName<TuningMethod> kTuningMethodNames[] = {
    {TuningMethod::Paper, "paper"}, {TuningMethod::PhaseMargin, "pm"}, {TuningMethod::Itae, "itae"},
    {TuningMethod::Simc, "simc"},   {TuningMethod::TwoDof, "2dof"},
};

bool parseTuningMethod(const std::string& text, TuningMethod* method) {
    const auto m = math::valueOf(kTuningMethodNames, text);
    if (m)
        *method = *m;
    return m.has_value();
}

const char* tuningMethodName(TuningMethod m) {
    return math::nameOf(kTuningMethodNames, m);
}

double defaultMaxMs(TuningMethod method) {
    return method == TuningMethod::Itae || method == TuningMethod::TwoDof ? 1.6 : 1.8;
}

PidGains paperGains() {
    return errorFeedback(0.25, 0.005, 1.0, 100.0);
}

ident::TransferFunction paperModel() {
    ident::TransferFunction g;
    g.num = {-0.024, 5.7117e-4};
    g.den = {1.0, 0.0277, 4.3183e-4};
    return g;
}

Fopdt fitFopdt(const ident::TransferFunction& g) {
    Fopdt f;
    f.gain = g.dcGain();
    const double horizon = 20.0 / plantRate(g) + 2.0 * g.delay;
    const int n = 2000;
    const double ts = horizon / n;
    const Eigen::VectorXd y = ident::simulate(g, Eigen::VectorXd::Ones(n + 1), ts);
    auto sse = [&](const std::array<double, 2>& p) {
        const double tau = std::exp(p[0]), theta = std::exp(p[1]);
        double s = 0;
        for (int k = 0; k <= n; ++k) {
            const double t = k * ts;
            const double m = t > theta ? f.gain * (1.0 - std::exp(-(t - theta) / tau)) : 0.0;
            s += (y(k) - m) * (y(k) - m);
        }
        return s;
    };
    const double t0 = 1.0 / plantRate(g);
    const auto best = nelderMead<2>(sse, {std::log(t0), std::log(0.1 * t0 + g.delay)}, 0.5, 600);
    f.timeConstant = std::exp(best[0]);
    f.delay = std::exp(best[1]);
    return f;
}

ident::TransferFunction sampledLoopModel(const ident::TransferFunction& g, double ts) {
    ident::TransferFunction d = g;
    d.delay += 0.5 * ts;
    return d;
}

DisturbanceMetrics disturbanceMetrics(const ident::TransferFunction& g, const PidGains& gains,
                                      double ts) {
    DisturbanceMetrics d;
    LoopOptions o;
    o.ts = ts;
    o.duration = std::min(suggestedStepDuration(g, gains), 2e6 * ts);
    o.reference.amplitude = 0.0;
    o.inputDisturbance = 1.0;
    o.inputDisturbanceTime = 0.0;
    const LoopResponse r = simulateClosedLoop(g, gains, o);
    const double effect = std::abs(g.dcGain());
    if (!(effect > 0) || !std::isfinite(effect))
        return d;
    double peak = 0, iae = 0;
    Eigen::Index last = -1;
    for (Eigen::Index k = 0; k < r.y.size(); ++k) {
        const double dev = std::abs(r.y(k));
        peak = std::max(peak, dev);
        if (k > 0)
            iae += 0.5 * ts * (std::abs(r.y(k - 1)) + dev);
        if (dev > 0.02 * effect)
            last = k;
    }
    d.peakPercent = 100.0 * peak / effect;
    d.iae = iae;
    if (last < 0)
        d.recoveryTime = 0.0;
    else if (last < r.y.size() - 1)
        d.recoveryTime = r.t(last + 1);
    return d;
}

double suggestedStepDuration(const ident::TransferFunction& g, const PidGains& gains,
                             const ReferenceFilter& reference) {
    return lastImpulseTime(reference) + suggestedStepDuration(g, gains);
}

void predict(const ident::TransferFunction& g, const PidGains& gains, double ts, TuningResult* r) {
    predict(g, gains, ReferenceFilter{}, ts, r);
}

void predict(const ident::TransferFunction& g, const PidGains& gains,
             const ReferenceFilter& reference, double ts, TuningResult* r) {
    predict(g, gains, reference, ts, PidLimits{-kInf, kInf, 0.0}, r);
}

PidLimits InputHeadroom::unitLimits() const {
    if (!known || finalChange == 0.0)
        return {-inf, inf, 0.0};
    // u_unit = u / step and u = r x finalChange = r x step / K: u_unit = r / K.
    return {ratioMin / dcGain, ratioMax / dcGain, 0.0};
}

InputHeadroom inputHeadroom(const ident::TransferFunction& g, const TuningOptions& o,
                            std::string* error) {
    InputHeadroom h;
    error->clear();
    if (std::isnan(o.restOutput))
        return h;
    auto codes = [](double v) { return ident::formatNumber(v, 6); };
    if (!std::isfinite(o.uMin) || !std::isfinite(o.uMax) || !(o.uMin < o.uMax)) {
        *error = "the output range must be finite with its minimum below its maximum";
        return h;
    }
    if (!std::isfinite(o.restOutput) || o.restOutput < o.uMin || o.restOutput > o.uMax) {
        *error = "the rest output (" + codes(o.restOutput) + " codes) must lie within " +
                 codes(o.uMin) + ".." + codes(o.uMax) + " codes";
        return h;
    }
    if (!std::isfinite(o.step) || o.step == 0.0) {
        *error = "the step must be a finite, non-zero number of counts";
        return h;
    }
    const double k = g.dcGain();
    if (!(k > 0) || !std::isfinite(k)) {
        *error = "the input range needs a finite, positive DC gain";
        return h;
    }
    h.dcGain = k;
    h.restOutput = o.restOutput;
    h.above = o.uMax - o.restOutput;
    h.below = o.restOutput - o.uMin;
    h.finalChange = o.step / k;
    const double end = o.restOutput + h.finalChange;
    if (end < o.uMin || end > o.uMax) {
        *error = "the step of " + codes(o.step) + " counts needs a final input of " + codes(end) +
                 " codes, outside " + codes(o.uMin) + ".." + codes(o.uMax) +
                 " from the rest output " + codes(o.restOutput) + " codes";
        return h;
    }
    const double a = (o.uMin - o.restOutput) / h.finalChange;
    const double b = (o.uMax - o.restOutput) / h.finalChange;
    h.ratioMin = std::min(a, b);
    h.ratioMax = std::max(a, b);
    h.returnRatioMin = h.ratioMin;
    // The return limit of the side the step leaves: below the rest for a rise, above it
    // for a fall (in ratios, both are the lower side).
    const double back = o.step > 0 ? o.returnMin : o.returnMax;
    if (!std::isnan(back)) {
        if (!std::isfinite(back) || back < o.uMin || back > o.uMax) {
            *error = "the return limit (" + codes(back) + " codes) must lie within " +
                     codes(o.uMin) + ".." + codes(o.uMax) + " codes";
            return h;
        }
        const double r = (back - o.restOutput) / h.finalChange;
        if (!(r < 1.0)) {
            *error = "the return limit (" + codes(back) +
                     " codes) lies beyond the step's final input (" + codes(end) +
                     " codes): the step cannot settle";
            return h;
        }
        h.returnRatioMin = std::max(h.ratioMin, r);
    }
    h.known = true;
    return h;
}

InverseDesign designThroughInverse(const ident::TransferFunction& lineModel, double slope,
                                   const HysteresisTargetRange& range, double restCode,
                                   HysteresisMode mode, TuningOptions o) {
    InverseDesign d{lineModel, o};
    if (mode == HysteresisMode::Cascade) {
        for (double& b : d.model.num)
            b /= slope;
        d.options.restOutput = range.rest;
        d.options.uMin = range.min;
        d.options.uMax = range.max;
        d.options.returnMin = range.returnMin;
        d.options.returnMax = range.returnMax;
    } else {
        d.options.restOutput = restCode;
        d.options.returnMin =
            std::clamp(restCode + (range.returnMin - range.rest) / slope, o.uMin, o.uMax);
        d.options.returnMax =
            std::clamp(restCode + (range.returnMax - range.rest) / slope, o.uMin, o.uMax);
    }
    // The rise the return limit was taken for, as a multiple of the step's final input
    // change (the same in either form: (peak - rest) / step x K_line / slope).
    if (range.peak < range.max && o.step != 0.0) {
        const double k = lineModel.dcGain() / slope;
        const double ratio = (range.peak - range.rest) / std::abs(o.step) * k;
        d.options.maxInputRatio =
            std::isfinite(o.maxInputRatio) ? std::min(o.maxInputRatio, ratio) : ratio;
    }
    return d;
}

void predict(const ident::TransferFunction& g, const PidGains& gains,
             const ReferenceFilter& reference, double ts, const PidLimits& unitLimits,
             TuningResult* r) {
    r->gains = gains;
    r->reference = reference;
    r->margins = loopMargins(sampledLoopModel(g, ts), gains);
    LoopOptions o;
    o.ts = ts;
    o.duration = std::min(suggestedStepDuration(g, gains, reference), 2e6 * ts);
    o.referenceFilter = reference;
    o.limits = unitLimits;
    o.antiWindup = AntiWindup::BackCalculation;  // the device's
    r->duration = o.duration;
    r->step = stepMetrics(simulateClosedLoop(g, gains, o));
    r->disturbance = disturbanceMetrics(g, gains, ts);
    r->limit = settlingLimit(g, r->step.undershootPercent);
    r->undershootBoundPercent = 100.0 * undershootBound(r->limit.zeroRadS, r->step.settlingTime);
}

void predictLoop(const ident::TransferFunction& g, const PidGains& gains,
                 const PredictionOptions& options, LoopPrediction* out) {
    if (const std::string why = validatePidGains(gains); !why.empty())
        throw std::invalid_argument(why);
    if (!(options.ts > 0) || !std::isfinite(options.ts))
        throw std::invalid_argument("the sample time must be > 0");
    const ident::TransferFunction sampled = sampledLoopModel(g, options.ts);
    out->margins = loopMargins(sampled, gains);
    out->bode = loopBode(sampled, gains, options.bodePoints);
    LoopOptions o;
    o.ts = options.ts;
    // An unstable loop still gets a horizon (suggestedStepDuration's plant-based one);
    // never more than kMaxPredictionSamples, which the page redraws within its 50 ms.
    const double duration = options.duration > 0
                                ? options.duration
                                : suggestedStepDuration(g, gains, options.reference);
    o.duration = std::min(duration, kMaxPredictionSamples * options.ts);
    o.reference = {ReferenceShape::Step, options.amplitude, 0.0, 1.0, 0.0};
    o.limits = options.limits;
    o.antiWindup = options.antiWindup;
    o.referenceFilter = options.reference;
    out->duration = o.duration;
    simulateClosedLoop(g, gains, o, &out->step);
    out->metrics = stepMetrics(out->step);
}

namespace {
TuningResult tunePidInRange(const ident::TransferFunction& g, TuningMethod method,
                            const TuningOptions& opt);
}  // namespace

TuningResult tunePid(const ident::TransferFunction& g, TuningMethod method,
                     const TuningOptions& opt) {
    TuningResult r = tunePidInRange(g, method, opt);
    // Never a design that saturates without saying so.
    if (r.ok && r.step.saturates())
        r.note += (r.note.empty() ? "" : "; ") +
                  TuningText::tr("%1 (%2 codes below, %3 above the rest output)")
                      .arg(QString::fromStdString(saturationText(r.step)), num(r.headroom.below, 6),
                           num(r.headroom.above, 6))
                      .toStdString();
    return r;
}

namespace {
TuningResult tunePidInRange(const ident::TransferFunction& g, TuningMethod method,
                            const TuningOptions& opt) {
    TuningResult result;
    result.method = method;
    if (g.den.empty() || g.poles() < 1 || g.zeros() >= g.poles()) {
        result.error = "the model must be strictly proper (fewer zeros than poles)";
        return result;
    }
    if (!(g.dcGain() > 0) || !std::isfinite(g.dcGain())) {
        result.error =
            "tuning needs a finite, positive DC gain (a stable, direct-acting "
            "plant); this model's is " +
            ident::formatNumber(g.dcGain(), 4);
        return result;
    }
    if (!(opt.ts > 0)) {
        result.error = "the sample time must be > 0";
        return result;
    }
    const double maxMs = std::isnan(opt.maxMs) ? defaultMaxMs(method) : opt.maxMs;
    if (!(maxMs > 1)) {
        result.error = "the sensitivity peak bound Ms must be > 1";
        return result;
    }
    std::string rangeError;
    const InputHeadroom headroom = inputHeadroom(g, opt, &rangeError);
    if (!rangeError.empty()) {
        result.error = rangeError;
        return result;
    }
    result.headroom = headroom;
    const PidLimits unitLimits = headroom.unitLimits();
    // Every prediction of a design: the step asked within the range (unlimited without one).
    auto predictIn = [&](const PidGains& gains, const ReferenceFilter& reference) {
        predict(g, gains, reference, opt.ts, unitLimits, &result);
        result.headroom = headroom;
    };
    const double rate = plantRate(g);
    // Every design is checked on the plant seen through the hold: the ZOH's half sample
    // of delay is what makes a design for a 1 kHz resonance at 10 kHz sampling honest.
    const ident::TransferFunction gd = sampledLoopModel(g, opt.ts);
    // The searches evaluate thousands of controllers on this one plant: its frequency
    // response once, on the plant's range widened by a decade each side so that the
    // controllers' own corners fall inside too. The winner's reported margins come from
    // loopMargins (predict), not from this grid.
    auto searchEvaluator = [&gd] {
        const FrequencyRange fr = automaticFrequencyRange(gd, PidGains{});
        return LoopMarginsEvaluator(gd, {fr.min / 10.0, fr.max * 10.0}, 5000);
    };

    switch (method) {
        case TuningMethod::Paper:
            result.note = TuningText::tr("the paper's gains, section IV-C").toStdString();
            predictIn(paperGains(), {});
            result.ok = true;
            return result;

        case TuningMethod::Simc: {
            const Fopdt f = fitFopdt(g);
            // tau_c = theta is SIMC's "tight but robust" choice; a delay-free reduction
            // would give infinite gain, so tau_c stays above a tenth of tau.
            const double tauC = std::max(f.delay, 0.1 * f.timeConstant);
            const double kc = f.timeConstant / (f.gain * (tauC + f.delay));
            const double ti = std::min(f.timeConstant, 4.0 * (tauC + f.delay));
            predictIn(errorFeedback(kc, kc / ti, 0.0, 100.0), {});
            if (!result.margins.stable) {
                result.error =
                    "SIMC's PI destabilizes this model: a first-order-plus-delay "
                    "reduction does not describe it (lightly damped poles?)";
                return result;
            }
            result.note = TuningText::tr("SIMC PI on K = %1, τ = %2 s, θ = %3 s, τc = θ")
                              .arg(num(f.gain), num(f.timeConstant), num(f.delay))
                              .toStdString();
            result.ok = true;
            return result;
        }

        case TuningMethod::PhaseMargin: {
            const double pmTarget = opt.phaseMarginDeg * kPi / 180.0;
            const double ratios[] = {0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0};
            double bestWc = 0, bestMs = kInf;
            PidGains best;
            const FrequencyRange fr = automaticFrequencyRange(gd, PidGains{});
            const LoopMarginsEvaluator evaluator = searchEvaluator();
            const int steps = 300;
            for (int i = 0; i < steps; ++i) {
                const double wc = fr.min * std::pow(fr.max / fr.min, i / (steps - 1.0));
                const std::complex<double> gw = gd.frequencyResponse(wc);
                // Phase the controller must add at wc so that arg L = -180 + PM.
                double theta = -kPi + pmTarget - std::arg(gw);
                theta = std::remainder(theta, 2.0 * kPi);
                if (!(theta < kPi / 2 - 1e-3))
                    continue;
                std::vector<PidGains> candidates;
                // More lag than a PI can give: the pure integrator has the most, and its
                // phase margin is then above the target.
                if (theta <= -kPi / 2 + 1e-3) {
                    candidates.push_back(errorFeedback(0.0, wc / std::abs(gw), 0.0, 100.0));
                } else {
                    std::vector<std::pair<double, double>> shapes;  // (rho_i, rho_d)
                    if (theta < 0)
                        shapes.emplace_back(-std::tan(theta), 0.0);
                    for (double ri : ratios)
                        if (std::tan(theta) + ri >= 0)
                            shapes.emplace_back(ri, std::tan(theta) + ri);
                    for (const auto& [ri, rd] : shapes) {
                        PidGains unit = errorFeedback(1.0, ri * wc, rd / wc, 0);
                        unit.n = designFilter(1.0, unit.kd, opt.ts);
                        const double kp = 1.0 / std::abs(pidFrequencyResponse(unit, wc) * gw);
                        candidates.push_back(errorFeedback(kp, kp * unit.ki, kp * unit.kd, unit.n));
                    }
                }
                for (const PidGains& c : candidates) {
                    const LoopMargins m = evaluator.margins(c);
                    if (!m.stable || m.phaseMarginDeg < opt.phaseMarginDeg - 0.5 || m.ms > maxMs)
                        continue;
                    if (m.crossoverRadS > bestWc * (1 + 1e-9) ||
                        (m.crossoverRadS > bestWc * (1 - 1e-9) && m.ms < bestMs)) {
                        bestWc = m.crossoverRadS;
                        bestMs = m.ms;
                        best = c;
                    }
                }
            }
            if (!(bestWc > 0)) {
                result.error = "no PID reaches a phase margin of " +
                               ident::formatNumber(opt.phaseMarginDeg) +
                               " deg with Ms <= " + ident::formatNumber(maxMs);
                return result;
            }
            predictIn(best, {});
            result.note = TuningText::tr("widest crossover with PM >= %1° and Ms <= %2")
                              .arg(num(opt.phaseMarginDeg), num(maxMs))
                              .toStdString();
            result.ok = true;
            return result;
        }

        case TuningMethod::Itae: {
            // Starting designs first: their settling sets the horizon of the search.
            std::vector<PidGains> seeds{paperGains()};
            // A slow, integral-dominated loop that any stable plant tolerates.
            const double k = g.dcGain();
            seeds.push_back(errorFeedback(0.01 / k, 0.2 * rate / k, 0.001 / (k * rate), 0));
            double horizon = 20.0 / rate + 10.0 * g.delay;
            // The pm seed under the same Ms bound as the search: its design is then a
            // feasible start, and the defaults give what the explicit options give.
            TuningOptions seedOptions = opt;
            seedOptions.maxMs = maxMs;
            for (TuningMethod m : {TuningMethod::Simc, TuningMethod::PhaseMargin}) {
                const TuningResult r = tunePid(g, m, seedOptions);
                if (!r.ok)
                    continue;
                seeds.push_back(r.gains);
                if (std::isfinite(r.step.settlingTime))
                    horizon = std::max(horizon, 3.0 * r.step.settlingTime);
            }
            // The step is simulated on a coarse grid inside the search (about 2000
            // samples); the winner is re-predicted at opt.ts.
            LoopOptions o;
            o.duration = horizon;
            o.ts = std::max(std::min(opt.ts * 50.0, horizon / 2000.0), opt.ts);
            o.limits = unitLimits;  // the step asked within the range, as the device runs it
            const double osLimit = opt.maxOvershootPercent;
            LoopResponse buffer;
            const LoopMarginsEvaluator evaluator = searchEvaluator();
            const std::string constraints =
                (std::isfinite(opt.maxUndershootPercent)
                     ? TuningText::tr("overshoot <= %1 %, undershoot <= %2 % and Ms <= %3")
                           .arg(num(osLimit), num(opt.maxUndershootPercent), num(maxMs))
                     : TuningText::tr("overshoot <= %1 % and Ms <= %2")
                           .arg(num(osLimit), num(maxMs)))
                    .toStdString();
            const auto best =
                searchLogGains(seeds, rate, opt.ts, gd, {0.7, 0.2, 400}, [&](const PidGains& c) {
                    const double ms = evaluator.sensitivityPeak(c);
                    simulateClosedLoop(g, c, o, &buffer);
                    const StepMetrics s = stepMetrics(buffer);
                    if (std::isnan(s.settlingTime))
                        return CandidateCost{1e3 * (s.itae + 1.0), std::nullopt};
                    // A small safety band so that the finer final simulation stays inside.
                    const double vOs = std::max(0.0, s.overshootPercent - 0.97 * osLimit) / osLimit;
                    const double vMs = std::max(0.0, ms - 0.998 * maxMs) / maxMs;
                    const double vUs =
                        std::isfinite(opt.maxUndershootPercent)
                            ? std::max(0.0, s.undershootPercent - 0.97 * opt.maxUndershootPercent) /
                                  std::max(opt.maxUndershootPercent, 1.0)
                            : 0.0;
                    return CandidateCost{s.itae, vOs + vMs + vUs};
                });
            if (!best) {
                result.error = "no stable PID found with " + constraints;
                return result;
            }
            predictIn(*best, {});
            result.note = TuningText::tr("min ITAE with %1")
                              .arg(QString::fromStdString(constraints))
                              .toStdString();
            result.ok = true;
            return result;
        }

        case TuningMethod::TwoDof: {
            if (!g.isStable()) {
                result.error = "the 2dof design needs a stable model (its feedforward inverts it)";
                return result;
            }
            // Feedback: least IAE after a step load disturbance at the plant input, Ms
            // bounded; started from the itae and pm designs under the same bound.
            TuningOptions seedOptions = opt;
            seedOptions.maxMs = maxMs;
            std::vector<PidGains> seeds;
            for (TuningMethod m : {TuningMethod::Itae, TuningMethod::PhaseMargin}) {
                const TuningResult r = tunePid(g, m, seedOptions);
                if (r.ok)
                    seeds.push_back(r.gains);
            }
            if (seeds.empty()) {
                result.error = "no stable PID found with Ms <= " + ident::formatNumber(maxMs);
                return result;
            }
            double horizon = 0;
            for (const PidGains& c : seeds)
                horizon = std::max(horizon, suggestedStepDuration(g, c));
            LoopOptions o;
            o.duration = horizon;
            o.ts = std::max(std::min(opt.ts * 50.0, horizon / 2000.0), opt.ts);
            o.reference.amplitude = 0.0;
            o.inputDisturbance = 1.0;
            const LoopMarginsEvaluator evaluator = searchEvaluator();
            LoopResponse buffer;
            const PidGains best =
                searchLogGains(seeds, rate, opt.ts, gd, {0.5, 0.15, 300}, [&](const PidGains& c) {
                    const double ms = evaluator.sensitivityPeak(c);
                    simulateClosedLoop(g, c, o, &buffer);
                    double iae = 0;
                    for (Eigen::Index k = 1; k < buffer.y.size(); ++k)
                        iae += 0.5 * o.ts * (std::abs(buffer.y(k - 1)) + std::abs(buffer.y(k)));
                    // Still away at the end of the record: as bad as never recovering.
                    iae += std::abs(buffer.y(buffer.y.size() - 1)) * horizon;
                    return CandidateCost{iae, std::max(0.0, ms - 0.998 * maxMs) / maxMs};
                }).value_or(seeds.front());
            ReferenceDesignOptions ro;
            ro.maxUndershootPercent = opt.maxUndershootPercent;
            ro.maxOvershootPercent = opt.maxOvershootPercent;
            // The feedforward's levels within the headroom, less 3 % of the final change at
            // each end for the Pid's share (what the model misses between grid points).
            if (headroom.known) {
                // (Less where the final input itself sits closer than that to a limit.)
                ro.minInputRatio =
                    headroom.returnRatioMin + std::min(0.03, 0.5 * (1.0 - headroom.returnRatioMin));
                ro.maxInputRatio =
                    headroom.ratioMax - std::min(0.03, 0.5 * (headroom.ratioMax - 1.0));
                if (std::isfinite(opt.maxInputRatio))
                    ro.maxInputRatio = std::min(ro.maxInputRatio, opt.maxInputRatio);
                if (!(ro.maxInputRatio > 1.0)) {
                    result.error = "the step leaves no headroom above its final input (" +
                                   ident::formatNumber(headroom.above - headroom.finalChange, 6) +
                                   " codes): a smaller step or a lower rest output";
                    return result;
                }
            } else {
                ro.maxInputRatio = std::isfinite(opt.maxInputRatio) ? opt.maxInputRatio : 3.0;
            }
            const ReferenceDesign rd = designReferencePath(g, ro);
            if (!rd.ok) {
                result.error = rd.error;
                return result;
            }
            predictIn(best, rd.filter);
            const std::string range =
                (headroom.known && headroom.returnRatioMin > headroom.ratioMin
                     ? TuningText::tr(
                           "input within %1..%2 x its final change (the range from the rest "
                           "output, and once risen no lower than the stack comes back to "
                           "through its hysteresis)")
                           .arg(num(ro.minInputRatio, 4), num(ro.maxInputRatio, 4))
                 : headroom.known
                     ? TuningText::tr(
                           "input within %1..%2 x its final change (the range from the rest "
                           "output)")
                           .arg(num(ro.minInputRatio, 4), num(ro.maxInputRatio, 4))
                     : TuningText::tr("input <= %1 x its final value").arg(num(ro.maxInputRatio)))
                    .toStdString();
            result.note =
                TuningText::tr(
                    "feedback: min IAE of a load step with Ms <= %1; reference: %2 impulses "
                    "on a %3 s grid, undershoot <= %4 %, overshoot <= %5 %, %6")
                    .arg(num(maxMs))
                    .arg(rd.filter.impulses.size())
                    .arg(num(rd.gridS, 4), num(opt.maxUndershootPercent),
                         num(opt.maxOvershootPercent), QString::fromStdString(range))
                    .toStdString();
            if (rd.limited == "settling")
                result.rangeLimited =
                    TuningText::tr(
                        "within the range no reference path settles at the pace of the "
                        "bound; the best in range settles in %1 s")
                        .arg(num(result.step.settlingTime, 4))
                        .toStdString();
            else if (rd.limited == "undershoot")
                result.rangeLimited =
                    TuningText::tr(
                        "within the range no reference path keeps the undershoot <= %1 %; "
                        "the best in range dips %2 % and settles in %3 s")
                        .arg(num(opt.maxUndershootPercent), num(result.step.undershootPercent, 3),
                             num(result.step.settlingTime, 4))
                        .toStdString();
            if (!result.rangeLimited.empty())
                result.note += "; " + result.rangeLimited;
            result.ok = true;
            return result;
        }
    }
    return result;
}
}  // namespace

}  // namespace piezo::control

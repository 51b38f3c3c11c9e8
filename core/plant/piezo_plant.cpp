#include "plant/piezo_plant.h"

#include "protocol/contract.h"

#include <algorithm>
#include <cmath>

namespace piezo::plant {

PiezoPlant::PiezoPlant(const PlantParams& params, double ts, std::uint64_t seed)
    : params_(params),
      ts_(ts),
      dynamics_(params.dynamics, ts),
      noise_(seed),
      hysteresis_(params.hysteresis) {
    if (params_.ampBandwidthHz > 0.0)
        ampAlpha_ = 1.0 - std::exp(-2.0 * M_PI * params_.ampBandwidthHz * ts_);
    for (const auto& term : params_.creep)
        creepAlpha_.push_back(1.0 - std::exp(-ts_ / term.tau));
    creepState_.assign(params_.creep.size(), 0.0);
    reset(0);
}

double PiezoPlant::shaped(double volts) {
    const double h = hysteresis_.operators() > 0 ? hysteresis_.update(volts) : volts;
    return h / protocol::kVoltsPerCode;
}

void PiezoPlant::reset(std::int32_t code) {
    ampVolts_ = protocol::codeToVolts(code);
    if (hysteresis_.operators() > 0)
        hysteresis_.reset(ampVolts_);
    const double h = shaped(ampVolts_);
    dynamics_.reset(h);
    double y = dynamics_.output();
    for (std::size_t i = 0; i < creepState_.size(); ++i) {
        creepState_[i] = h;
        y += params_.creep[i].gain * h;
    }
    counts_ = sense(y);
}

std::int32_t PiezoPlant::step(std::int32_t code) {
    // Amplifier: first-order lag toward the DAC voltage, then the slew limit.
    const double target = protocol::codeToVolts(code);
    double next = ampVolts_ + ampAlpha_ * (target - ampVolts_);
    if (params_.ampSlewVoltsPerS > 0.0) {
        const double maxStep = params_.ampSlewVoltsPerS * ts_;
        next = std::clamp(next, ampVolts_ - maxStep, ampVolts_ + maxStep);
    }
    // The stack sees the amplifier output held over the period.
    const double h = shaped(ampVolts_);
    double y = dynamics_.step(h);
    for (std::size_t i = 0; i < creepState_.size(); ++i) {
        creepState_[i] += creepAlpha_[i] * (h - creepState_[i]);
        y += params_.creep[i].gain * creepState_[i];
    }
    ampVolts_ = next;
    counts_ = sense(y);
    return counts_;
}

std::int32_t PiezoPlant::sense(double displacementCounts) {
    double reading = displacementCounts + params_.offsetCounts;
    if (params_.noiseRmsCounts > 0.0)
        reading += params_.noiseRmsCounts * noise_.next();
    return static_cast<std::int32_t>(std::lround(reading));
}

control::PrandtlIshlinskii steadyStateModel(const PlantParams& params) {
    double gain = params.dynamics.dcGain();
    for (const auto& term : params.creep)
        gain += term.gain;
    const control::PrandtlIshlinskii& h = params.hysteresis;
    if (h.operators() == 0)
        return control::PrandtlIshlinskii({0.0}, {gain}, params.offsetCounts);
    // The plays are scale-equivariant: thresholds in volts / volts per code are the same
    // plays on codes, and the model's output in volts-equivalent / volts per code is the
    // code the linear part sees.
    std::vector<double> r, w;
    for (int i = 0; i < h.operators(); ++i) {
        r.push_back(h.thresholds()[i] / protocol::kVoltsPerCode);
        w.push_back(h.weights()[i] * gain);
    }
    return control::PrandtlIshlinskii(
        std::move(r), std::move(w),
        params.offsetCounts + gain * h.offset() / protocol::kVoltsPerCode);
}

namespace {

// Nonlinearities shared by the physical profiles: a hysteresis loop 12% of the stroke
// wide over a full 0->150->0 V sweep (piezo makers' large-signal figure, 10-15%), and
// creep of about 1.5% of a step per time decade between 0.1 s and 100 s, as three
// first-order terms with time constants a decade apart.
constexpr double kLoopWidth = 0.12;
constexpr double kCreepPerDecade = 0.015;
const std::vector<double> kCreepTaus = {0.3, 3.0, 30.0};

// Least-squares slope of output on input over a full 0 -> 150 -> 0 V sweep: the loop
// bends its branches, so this differs from the chord's unit slope by a few per cent.
double sweepSlope(control::PrandtlIshlinskii model) {
    model.reset(0.0);
    double su = 0, sy = 0, suu = 0, suy = 0;
    const int steps = 500;
    for (int k = 0; k <= 2 * steps; ++k) {
        const double u = protocol::kVoltMax * (k <= steps ? k : 2 * steps - k) / steps;
        const double y = model.update(u);
        su += u;
        sy += y;
        suu += u * u;
        suy += u * y;
    }
    const double n = 2.0 * steps + 1.0;
    return (n * suy - su * sy) / (n * suu - su * su);
}

const control::PrandtlIshlinskii& hysteresisLoop() {
    static const control::PrandtlIshlinskii loop =
        control::PrandtlIshlinskii::withLoopWidth(10, protocol::kVoltMax, kLoopWidth);
    return loop;
}

void addNonlinearities(PlantParams& p) {
    p.hysteresis = hysteresisLoop();
    for (double tau : kCreepTaus)
        p.creep.push_back({tau, kCreepPerDecade});
}

// Divides a profile's steady-state gain between the linear part and the creep terms,
// and corrects for the loop's bend, so that the steady state over a sweep has the
// profile's slope: linear DC gain x (1 + creep share) x sweep slope = gain.
double creepShare() {
    return kCreepPerDecade * static_cast<double>(kCreepTaus.size());
}
double linearShare() {
    static const double share = 1.0 / ((1.0 + creepShare()) * sweepSlope(hysteresisLoop()));
    return share;
}

// What the physical profiles share: the nonlinearities, the creep's part of the
// steady-state gain dcGain (the linear part's DC gain is *linearGain = dcGain x
// linearShare()), the sensor's offset, scale and noise. The profile adds its dynamics
// and amplifier.
PlantParams physicalStack(double dcGain, double noiseRmsCounts, double* linearGain) {
    PlantParams p;
    addNonlinearities(p);
    *linearGain = dcGain * linearShare();
    for (auto& term : p.creep)
        term.gain *= *linearGain;
    p.offsetCounts = -2634.6;
    p.nmPerCount = 0.25;
    p.noiseRmsCounts = noiseRmsCounts;
    return p;
}

// The paper's eq. (1), rescaled so that its steady state is eq. (2): y = 1.3 u - 2634.6.
PlantParams paperChannel(int channel, double noiseRmsCounts) {
    const double dcGainEq1 = 5.7117e-4 / 4.3183e-4;  // 1.32267
    // Channels differ slightly, as real stacks do: +-2% gain, +-3% time scale.
    const double gainSpread = 1.0 + 0.02 * std::sin(1.7 * channel);
    const double timeScale = 1.0 + 0.03 * std::cos(2.3 * channel);
    const double dcGain = (channel == 0 ? 1.0 : gainSpread) * 1.3;
    double linearGain = 0;
    PlantParams p = physicalStack(dcGain, noiseRmsCounts, &linearGain);
    const double k = linearGain / dcGainEq1;
    const double a = (channel == 0 ? 1.0 : timeScale);
    // G(s/a) keeps the DC gain and scales every time constant by a.
    p.dynamics.num = {-0.024 * k / a, 5.7117e-4 * k / (a * a)};
    p.dynamics.den = {1.0, 0.0277 / a, 4.3183e-4 / (a * a)};
    p.ampBandwidthHz = 2000.0;
    p.ampSlewVoltsPerS = 1.0e4;
    return p;
}

// A physically detailed stack: first mechanical resonance near 1 kHz with light
// damping (zeta 0.05), millisecond response, the same gain, offset and nonlinearities.
// Run it with a servo rate of 10 kHz to resolve the resonance.
PlantParams stackChannel(int channel, double noiseRmsCounts) {
    const double fn = 1000.0 * (channel == 0 ? 1.0 : 1.0 + 0.04 * std::sin(1.3 * channel));
    const double wn = 2.0 * M_PI * fn;
    const double zeta = 0.05;
    const double dcGain = 1.3;
    double k = 0;
    PlantParams p = physicalStack(dcGain, noiseRmsCounts, &k);
    p.dynamics.num = {k * wn * wn};
    p.dynamics.den = {1.0, 2.0 * zeta * wn, wn * wn};
    p.ampBandwidthHz = 20000.0;
    p.ampSlewVoltsPerS = 1.0e5;
    return p;
}

}  // namespace

Profile makeProfile(const std::string& spec, int channelCount, double noiseRmsCounts,
                    std::string* error) {
    Profile profile;
    if (spec == "paper" || spec == "stack") {
        profile.name = spec;
        for (int c = 0; c < channelCount; ++c)
            profile.channels.push_back(spec == "paper" ? paperChannel(c, noiseRmsCounts)
                                                       : stackChannel(c, noiseRmsCounts));
        return profile;
    }
    const std::string linearPrefix = "linear:";
    if (spec.rfind(linearPrefix, 0) == 0) {
        std::string parseError;
        auto g = ident::parseTransferFunction(spec.substr(linearPrefix.size()), &parseError);
        if (!g) {
            if (error)
                *error = "profile '" + spec + "': " + parseError;
            return profile;
        }
        if (g->zeros() >= g->poles()) {
            if (error)
                *error = "profile '" + spec + "': the transfer function must be strictly proper";
            return profile;
        }
        profile.name = spec;
        PlantParams p;
        p.dynamics = *g;
        p.noiseRmsCounts = noiseRmsCounts;
        for (int c = 0; c < channelCount; ++c)
            profile.channels.push_back(p);
        return profile;
    }
    if (error)
        *error = "unknown profile '" + spec + "' (expected paper, stack or linear:NUM/DEN[:DELAY])";
    return profile;
}

}  // namespace piezo::plant

#include "plant/piezo_plant.h"

#include "firmware/dac.h"

#include <algorithm>
#include <cmath>

namespace piezo::plant {

PiezoPlant::PiezoPlant(const PlantParams& params, double ts, std::uint64_t seed)
    : params_(params), ts_(ts), dynamics_(params.dynamics, ts), rng_(seed) {
    if (params_.ampBandwidthHz > 0.0)
        ampAlpha_ = 1.0 - std::exp(-2.0 * M_PI * params_.ampBandwidthHz * ts_);
    reset(0);
}

void PiezoPlant::reset(std::int32_t code) {
    ampVolts_ = firmware::codeToVolts(code);
    dynamics_.reset(ampVolts_ / firmware::kVoltsPerCode);
    counts_ = sense(dynamics_.output());
}

std::int32_t PiezoPlant::step(std::int32_t code) {
    // Amplifier: first-order lag toward the DAC voltage, then the slew limit.
    const double target = firmware::codeToVolts(code);
    double next = ampVolts_ + ampAlpha_ * (target - ampVolts_);
    if (params_.ampSlewVoltsPerS > 0.0) {
        const double maxStep = params_.ampSlewVoltsPerS * ts_;
        next = std::clamp(next, ampVolts_ - maxStep, ampVolts_ + maxStep);
    }
    // The stack sees the amplifier output held over the period.
    const double y = dynamics_.step(ampVolts_ / firmware::kVoltsPerCode);
    ampVolts_ = next;
    counts_ = sense(y);
    return counts_;
}

std::int32_t PiezoPlant::sense(double displacementCounts) {
    double reading = displacementCounts + params_.offsetCounts;
    if (params_.noiseRmsCounts > 0.0) reading += params_.noiseRmsCounts * noise_(rng_);
    return static_cast<std::int32_t>(std::lround(reading));
}

namespace {

// The paper's eq. (1), rescaled so that its steady state is eq. (2): y = 1.3 u - 2634.6.
PlantParams paperChannel(int channel, double noiseRmsCounts) {
    PlantParams p;
    const double dcGainEq1 = 5.7117e-4 / 4.3183e-4;  // 1.32267
    // Channels differ slightly, as real stacks do: +-2% gain, +-3% time scale.
    const double gainSpread = 1.0 + 0.02 * std::sin(1.7 * channel);
    const double timeScale = 1.0 + 0.03 * std::cos(2.3 * channel);
    const double k = (channel == 0 ? 1.0 : gainSpread) * 1.3 / dcGainEq1;
    const double a = (channel == 0 ? 1.0 : timeScale);
    // G(s/a) keeps the DC gain and scales every time constant by a.
    p.dynamics.num = {-0.024 * k / a, 5.7117e-4 * k / (a * a)};
    p.dynamics.den = {1.0, 0.0277 / a, 4.3183e-4 / (a * a)};
    p.offsetCounts = -2634.6;
    p.nmPerCount = 0.25;
    p.noiseRmsCounts = noiseRmsCounts;
    p.ampBandwidthHz = 2000.0;
    p.ampSlewVoltsPerS = 1.0e4;
    return p;
}

}  // namespace

Profile makeProfile(const std::string& spec, int channelCount, double noiseRmsCounts,
                    std::string* error) {
    Profile profile;
    if (spec == "paper") {
        profile.name = spec;
        for (int c = 0; c < channelCount; ++c)
            profile.channels.push_back(paperChannel(c, noiseRmsCounts));
        return profile;
    }
    const std::string linearPrefix = "linear:";
    if (spec.rfind(linearPrefix, 0) == 0) {
        std::string parseError;
        auto g = ident::parseTransferFunction(spec.substr(linearPrefix.size()), &parseError);
        if (!g) {
            if (error) *error = "profile '" + spec + "': " + parseError;
            return profile;
        }
        if (g->zeros() >= g->poles()) {
            if (error) *error = "profile '" + spec + "': the transfer function must be strictly proper";
            return profile;
        }
        profile.name = spec;
        PlantParams p;
        p.dynamics = *g;
        p.noiseRmsCounts = noiseRmsCounts;
        for (int c = 0; c < channelCount; ++c) profile.channels.push_back(p);
        return profile;
    }
    if (error) *error = "unknown profile '" + spec + "' (expected paper or linear:NUM/DEN[:DELAY])";
    return profile;
}

}  // namespace piezo::plant

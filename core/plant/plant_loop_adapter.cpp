#include "plant/plant_loop_adapter.h"

#include "protocol/contract.h"

#include <algorithm>
#include <cmath>

namespace piezo::plant {

std::int32_t PlantLoopAdapter::toCode(double u) const {
    if (!std::isfinite(u))
        return code_;
    const double code = std::clamp(std::round(u), 0.0, static_cast<double>(protocol::kDacMax));
    return static_cast<std::int32_t>(code);
}

double PlantLoopAdapter::step(double u) {
    code_ = toCode(u);
    return plant_.step(code_);
}

void PlantLoopAdapter::reset(double u0) {
    code_ = toCode(u0);
    plant_.reset(code_);
}

bool compensationStudyPreset(const std::string& profile, control::CompensationStudyOptions* o) {
    control::CompensationStudyOptions p;
    p.uMin = 0;
    p.uMax = protocol::kDacMax;
    if (profile == "stack") {
        p.ts = 1e-4;
        p.period = 1.0;
        p.sweepCycles = 100;
        p.periods = 100;
        p.structure = {2, 0, false};
        p.stepDuration = 0.05;  // the resonance rings down in about 13 ms
    } else if (profile == "paper") {
        p.ts = 0.01;
        p.period = 20 * 322.0;
        p.sweepCycles = 2;
        p.periods = 3;
        p.structure = {2, 1, false};
        p.stepDuration = 1500;  // about 5 settling times
        p.stepSamples = 3000;   // every 0.5 s: ample for a 322 s settling, and fast to fit
    } else {
        return false;
    }
    *o = p;
    return true;
}

control::CompensationStudy runProfileCompensationStudy(const std::string& profile,
                                                       double noiseRmsCounts, std::uint64_t seed,
                                                       const control::CompensationStudyOptions& o) {
    std::string error;
    const Profile p = makeProfile(profile, 1, noiseRmsCounts, &error);
    if (p.channels.empty()) {
        control::CompensationStudy failed;
        failed.error = error;
        return failed;
    }
    PiezoPlant plant(p.channels.front(), o.ts, seed);
    PlantLoopAdapter adapter(plant);
    return control::runCompensationStudy(adapter, o);
}

}  // namespace piezo::plant

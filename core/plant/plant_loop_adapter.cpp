#include "plant/plant_loop_adapter.h"

#include "firmware/dac.h"

#include <algorithm>
#include <cmath>

namespace piezo::plant {

std::int32_t PlantLoopAdapter::toCode(double u) const {
    if (!std::isfinite(u))
        return code_;
    const double code = std::clamp(std::round(u), 0.0, static_cast<double>(firmware::kDacMax));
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

}  // namespace piezo::plant

#pragma once
// The virtual PC/104's plant as a control::LoopPlant, so that core/control's closed-loop
// simulation, tuning checks and hysteresis compensation run on the same physics as the
// firmware's servo loop: the loop's u is a DAC code, its y the sensor reading in counts.
#include "control/closed_loop.h"
#include "plant/piezo_plant.h"

#include <cstdint>

namespace piezo::plant {

// Wraps a PiezoPlant the caller owns (it must outlive the adapter). u is rounded to the
// nearest code and clamped to the DAC's 0..65535, as the DAC does; a non-finite u holds
// the last code, so the plant never sees a code the hardware could not be sent.
class PlantLoopAdapter final : public control::LoopPlant {
public:
    explicit PlantLoopAdapter(PiezoPlant& plant) : plant_(plant) {}

    double output() const override { return plant_.counts(); }
    double step(double u) override;
    void reset(double u0) override;

    std::int32_t lastCode() const { return code_; }
    PiezoPlant& plant() { return plant_; }

private:
    std::int32_t toCode(double u) const;

    PiezoPlant& plant_;
    std::int32_t code_ = 0;
};

}  // namespace piezo::plant

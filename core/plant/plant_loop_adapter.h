#pragma once
// The virtual PC/104's plant as a control::LoopPlant, so that core/control's closed-loop
// simulation, tuning checks and hysteresis compensation run on the same physics as the
// firmware's servo loop: the loop's u is a DAC code, its y the sensor reading in counts.
#include "control/closed_loop.h"
#include "control/hysteresis_compensation.h"
#include "plant/piezo_plant.h"

#include <cstdint>
#include <string>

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

// The hysteresis-compensation study's settings for a profile of makeProfile, what
// `piezoctl compensate` and tests/control run; false for a profile without a preset.
//   stack: 10 kHz servo (the 1 kHz resonance), a 1 Hz triangle; sweep and tracking cycled
//          100 times, so that creep (terms up to 30 s) repeats itself from period to period.
//   paper: 100 Hz servo (the paper's 10 ms), a triangle of 6440 s = 20 x eq. (1)'s 322 s
//          2 % settling, free-running; creep settles within a period, so 2 sweep cycles
//          and 3 tracked periods. Step test and model structure as eq. (1): 2 poles, 1 zero.
bool compensationStudyPreset(const std::string& profile, control::CompensationStudyOptions* o);

// Channel 0 of the profile with that sensor noise and seed, through PlantLoopAdapter.
// For an unknown profile the study comes back with its error set and no figures.
control::CompensationStudy runProfileCompensationStudy(const std::string& profile,
                                                       double noiseRmsCounts, std::uint64_t seed,
                                                       const control::CompensationStudyOptions& o);

}  // namespace piezo::plant

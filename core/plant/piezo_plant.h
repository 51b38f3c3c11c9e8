#pragma once
// The physics of one piezo channel of the virtual PC/104: amplifier (slew and
// bandwidth), rate-independent hysteresis (Prandtl-Ishlinskii), the stack's linear
// dynamics, creep (slow first-order terms), and the strain-gauge/TDC sensor (offset,
// noise, integer counts). Stepped once per servo period; deterministic for a seed.
//
//   DAC -> amplifier -> hysteresis H -> linear G(s) ---+--> sensor -> counts
//                                 \--> creep terms ----/
#include "control/prandtl_ishlinskii.h"
#include "ident/transfer_function.h"
#include "plant/gaussian_noise.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace piezo::plant {

struct PlantParams {
    /// Linear part: amplifier output in DAC-code units -> displacement in sensor counts.
    ident::TransferFunction dynamics;
    double offsetCounts = 0.0;      ///< sensor reading at 0 V in steady state
    double nmPerCount = 0.25;       ///< calibration of the strain gauge
    double noiseRmsCounts = 0.0;    ///< white Gaussian sensor noise
    double ampBandwidthHz = 0.0;    ///< first-order amplifier bandwidth, 0 = ideal
    double ampSlewVoltsPerS = 0.0;  ///< amplifier slew limit, 0 = none
    /// Hysteresis on the amplifier voltage (volts in, volts-equivalent out); an empty
    /// model (no operators) means none.
    control::PrandtlIshlinskii hysteresis;
    /// Creep: first-order terms on the hysteresis output, gain in counts per code.
    struct CreepTerm {
        double tau = 1.0;
        double gain = 0.0;
    };
    std::vector<CreepTerm> creep;
};

class PiezoPlant {
public:
    PiezoPlant(const PlantParams& params, double ts, std::uint64_t seed);

    /// At rest in steady state with the DAC at `code`.
    void reset(std::int32_t code);
    /// Holds `code` for one servo period; returns the sensor reading at its end.
    std::int32_t step(std::int32_t code);

    std::int32_t counts() const { return counts_; }
    double amplifierVolts() const { return ampVolts_; }
    const PlantParams& params() const { return params_; }

private:
    PlantParams params_;
    double ts_;
    ident::ZohSimulator dynamics_;
    GaussianNoise noise_;
    double ampVolts_ = 0.0;
    double ampAlpha_ = 1.0;  // exact first-order discretization of the amplifier
    control::PrandtlIshlinskii hysteresis_;
    std::vector<double> creepState_;
    std::vector<double> creepAlpha_;
    std::int32_t counts_ = 0;

    double shaped(double volts);  // hysteresis output in DAC-code units

    std::int32_t sense(double displacementCounts);
};

/// The channel's exact steady-state map, DAC code -> sensor counts, as a PI model: its
/// hysteresis with thresholds in codes and weights times the whole DC gain (linear part
/// and creep terms), the sensor offset as offset. What a perfect fit of a sweep held to
/// steady state gives; tests compare fitted models and positioning with it. No
/// hysteresis: the line, as a one-operator model.
control::PrandtlIshlinskii steadyStateModel(const PlantParams& params);

/// A named set of per-channel parameters: `paper`, `stack`, `linear:NUM/DEN[:DELAY]`.
struct Profile {
    std::string name;
    std::vector<PlantParams> channels;
};

/// Builds a profile for `channelCount` channels; sets *error and returns an empty
/// profile (no channels) for an unknown or malformed specification.
Profile makeProfile(const std::string& spec, int channelCount, double noiseRmsCounts,
                    std::string* error);

}  // namespace piezo::plant

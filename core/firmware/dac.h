#pragma once
// The PC/104's drive chain constants: a 16-bit DAC over the amplifier's 0-150 V.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace piezo::firmware {

inline constexpr double kVoltMin = 0.0;
inline constexpr double kVoltMax = 150.0;
inline constexpr int kDacBits = 16;
inline constexpr std::int32_t kDacMax = (1 << kDacBits) - 1;           // 65535
inline constexpr double kVoltsPerCode = kVoltMax / (1 << kDacBits);     // 2.289 mV, the paper's 2.3 mV

/// The DAC code nearest to a voltage, clamped to the DAC range.
inline std::int32_t voltsToCode(double volts) {
    const double code = std::round(volts / kVoltsPerCode);
    return static_cast<std::int32_t>(std::clamp(code, 0.0, static_cast<double>(kDacMax)));
}
inline double codeToVolts(std::int32_t code) { return code * kVoltsPerCode; }

}  // namespace piezo::firmware

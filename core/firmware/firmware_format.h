#pragma once
// Number formatting shared by the firmware's sources (private to core/firmware).
#include <cstdio>
#include <string>

namespace piezo::firmware {

inline std::string formatNumber(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

}  // namespace piezo::firmware

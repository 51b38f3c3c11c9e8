#pragma once
// How the experiments' validate() messages test and print a number (init, sweep, verify,
// closed loop): finite, and in ten significant digits.
#include <QString>

#include <cmath>

namespace piezo::experiment::detail {

inline bool finite(double v) {
    return std::isfinite(v);
}
inline QString numberText(double v) {
    return QString::number(v, 'g', 10);
}

}  // namespace piezo::experiment::detail

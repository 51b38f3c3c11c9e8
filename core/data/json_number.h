#pragma once
// A number for a JSON document: JSON has no NaN or infinity, so a value that is not finite
// (a settling time never reached, an integrator's DC gain) is written as null. One helper
// for every writer of results, tables and exports.
#include <QJsonValue>

#include <cmath>

namespace piezo::data {

inline QJsonValue jsonNumber(double v) {
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

}  // namespace piezo::data

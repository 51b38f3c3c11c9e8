#pragma once
// A number for a JSON document: JSON has no NaN or infinity, so a value that is not finite
// (a settling time never reached, an integrator's DC gain) is written as null. One helper
// for every writer of results, tables and exports.
#include <QJsonArray>
#include <QJsonValue>

#include <cmath>
#include <vector>

namespace piezo::data {

inline QJsonValue jsonNumber(double v) {
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

// A list of coefficients (a polynomial, a state) as a JSON array, and back.
inline QJsonArray jsonArray(const std::vector<double>& v) {
    QJsonArray a;
    for (double x : v)
        a.append(x);
    return a;
}
inline std::vector<double> doubles(const QJsonValue& v) {
    std::vector<double> out;
    for (const QJsonValue& x : v.toArray())
        out.push_back(x.toDouble());
    return out;
}

}  // namespace piezo::data

#pragma once
// Helpers shared by the session store suites: fully populated samples and files in a
// QTemporaryDir (never under the user's home).
#include "store/records.h"

#include <QFile>
#include <QString>

#include <gtest/gtest.h>

namespace piezo::store::test {

// A sample with every field set, its values derived from k so each row is distinct.
inline SampleRecord fullSample(int channel, int k, double rateHz = 1000.0) {
    SampleRecord s;
    s.channel = channel;
    s.t = k / rateHz;
    s.volts = 0.1 * k + channel / 3.0;
    s.dacCode = (k * 7 + channel) % 65536;
    s.counts = 57220 - k;
    s.positionNm = (57220 - k) * 0.25;
    if (k % 2 == 1) {
        s.setpointNm = 12.5 + k / 7.0;
        s.mode = SampleMode::ClosedLoop;
    }
    return s;
}

inline void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
    f.write(bytes);
}

inline QByteArray readFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

// gtest prints QStrings as bytes otherwise.
inline std::string str(const QString& s) {
    return s.toStdString();
}

}  // namespace piezo::store::test

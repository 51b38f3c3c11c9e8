#pragma once
// Test helper: the piezoctl binary of this build, run once to completion.
#include <QByteArray>
#include <QProcess>
#include <QStringList>

#include <gtest/gtest.h>

namespace piezo::test {

inline QString piezoctlPath() {
    return QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezoctl/piezoctl");
}

/// Exit code (-1 for a crash or a timeout) and both streams of one piezoctl run.
struct CliRun {
    int exitCode = -1;
    QByteArray out, err;
};

inline CliRun runPiezoctl(const QStringList& args, int timeoutMs = 120000) {
    QProcess p;
    p.start(piezoctlPath(), args);
    EXPECT_TRUE(p.waitForFinished(timeoutMs)) << "piezoctl " << args.join(' ').toStdString();
    CliRun r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

}  // namespace piezo::test

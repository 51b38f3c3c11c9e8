// The PyVISA example (examples/pyvisa_step.py) is a promise: it runs against the real
// piezosim and produces the step it promises. Skips, saying why, only when no python3
// with pyvisa, pyvisa-py and numpy exists (scripts/bootstrap installs them).
#include "support/piezosim_process.h"

#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdio>

namespace {

// Debian's interpreter first: a python3 earlier in PATH (pyenv, a venv) may lack the
// distribution's modules.
QString pythonWithPyvisa(QString* tried) {
    QStringList candidates{QStringLiteral("/usr/bin/python3")};
    const QString inPath = QStandardPaths::findExecutable(QStringLiteral("python3"));
    if (!inPath.isEmpty() && !candidates.contains(inPath))
        candidates << inPath;
    for (const QString& py : candidates) {
        if (!QFile::exists(py))
            continue;
        QProcess p;
        p.start(py, {QStringLiteral("-c"), QStringLiteral("import pyvisa, pyvisa_py, numpy")});
        if (p.waitForFinished(20000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0)
            return py;
        *tried += py + QStringLiteral(": ") +
                  QString::fromLocal8Bit(p.readAllStandardError()).trimmed() + QStringLiteral("; ");
    }
    return {};
}

}  // namespace

TEST(PythonExample, PyvisaStepScriptRunsAgainstPiezosimAndWritesTheStep) {
    QString tried;
    const QString python = pythonWithPyvisa(&tried);
    if (python.isEmpty())
        GTEST_SKIP() << "no python3 with the modules pyvisa, pyvisa_py and numpy (tried "
                     << tried.toStdString()
                     << "): scripts/bootstrap installs python3-pyvisa-py and python3-numpy";
    // The stack profile (1 kHz resonance) settles within the 1 s hold; the paper profile
    // takes minutes and first dips (its right-half-plane zero), which made "it moved" a
    // matter of noise.
    piezo::test::PiezosimProcess sim({QStringLiteral("--profile"), QStringLiteral("stack")});
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString csv = dir.filePath(QStringLiteral("step.csv"));
    QProcess script;
    script.setProcessChannelMode(QProcess::MergedChannels);
    script.start(
        python,
        {QStringLiteral(PIEZO_SOURCE_DIR "/examples/pyvisa_step.py"), QStringLiteral("--resource"),
         QStringLiteral("TCPIP::127.0.0.1::%1::SOCKET").arg(sim.port()), QStringLiteral("--u1"),
         QStringLiteral("60"), QStringLiteral("--delay"), QStringLiteral("0.2"),
         QStringLiteral("--hold"), QStringLiteral("1.0"), QStringLiteral("--csv"), csv});
    ASSERT_TRUE(script.waitForFinished(60000)) << "the script did not finish within 60 s";
    const QString output = QString::fromLocal8Bit(script.readAll());
    std::printf("[ figure ] examples/pyvisa_step.py (%s): %s", qPrintable(python),
                qPrintable(output));
    ASSERT_EQ(script.exitCode(), 0) << output.toStdString();

    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    ASSERT_GT(lines.size(), 1100) << "1.2 s at 1 kHz";
    EXPECT_EQ(lines.front(), QByteArray("t_s,volts,dac_code,counts,position_nm"));
    const QList<QByteArray> first = lines[1].split(',');
    const QList<QByteArray> last = lines.back().split(',');
    ASSERT_EQ(first.size(), 5);
    ASSERT_EQ(last.size(), 5);
    EXPECT_NEAR(first[1].toDouble(), 0.0, 1e-6);
    EXPECT_NEAR(last[1].toDouble(), 60.0, 0.003);
    EXPECT_GT(last[4].toDouble(), first[4].toDouble() + 1000.0) << "the stack did not move";
    // Consecutive ticks: nothing lost between blocks.
    double prev = -1;
    for (int i = 1; i < lines.size(); ++i) {
        const double t = lines[i].split(',').front().toDouble();
        if (prev >= 0) {
            ASSERT_NEAR(t - prev, 0.001, 1e-7) << "row " << i;
        }
        prev = t;
    }
}

// piezodesk's --help and --version print and exit 0 anywhere, a machine without a display
// included (issue 23: they used to abort with the Qt platform error).
#include <gtest/gtest.h>

#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QSettings>
#include <QTemporaryDir>

namespace {

QProcess* runWithoutDisplay(QProcess& p, const QStringList& args) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        env.remove(QString::fromLatin1(name));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezodesk/piezodesk"), args);
    EXPECT_TRUE(p.waitForFinished(30000));
    return &p;
}

TEST(PiezodeskCli, HelpAndVersionPrintAndExitZeroWithoutADisplay) {
    QProcess help;
    runWithoutDisplay(help, {QStringLiteral("--help")});
    EXPECT_EQ(help.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(help.exitCode(), 0) << help.readAllStandardError().toStdString();
    EXPECT_TRUE(help.readAllStandardOutput().contains("--headless"));
    QProcess version;
    runWithoutDisplay(version, {QStringLiteral("--version")});
    EXPECT_EQ(version.exitCode(), 0) << version.readAllStandardError().toStdString();
    EXPECT_TRUE(version.readAllStandardOutput().contains(PIEZODESK_VERSION));
}

// --open FILE opens that session (it was --session, which QGuiApplication took out of the
// arguments: the window then opened the last or a new default session instead).
TEST(PiezodeskCli, OpenOpensThatSessionFile) {
    QTemporaryDir dir;
    const QString session = dir.filePath(QStringLiteral("bench.sqlite"));
    const QString ini = dir.filePath(QStringLiteral("s.ini"));
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("HOME"), dir.path());  // a default session would land here
    env.insert(QStringLiteral("XDG_DATA_HOME"), dir.filePath(QStringLiteral("data")));
    p.setProcessEnvironment(env);
    p.start(
        QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezodesk/piezodesk"),
        {QStringLiteral("--open"), session, QStringLiteral("--settings"), ini,
         QStringLiteral("--device"), QStringLiteral("sim?speed=10"), QStringLiteral("--screenshot"),
         dir.filePath(QStringLiteral("w.png")), QStringLiteral("--after"), QStringLiteral("1")});
    ASSERT_TRUE(p.waitForFinished(60000));
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    EXPECT_TRUE(QFileInfo::exists(session));
    const QSettings s(ini, QSettings::IniFormat);
    EXPECT_EQ(QFileInfo(s.value(QStringLiteral("session/last")).toString()), QFileInfo(session))
        << s.value(QStringLiteral("session/last")).toString().toStdString();
    EXPECT_FALSE(QFileInfo::exists(dir.filePath(QStringLiteral("data/PiezoDesk"))));
}

}  // namespace

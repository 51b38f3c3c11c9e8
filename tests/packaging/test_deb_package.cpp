// The Debian package as a machine that never ran scripts/bootstrap receives it: CPack
// builds it from this build tree into a temporary folder, its control file must name the
// Debian packages of Qt 6 it needs, and `dpkg-deb -x` unpacks it (no root, nothing is
// installed) into a tree whose executables find the bundled Qwt through their
// $ORIGIN-relative RPATH, never /usr/local/qwt. piezoctl --version and piezodesk
// --headless --selftest then run from that tree.
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QSet>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdio>

namespace {

struct ProcessRun {
    bool finished = false;
    int exitCode = -1;
    QString out, err;
};

// The environment of the test without LD_LIBRARY_PATH (or any other loader override), so
// that only the RUNPATH of the unpacked files decides where libraries come from.
QProcessEnvironment cleanEnvironment() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char* name : {"LD_LIBRARY_PATH", "LD_PRELOAD", "QT_PLUGIN_PATH"})
        env.remove(QString::fromLatin1(name));
    return env;
}

ProcessRun run(const QString& program, const QStringList& args, int timeoutMs,
               const QProcessEnvironment& env = cleanEnvironment()) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(program, args);
    ProcessRun r;
    r.finished = p.waitForFinished(timeoutMs);
    if (!r.finished) {
        p.kill();
        p.waitForFinished(5000);
    }
    r.exitCode = r.finished && p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
    r.err = QString::fromLocal8Bit(p.readAllStandardError());
    return r;
}

std::string describe(const QString& what, const ProcessRun& r) {
    return QStringLiteral("%1: %2\nstdout:\n%3\nstderr:\n%4")
        .arg(what,
             r.finished ? QStringLiteral("exit %1").arg(r.exitCode) : "did not finish in time",
             r.out, r.err)
        .toStdString();
}

bool isElf(const QString& path) {
    QFile f(path);
    static const QByteArray magic = QByteArray(1, '\x7f') + "ELF";
    return f.open(QIODevice::ReadOnly) && f.read(4) == magic;
}

// "libqt6core6 (>= 6.4.0), libc6 (>= 2.34) | libc6.1" -> {libqt6core6, libc6, libc6.1}
QSet<QString> packageNames(const QString& depends) {
    QSet<QString> names;
    for (const QString& alternatives : depends.split(',', Qt::SkipEmptyParts)) {
        for (const QString& dep : alternatives.split('|', Qt::SkipEmptyParts)) {
            const QString name = dep.trimmed().section(' ', 0, 0).section(':', 0, 0);
            if (!name.isEmpty())
                names.insert(name);
        }
    }
    return names;
}

double seconds(const QElapsedTimer& t) {
    return t.elapsed() / 1000.0;
}

}  // namespace

TEST(DebPackage, UnpackedTreeRunsWithoutTheBootstrapsQwt) {
    const QString dpkgDeb = QStandardPaths::findExecutable("dpkg-deb");
    if (dpkgDeb.isEmpty())
        GTEST_SKIP() << "no dpkg-deb: the Debian package is built and checked on Debian only";
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    QElapsedTimer total;
    total.start();

    // 1. The package, from the install rules of this build tree (CPack builds nothing: the
    //    test depends on the three executables).
    QElapsedTimer stage;
    stage.start();
    const QString packageDir = tmp.filePath("package");
    const ProcessRun cpack =
        run(QStringLiteral(PIEZO_CPACK_COMMAND),
            {"--config", PIEZO_TEST_BINARY_DIR "/CPackConfig.cmake", "-G", "DEB", "-B", packageDir},
            60000);
    ASSERT_EQ(cpack.exitCode, 0) << describe("cpack", cpack);
    const QStringList debs = QDir(packageDir).entryList({"*.deb"}, QDir::Files);
    ASSERT_EQ(debs.size(), 1) << "cpack made " << debs.join(' ').toStdString();
    const QString deb = QDir(packageDir).filePath(debs.front());
    std::printf("[ figure ] cpack: %s, %lld KiB, %.1f s\n", qPrintable(debs.front()),
                QFileInfo(deb).size() / 1024, seconds(stage));

    // 2. The control file.
    auto field = [&](const char* name) {
        const ProcessRun r = run(dpkgDeb, {"-f", deb, name}, 10000);
        EXPECT_EQ(r.exitCode, 0) << describe(QStringLiteral("dpkg-deb -f %1").arg(name), r);
        return r.out.trimmed();
    };
    EXPECT_EQ(field("Package"), "piezodesk");
    EXPECT_EQ(field("Version"), PIEZODESK_VERSION);
    EXPECT_EQ(field("Section"), "science");
    EXPECT_FALSE(field("Maintainer").isEmpty());
    EXPECT_FALSE(field("Description").isEmpty());
    const QString depends = field("Depends");
    std::printf("[ figure ] Depends: %s\n", qPrintable(depends));
    const QSet<QString> names = packageNames(depends);
    for (const char* needed :
         {"libqt6core6", "libqt6gui6", "libqt6widgets6", "libqt6network6", "libqt6serialport6",
          "libqt6sql6", "libqt6sql6-sqlite", "libqt6svg6", "libc6", "libstdc++6"}) {
        EXPECT_TRUE(names.contains(QString::fromLatin1(needed)))
            << "Depends lacks " << needed << ": " << depends.toStdString();
    }
    for (const QString& name : names) {
        // Qwt travels inside the package: nothing may ask for Debian's Qt 5 Qwt, and every
        // name must be a real package (the machine that built it has them all installed).
        EXPECT_FALSE(PIEZO_BUNDLES_QWT && name.contains("qwt")) << name.toStdString();
        const ProcessRun q = run("dpkg-query", {"-W", "-f=${Status}", name}, 10000);
        EXPECT_TRUE(q.exitCode == 0 && q.out.endsWith("installed"))
            << "Depends names " << name.toStdString() << ", which is not an installed package";
    }

    // 3. Unpacked as a user would look at it, without dpkg -i.
    const QString root = tmp.filePath("root");
    const ProcessRun x = run(dpkgDeb, {"-x", deb, root}, 30000);
    ASSERT_EQ(x.exitCode, 0) << describe("dpkg-deb -x", x);
    const QString bin = root + "/usr/bin/";
    for (const char* path : {"usr/bin/piezodesk", "usr/bin/piezoctl", "usr/bin/piezosim",
                             "usr/share/applications/piezodesk.desktop",
                             "usr/share/icons/hicolor/scalable/apps/piezodesk.svg",
                             "usr/share/icons/hicolor/256x256/apps/piezodesk.png"}) {
        EXPECT_TRUE(QFileInfo::exists(root + '/' + path)) << "the package lacks /" << path;
    }
    if (PIEZO_BUNDLES_QWT) {
        EXPECT_FALSE(QDir(root + "/usr/lib/piezodesk").entryList({"libqwt.so.*"}).isEmpty())
            << "the package lacks /usr/lib/piezodesk/libqwt.so.*";
    }
    QFile desktop(root + "/usr/share/applications/piezodesk.desktop");
    ASSERT_TRUE(desktop.open(QIODevice::ReadOnly));
    const QString entry = QString::fromUtf8(desktop.readAll());
    for (const char* line : {"Exec=piezodesk", "Icon=piezodesk", "Categories=Science;Engineering;"})
        EXPECT_TRUE(entry.contains(QString::fromLatin1(line))) << "the .desktop lacks " << line;
    const QString validate = QStandardPaths::findExecutable("desktop-file-validate");
    if (validate.isEmpty()) {
        std::printf(
            "[ note ] no desktop-file-validate (scripts/bootstrap installs "
            "desktop-file-utils): the .desktop file was not validated\n");
    } else {
        const ProcessRun v = run(validate, {desktop.fileName()}, 10000);
        EXPECT_TRUE(v.exitCode == 0 && v.out.trimmed().isEmpty())
            << describe("desktop-file-validate", v);
    }

    // 4. No file points at the build machine: every RUNPATH is $ORIGIN-relative, and the
    //    loader (no LD_LIBRARY_PATH) resolves every library, Qwt from inside the tree.
    int elfFiles = 0;
    QDirIterator it(root, QDir::Files | QDir::NoSymLinks, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        if (!isElf(path))
            continue;
        ++elfFiles;
        const std::string rel = QDir(root).relativeFilePath(path).toStdString();
        const ProcessRun d = run("readelf", {"-d", path}, 10000);
        ASSERT_EQ(d.exitCode, 0) << describe("readelf -d", d);
        static const QRegularExpression pathEntry(R"(\((?:RPATH|RUNPATH)\).*\[(.*)\])");
        auto m = pathEntry.globalMatch(d.out);
        while (m.hasNext()) {
            for (const QString& dir : m.next().captured(1).split(':', Qt::SkipEmptyParts)) {
                EXPECT_TRUE(dir.startsWith("$ORIGIN"))
                    << rel << " has the RUNPATH entry " << dir.toStdString();
            }
        }
        const ProcessRun l = run("ldd", {path}, 10000);
        ASSERT_EQ(l.exitCode, 0) << describe("ldd " + path, l);
        EXPECT_FALSE(l.out.contains("not found")) << rel << ":\n" << l.out.toStdString();
        EXPECT_FALSE(l.out.contains("/usr/local")) << rel << ":\n" << l.out.toStdString();
        static const QRegularExpression qwt(R"(libqwt[^\s]*\s+=>\s+(\S+))");
        const auto q = qwt.match(l.out);
        if (q.hasMatch()) {
            const QString resolved = QFileInfo(q.captured(1)).canonicalFilePath();
            EXPECT_TRUE(resolved.startsWith(QFileInfo(root).canonicalFilePath() + '/'))
                << rel << " loads Qwt from " << resolved.toStdString();
        }
    }
    EXPECT_GE(elfFiles, PIEZO_BUNDLES_QWT ? 4 : 3);

    // 5. The programs, from the unpacked tree.
    stage.restart();
    const ProcessRun ctl = run(bin + "piezoctl", {"--version"}, 20000);
    EXPECT_EQ(ctl.exitCode, 0) << describe("piezoctl --version", ctl);
    EXPECT_TRUE(ctl.out.contains(PIEZODESK_VERSION)) << ctl.out.toStdString();
    const ProcessRun sim = run(bin + "piezosim", {"--version"}, 20000);
    EXPECT_EQ(sim.exitCode, 0) << describe("piezosim --version", sim);
    EXPECT_TRUE(sim.out.contains(PIEZODESK_VERSION)) << sim.out.toStdString();

    QProcessEnvironment env = cleanEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    const ProcessRun self = run(
        bin + "piezodesk", {"--headless", "--selftest", "--settings", tmp.filePath("selftest.ini")},
        240000, env);  // a bound for a hang: ~70 s alone, 110-145 s beside -j2 tests
    ASSERT_EQ(self.exitCode, 0) << describe("piezodesk --headless --selftest", self);
    std::printf("[ figure ] unpacked piezodesk --headless --selftest, %.1f s:\n%s", seconds(stage),
                qPrintable(self.out));
    std::printf("[ figure ] the whole package check: %.1f s\n", seconds(total));
}

// main() for GUI suites: a QApplication on the offscreen platform unless the caller
// chose another (QT_QPA_PLATFORM=xcb under Xvfb, for instance).
#include "i18n.h"
#include "settings.h"

#include <QApplication>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdio>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    // Never the user's settings: a file of this run's own.
    QTemporaryDir settingsDir;
    piezo::ui::Settings::useFile(settingsDir.filePath(QStringLiteral("piezodesk.ini")));
    // PIEZO_TEST_LANG=zh_CN runs a suite in that language, as main.cpp's --lang would.
    if (!qEnvironmentVariableIsEmpty("PIEZO_TEST_LANG") &&
        !piezo::ui::installTranslation(app, QLocale(qEnvironmentVariable("PIEZO_TEST_LANG")))) {
        std::fprintf(stderr, "no translation for PIEZO_TEST_LANG=%s\n",
                     qPrintable(qEnvironmentVariable("PIEZO_TEST_LANG")));
        return 1;
    }
    piezo::ui::useNumberLocale();  // as main.cpp: the numbers the operator sees
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

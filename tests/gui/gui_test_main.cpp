// main() for GUI suites: a QApplication on the offscreen platform unless the caller
// chose another (QT_QPA_PLATFORM=xcb under Xvfb, for instance).
#include "settings.h"

#include <QApplication>
#include <QTemporaryDir>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    // Never the user's settings: a file of this run's own.
    QTemporaryDir settingsDir;
    piezo::ui::Settings::useFile(settingsDir.filePath(QStringLiteral("piezodesk.ini")));
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

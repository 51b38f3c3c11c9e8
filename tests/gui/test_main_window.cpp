// The main window on the offscreen platform, against the embedded controller.
#include "i18n.h"
#include "live_plot.h"
#include "main_window.h"
#include "support/wait.h"

#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QTranslator>
#include <QLineEdit>
#include <QPushButton>

#include <gtest/gtest.h>

using piezo::device::DeviceClient;
using piezo::test::waitUntil;

TEST(MainWindow, VoltageSetThroughTheWidgetMovesThePlottedDisplacement) {
    piezo::ui::MainWindow w(QStringLiteral("sim?speed=50&seed=3"));
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(waitUntil([&] { return w.client().state() == DeviceClient::State::Connected; }, 5000));
    ASSERT_TRUE(waitUntil([&] { return w.plot()->plottedSamples() >= 5; }, 5000)) << "no live samples";
    const double before = w.plot()->samples().back().positionNm;
    EXPECT_NEAR(w.plot()->samples().back().volts, 0.0, 1e-9);

    w.voltageSpin()->setValue(25.0);
    w.applyButton()->click();
    // The plot must show the new voltage and, 50x faster than real time, a displacement
    // that has left its starting point by far more than the 3 nm sensor noise.
    EXPECT_TRUE(waitUntil([&] { return std::abs(w.plot()->samples().back().volts - 25.0) < 0.01; }, 3000));
    EXPECT_TRUE(waitUntil([&] { return std::abs(w.plot()->samples().back().positionNm - before) > 300.0; }, 5000))
        << "displacement stayed at " << w.plot()->samples().back().positionNm << " nm";
    EXPECT_EQ(w.plot()->lostSamples(), 0u);
}

TEST(MainWindow, StopButtonRampsTheOutputToZero) {
    piezo::ui::MainWindow w(QStringLiteral("sim?speed=20"));
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(waitUntil([&] { return w.client().state() == DeviceClient::State::Connected; }, 5000));
    w.voltageSpin()->setValue(80.0);
    w.applyButton()->click();
    ASSERT_TRUE(waitUntil([&] { return !w.plot()->samples().empty() && w.plot()->samples().back().volts > 79.9; }, 5000));
    ASSERT_TRUE(w.emergencyStopButton()->isEnabled());
    w.emergencyStopButton()->click();
    EXPECT_TRUE(waitUntil([&] { return w.plot()->samples().back().volts == 0.0; }, 3000))
        << "output still at " << w.plot()->samples().back().volts << " V after STOP";
    EXPECT_EQ(w.voltageSpin()->value(), 0.0);
}

TEST(MainWindow, MalformedAddressIsReportedWithoutConnecting) {
    piezo::ui::MainWindow w(QStringLiteral("tcp://"));
    w.show();
    w.connectToDevice();
    EXPECT_EQ(w.client().state(), DeviceClient::State::Disconnected);
    EXPECT_FALSE(w.applyButton()->isEnabled());
}

TEST(MainWindow, RefusedConnectionLeavesTheWindowUsable) {
    // Port 1 on loopback: nothing listens there, the connection is refused at once.
    piezo::ui::MainWindow w(QStringLiteral("tcp://127.0.0.1:1"));
    w.show();
    w.connectToDevice();
    EXPECT_TRUE(waitUntil([&] { return w.client().state() == DeviceClient::State::Disconnected; }, 4000));
    w.addressEdit()->setText(QStringLiteral("sim?speed=50"));
    w.connectToDevice();
    EXPECT_TRUE(waitUntil([&] { return w.client().state() == DeviceClient::State::Connected; }, 5000));
}

TEST(MainWindow, GermanTranslationIsShippedAndUsed) {
    ASSERT_TRUE(piezo::ui::installTranslation(*QCoreApplication::instance(), QLocale(QLocale::German)));
    piezo::ui::MainWindow w(QStringLiteral("sim"));
    EXPECT_EQ(w.applyButton()->text(), QStringLiteral("Anwenden"));
    EXPECT_EQ(w.emergencyStopButton()->text(), QStringLiteral("STOPP  (alle auf 0 V)"));
    // Back to the source language for the other tests.
    for (QTranslator* t : QCoreApplication::instance()->findChildren<QTranslator*>()) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }
    piezo::ui::MainWindow english(QStringLiteral("sim"));
    EXPECT_EQ(english.applyButton()->text(), QStringLiteral("Apply"));
}

// The main window on the offscreen platform, against the embedded controller.
#include "i18n.h"
#include "main_window.h"
#include "models/runs_model.h"
#include "plots/live_view.h"
#include "settings.h"
#include "support/wait.h"
#include "widgets/output_panel.h"

#include <QTemporaryDir>

#include <QComboBox>
#include <QCoreApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QToolButton>
#include <QTranslator>

#include <qwt_plot.h>
#include <qwt_plot_item.h>
#include <qwt_text.h>

#include <gtest/gtest.h>

using piezo::device::DeviceClient;
using piezo::test::waitUntil;

namespace {
// Every window of these tests writes its runs to a session file of its own.
QString tempSession() {
    static QTemporaryDir dir;
    static int n = 0;
    return dir.filePath(QStringLiteral("window-%1.sqlite").arg(++n));
}
}  // namespace

TEST(MainWindow, VoltageSetThroughTheWidgetMovesThePlottedDisplacement) {
    piezo::ui::MainWindow w(QStringLiteral("sim?speed=50&seed=3"), tempSession());
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(
        waitUntil([&] { return w.client().state() == DeviceClient::State::Connected; }, 5000));
    auto* live = w.liveView();
    const int ch = w.session().channel();
    ASSERT_TRUE(waitUntil([&] { return live->pointCount(ch) >= 5; }, 5000)) << "no live samples";
    const double before = live->latestPositionNm(ch);
    EXPECT_NEAR(live->latestVolts(ch), 0.0, 1e-6);

    w.outputPanel()->voltageSpin()->setValue(25.0);
    w.outputPanel()->applyButton()->click();
    // The plot must show the new voltage and, 50x faster than real time, a displacement
    // that has left its starting point by far more than the 3 nm sensor noise.
    EXPECT_TRUE(waitUntil([&] { return std::abs(live->latestVolts(ch) - 25.0) < 0.01; }, 3000));
    EXPECT_TRUE(
        waitUntil([&] { return std::abs(live->latestPositionNm(ch) - before) > 300.0; }, 5000))
        << "displacement stayed at " << live->latestPositionNm(ch) << " nm";
}

TEST(MainWindow, StopButtonRampsTheOutputToZero) {
    piezo::ui::MainWindow w(QStringLiteral("sim?speed=20"), tempSession());
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(
        waitUntil([&] { return w.client().state() == DeviceClient::State::Connected; }, 5000));
    w.outputPanel()->voltageSpin()->setValue(80.0);
    w.outputPanel()->applyButton()->click();
    auto* live = w.liveView();
    const int ch = w.session().channel();
    ASSERT_TRUE(waitUntil([&] { return live->latestVolts(ch) > 79.9; }, 5000));
    ASSERT_TRUE(w.outputPanel()->stopButton()->isEnabled());
    w.outputPanel()->stopButton()->click();
    EXPECT_TRUE(waitUntil([&] { return live->latestVolts(ch) == 0.0; }, 3000))
        << "output still at " << live->latestVolts(ch) << " V after STOP";
    EXPECT_EQ(w.outputPanel()->voltageSpin()->value(), 0.0);
}

TEST(MainWindow, MalformedAddressIsReportedWithoutConnecting) {
    piezo::ui::MainWindow w(QStringLiteral("tcp://"), tempSession());
    w.show();
    w.connectToDevice();
    EXPECT_EQ(w.client().state(), DeviceClient::State::Disconnected);
    EXPECT_FALSE(w.outputPanel()->applyButton()->isEnabled());
}

TEST(MainWindow, RefusedConnectionLeavesTheWindowUsable) {
    // Port 1 on loopback: nothing listens there, the connection is refused at once.
    piezo::ui::MainWindow w(QStringLiteral("tcp://127.0.0.1:1"), tempSession());
    w.show();
    w.connectToDevice();
    EXPECT_TRUE(
        waitUntil([&] { return w.client().state() == DeviceClient::State::Disconnected; }, 4000));
    w.addressEdit()->setText(QStringLiteral("sim?speed=50"));
    w.connectToDevice();
    EXPECT_TRUE(
        waitUntil([&] { return w.client().state() == DeviceClient::State::Connected; }, 5000));
}

TEST(MainWindow, GermanTranslationIsShippedAndUsed) {
    ASSERT_TRUE(
        piezo::ui::installTranslation(*QCoreApplication::instance(), QLocale(QLocale::German)));
    piezo::ui::MainWindow w(QStringLiteral("sim"), tempSession());
    EXPECT_EQ(w.outputPanel()->applyButton()->text(), QStringLiteral("Anwenden"));
    EXPECT_EQ(w.outputPanel()->stopButton()->text(), QStringLiteral("STOPP  (alle auf 0 V)"));
    // Back to the source language for the other tests.
    for (QTranslator* t : QCoreApplication::instance()->findChildren<QTranslator*>()) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }
    piezo::ui::MainWindow english(QStringLiteral("sim"), tempSession());
    EXPECT_EQ(english.outputPanel()->applyButton()->text(), QStringLiteral("Apply"));
}

// The Live page draws the trace the Live view dock draws: the dock steps aside on that page
// and comes back on the others; the layout saved on close keeps the dock.
TEST(MainWindow, TheLiveDockStepsAsideOnTheLivePageOnly) {
    QTemporaryDir dir;
    piezo::ui::MainWindow w(QStringLiteral("sim?speed=10"),
                            dir.filePath(QStringLiteral("dock.sqlite")));
    w.resize(1280, 800);
    w.show();
    auto* dock = w.findChild<QDockWidget*>(QStringLiteral("liveDock"));
    ASSERT_TRUE(dock);
    ASSERT_EQ(w.pageNames().front(), QStringLiteral("live"));
    EXPECT_FALSE(dock->isVisible()) << "the window opens on the Live page";
    w.showPage(QStringLiteral("position"));
    EXPECT_TRUE(dock->isVisible());
    w.showPage(QStringLiteral("live"));
    EXPECT_FALSE(dock->isVisible());
    w.showPage(QStringLiteral("sweep"));
    EXPECT_TRUE(dock->isVisible());
    // Closed by the operator on another page, it stays closed on every page.
    dock->close();
    w.showPage(QStringLiteral("live"));
    w.showPage(QStringLiteral("tuning"));
    EXPECT_FALSE(dock->isVisible());
}

// An initialization taken while the stack still crept (the self-test's after 30 V -> 0 V:
// zero ~2600 nm, std 58 nm) says so in its one-line result, not only in its panel.
TEST(RunsModel, AnInitializationThatDriftedSaysTheStackWasNotAtRest) {
    piezo::store::RunInfo run;
    run.type = QStringLiteral("init");
    run.result =
        QJsonObject{{"zero_nm", 2604.93}, {"std_nm", 57.91},       {"drift_nm_per_s", -38.4},
                    {"drift_nm", -190.1}, {"drift_warning", true}, {"duration_s", 4.95}};
    EXPECT_EQ(
        piezo::ui::RunsModel::keyResult(run),
        QStringLiteral("zero 2604.93 nm, std 57.91 nm; NOT AT REST: drifting -38.40 nm/s "
                       "(-190.1 nm over 5.0 s): initialize again when the stack has settled"));
    // With the wait it measured.
    run.result[QStringLiteral("rest_after_s")] = 21.45;
    EXPECT_EQ(piezo::ui::RunsModel::keyResult(run),
              QStringLiteral("zero 2604.93 nm, std 57.91 nm; NOT AT REST: drifting -38.40 nm/s "
                             "(-190.1 nm over 5.0 s): at rest 21.4 s after the readings began; "
                             "initialize again after that wait"));
    run.result[QStringLiteral("drift_warning")] = false;
    EXPECT_EQ(piezo::ui::RunsModel::keyResult(run),
              QStringLiteral("zero 2604.93 nm, std 57.91 nm"));
}

// The operator picks what the live view draws (issue 23): M1's X, Y and Z together at
// 1000 records/s from the view's own channel menu and rate list; the three are streamed
// and drawn, the rate's tooltip says what the link's budget made of it, and a new window
// with the same settings starts with the same choice.
TEST(LiveView, TheOperatorsChannelsAndRateAreDrawnAndKept) {
    QTemporaryDir dir;
    {
        piezo::ui::MainWindow w(QStringLiteral("sim?speed=10"), dir.filePath("live.sqlite"));
        w.show();
        w.connectToDevice();
        ASSERT_TRUE(waitUntil([&] { return w.session().hasControl(); }, 8000));
        w.showPage(QStringLiteral("live"));
        auto* view = w.liveView();
        ASSERT_NE(view->channelsButton(), nullptr);
        for (QAction* a : view->channelsButton()->menu()->actions())
            if (a->data().toInt() == 2 || a->data().toInt() == 3)
                a->trigger();
        const int fast = view->rateCombo()->findData(1000);
        ASSERT_GE(fast, 0);
        view->rateCombo()->setCurrentIndex(fast);
        Q_EMIT view->rateCombo()->activated(fast);
        EXPECT_EQ(w.session().liveChannels(), (QList<int>{1, 2, 3}));
        EXPECT_EQ(w.session().liveRateHz(), 1000.0);
        EXPECT_EQ(view->channelsButton()->text(), QStringLiteral("Channels (3)"));
        ASSERT_TRUE(waitUntil(
            [&] {
                return view->pointCount(2) > 200 && view->pointCount(3) > 200 &&
                       w.session().liveRecorderPlan().contains(QStringLiteral("1000"));
            },
            8000))
            << view->pointCount(2) << " " << w.session().liveRecorderPlan().toStdString();
        EXPECT_TRUE(view->rateCombo()->toolTip().contains(
            QStringLiteral("1000 records/s of channels 1, 2, 3, as asked")))
            << view->rateCombo()->toolTip().toStdString();
        // One displacement and one output curve per channel in the legend.
        int drawn = 0;
        for (const QwtPlotItem* item : view->plot()->itemList())
            if (item->title().text().contains(QStringLiteral("displacement")))
                ++drawn;
        EXPECT_EQ(drawn, 3);
        EXPECT_FALSE(view->planLabel()->isVisible() && !view->planLabel()->text().isEmpty())
            << "a loopback link limits nothing";
    }
    piezo::ui::Settings::instance().sync();
    piezo::ui::MainWindow again(QStringLiteral("sim?speed=10"), dir.filePath("again.sqlite"));
    EXPECT_EQ(again.session().liveChannels(), (QList<int>{1, 2, 3}));
    EXPECT_EQ(again.session().liveRateHz(), 1000.0);
    // Back to one channel at 100 /s, so the other suites start from the defaults.
    again.liveView()->setLiveChoice({1}, 100);
    EXPECT_EQ(again.session().liveChannels(), (QList<int>{1}));
}

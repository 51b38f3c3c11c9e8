// The Position page (issue 21) through its widgets, as an operator uses it, on the `paper`
// profile of the embedded controller at high speed: the ITAE design of eq. (1) applied on
// M1's three axes (what Tune PID's Apply sends), loops closed from the page, a
// manipulator move, jogs, the keyboard jog's switch, a stored position and the safe
// go-to back to it, a limit that refuses a target with nothing sent, a coarse run, STOP.
#include "control/tuning.h"
#include "gui_support.h"
#include "main_window.h"
#include "pages/position_page.h"
#include "settings.h"
#include "store/session_store.h"
#include "support/wait.h"
#include "widgets/axis_bar.h"
#include "widgets/manipulator_panel.h"
#include "widgets/output_panel.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using piezo::session::LoopMode;
using piezo::session::Positioner;
using piezo::test::waitUntil;
using piezo::ui::MainWindow;
using piezo::ui::ManipulatorPanel;
using piezo::ui::PositionPage;

namespace {

// The mean displacement of the channel over the last `seconds` of device time.
double heldMean(MainWindow& w, int channel, double seconds = 1.0) {
    std::vector<piezo::data::Sample> s;
    w.session().buffer(channel).copySince(0, s);
    if (s.empty())
        return std::nan("");
    const double until = s.back().t;
    double sum = 0;
    int n = 0;
    for (auto it = s.rbegin(); it != s.rend() && it->t > until - seconds; ++it, ++n)
        sum += it->positionNm;
    return n > 0 ? sum / n : std::nan("");
}

bool lampsLit(ManipulatorPanel* p) {
    for (int a = 0; a < 3; ++a)
        if (!p->onTargetLamp(a)->property("onTarget").toBool())
            return false;
    return true;
}

// Waits until the three axes of M1 are on target at the targets the page sent (the status
// is polled every 250 ms: a lamp lit before the move is not an arrival) and have stayed so
// for `holdS` of device time (the mean is then over settled samples).
bool settled(MainWindow& w, ManipulatorPanel* p, double holdS = 1.2, int timeoutMs = 60000) {
    double since = -1;
    auto atTargets = [&] {
        for (int ch = 1; ch <= 3; ++ch)
            if (std::abs(w.session().status(ch).setpointNm -
                         w.positionPage()->positioner().target(ch)) > 1e-6)
                return false;
        return true;
    };
    return waitUntil(
        [&] {
            if (!lampsLit(p) || !atTargets()) {
                since = -1;
                return false;
            }
            if (since < 0)
                since = w.session().deviceSeconds();
            return w.session().deviceSeconds() - since >= holdS;
        },
        timeoutMs);
}

void setTargets(ManipulatorPanel* p, double x, double y, double z) {
    for (auto [a, v] : {std::pair{0, x}, std::pair{1, y}, std::pair{2, z}}) {
        p->targetEdit(a)->selectAll();
        QTest::keyClicks(p->targetEdit(a), QString::number(v));
    }
}

}  // namespace

TEST(PositionPage, AnOperatorMovesJogsStoresReturnsAndStopsManipulatorOne) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?profile=paper&speed=2000&seed=5&state=none"),
                 dir.filePath(QStringLiteral("position.sqlite")));
    w.resize(1280, 800);
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    auto& session = w.session();
    session.setLiveChannels({1, 2, 3});
    // The page is the step after Live.
    ASSERT_GE(w.pageNames().size(), 2);
    EXPECT_EQ(w.pageNames().at(1), QStringLiteral("position"));
    w.showPage(QStringLiteral("position"));
    auto* page = w.positionPage();
    ManipulatorPanel* m1 = page->panel(1);
    ASSERT_TRUE(waitUntil([&] { return session.deviceSettings(1).has_value(); }, 5000));

    // Before a design: closing the loop is refused, saying what is missing.
    QComboBox* loopX = m1->loopCombo(0);
    const int closedIndex = loopX->findData(static_cast<int>(LoopMode::Closed));
    loopX->setCurrentIndex(closedIndex);
    Q_EMIT loopX->activated(closedIndex);
    EXPECT_TRUE(page->messageLabel()->text().contains(QStringLiteral("Tune PID")))
        << page->messageLabel()->text().toStdString();

    // The ITAE design of eq. (1) on M1's three axes, then their loops closed from the page.
    const auto design = piezo::control::tunePid(piezo::control::paperModel(),
                                                piezo::control::TuningMethod::Itae, {});
    ASSERT_TRUE(design.ok);
    int applied = 0;
    for (int ch = 1; ch <= 3; ++ch)
        session.applyPidGains(ch, design.gains, design.reference, {},
                              [&](bool ok, const QString& why, qint64) {
                                  EXPECT_TRUE(ok) << why.toStdString();
                                  ++applied;
                              });
    ASSERT_TRUE(waitUntil([&] { return applied == 3; }, 5000));
    for (int a = 0; a < 3; ++a) {
        QComboBox* loop = m1->loopCombo(a);
        loop->setCurrentIndex(closedIndex);
        Q_EMIT loop->activated(closedIndex);
    }
    ASSERT_TRUE(waitUntil(
        [&] {
            return session.status(1).closedLoop && session.status(2).closedLoop &&
                   session.status(3).closedLoop;
        },
        5000));

    // Go to (2, 3, 1) um: the three on-target lamps light.
    setTargets(m1, 2000, 3000, 1000);
    QTest::mouseClick(m1->goAllButton(), Qt::LeftButton);
    ASSERT_TRUE(settled(w, m1)) << page->messageLabel()->text().toStdString();
    EXPECT_NEAR(session.status(1).setpointNm, 2000, 1e-6);
    EXPECT_NEAR(session.status(2).setpointNm, 3000, 1e-6);
    EXPECT_NEAR(session.status(3).setpointNm, 1000, 1e-6);
    // Within the on-target window (5 nm) the lamps stand for.
    EXPECT_NEAR(heldMean(w, 1), 2000, 5);
    EXPECT_NEAR(heldMean(w, 3), 1000, 5);

    // Ten clicks of +10 nm on X: the setpoint moves by exactly 100 nm, the held position by
    // 100 +- 3 nm.
    QTest::mouseClick(m1->jogStepGroup()->button(10), Qt::LeftButton);
    const double setBefore = session.status(1).setpointNm;
    const double heldBefore = heldMean(w, 1);
    for (int i = 0; i < 10; ++i)
        QTest::mouseClick(m1->jogPlus(0), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(
        [&] { return std::abs(session.status(1).setpointNm - (setBefore + 100)) < 1e-6; }, 10000))
        << session.status(1).setpointNm;
    ASSERT_TRUE(settled(w, m1));
    EXPECT_NEAR(session.status(1).setpointNm - setBefore, 100.0, 1e-6);
    EXPECT_NEAR(heldMean(w, 1) - heldBefore, 100.0, 3.0);
    // The target field took each jog's target: Go now holds the axis where it is.
    EXPECT_EQ(m1->targetEdit(0)->text(), QString::number(setBefore + 100, 'f', 1));
    // The jog step is remembered.
    EXPECT_EQ(piezo::ui::Settings::instance().value(piezo::ui::Settings::kJogStepNm).toInt(), 10);

    // Keyboard jog: inert until switched on, then Right = +X by the jog step.
    int moves = 0;
    QObject::connect(&session.client(), &piezo::device::DeviceClient::sent, page,
                     [&](const QString& command, bool) {
                         if (command.contains(QStringLiteral(":POS ")) ||
                             command.contains(QStringLiteral("MOVE")))
                             ++moves;
                     });
    const double beforeKey = session.status(1).setpointNm;
    page->setFocus();
    QTest::keyClick(page, Qt::Key_Right);
    waitUntil([] { return false; }, 300);
    EXPECT_EQ(moves, 0) << "a key moved the stack with keyboard jog off";
    EXPECT_EQ(session.status(1).setpointNm, beforeKey);
    QTest::mouseClick(page->keyboardJogButton(), Qt::LeftButton);
    ASSERT_TRUE(page->keyboardJogButton()->isChecked());
    EXPECT_TRUE(page->keyboardJogButton()->text().contains(QStringLiteral("ON")));
    page->setFocus();
    QTest::keyClick(page, Qt::Key_Right);
    ASSERT_TRUE(waitUntil(
        [&] { return std::abs(session.status(1).setpointNm - (beforeKey + 10)) < 1e-6; }, 5000));
    EXPECT_EQ(moves, 1);
    QTest::mouseClick(page->keyboardJogButton(), Qt::LeftButton);
    ASSERT_TRUE(settled(w, m1));

    // A stored position: saved here, the stack moved elsewhere, Go to comes back with Z
    // retracted first.
    const std::array<double, 3> stored{session.status(1).setpointNm, session.status(2).setpointNm,
                                       session.status(3).setpointNm};
    m1->positionNameEdit()->setText(QStringLiteral("Sample"));
    QTest::mouseClick(m1->saveCurrentButton(), Qt::LeftButton);
    QListWidget* list = m1->positionList();
    int row = -1;
    for (int i = 0; i < list->count(); ++i)
        if (list->item(i)->data(Qt::UserRole + 1).toString() == QStringLiteral("Sample"))
            row = i;
    ASSERT_GE(row, 0) << "stored positions: " << list->count();
    ASSERT_TRUE(session.store()->positions(1).size() >= 3);  // Park, Work, Sample
    setTargets(m1, 3500, 1500, 2500);
    QTest::mouseClick(m1->goAllButton(), Qt::LeftButton);
    ASSERT_TRUE(settled(w, m1));
    list->setCurrentRow(row);
    EXPECT_TRUE(m1->planLabel()->text().contains(QStringLiteral("retract Z")))
        << m1->planLabel()->text().toStdString();
    std::vector<std::array<double, 3>> path;  // setpoints while it runs
    bool ended = false, arrived = false;
    QObject::connect(&page->positioner(), &Positioner::goToEnded, page,
                     [&](int, bool ok, const QString&) {
                         ended = true;
                         arrived = ok;
                     });
    QObject::connect(&session, &piezo::session::AppSession::statusUpdated, page, [&] {
        if (!ended)
            path.push_back({session.status(1).setpointNm, session.status(2).setpointNm,
                            session.status(3).setpointNm});
    });
    QTest::mouseClick(m1->goToButton(), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return ended; }, 90000));
    ASSERT_TRUE(arrived) << page->messageLabel()->text().toStdString();
    ASSERT_TRUE(settled(w, m1));
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(heldMean(w, a + 1), stored[static_cast<std::size_t>(a)], 5.0) << "axis " << a;
        // The target fields say the stored position, not the 3500, 1500, 2500 typed before.
        EXPECT_EQ(m1->targetEdit(a)->text(),
                  QString::number(stored[static_cast<std::size_t>(a)], 'f', 1))
            << "axis " << a;
    }
    // The recorded Z went down by the retract (2000 nm, to 500 nm) before X left 3500 nm.
    ASSERT_FALSE(path.empty());
    std::size_t xLeaves = path.size();
    for (std::size_t i = 0; i < path.size(); ++i)
        if (std::abs(path[i][0] - 3500) > 1.0) {
            xLeaves = i;
            break;
        }
    ASSERT_LT(xLeaves, path.size());
    const double zBeforeX = path[xLeaves][2];
    EXPECT_NEAR(zBeforeX, 2500 - 2000, 1.0) << "Z was at " << zBeforeX << " nm when X left";

    // A limit sent from the page refuses a target beyond it, and nothing goes out.
    m1->tabs()->setCurrentIndex(2);
    m1->limitMin(0)->setValue(1000);
    m1->limitMax(0)->setValue(2500);
    QTest::mouseClick(m1->applyLimitsButton(), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(
        [&] {
            const auto& s = session.deviceSettings(1);
            return s && s->positioning.limitMaxNm == 2500;
        },
        5000));
    moves = 0;
    m1->targetEdit(0)->selectAll();
    QTest::keyClicks(m1->targetEdit(0), QStringLiteral("3000"));
    QTest::mouseClick(m1->goButton(0), Qt::LeftButton);
    waitUntil([] { return false; }, 300);
    EXPECT_EQ(moves, 0);
    EXPECT_TRUE(page->messageLabel()->text().contains(QStringLiteral("above the soft limit")))
        << page->messageLabel()->text().toStdString();
    EXPECT_NEAR(session.status(1).setpointNm, stored[0], 1e-6);
    EXPECT_NEAR(m1->axisBar(0)->travel().second, 2500, 1e-9);

    // Coarse: +500 steps move the virtual slider by 500 nominal steps (100 nm each at the
    // default 100 V) within the model's spread (3 % a step, 0.2 % over 500).
    auto truePosition = [&] {
        std::optional<double> v;
        bool done = false;
        session.simulatedCoarseTruePosition(1, [&](std::optional<double> p, const QString&) {
            v = p;
            done = true;
        });
        EXPECT_TRUE(waitUntil([&] { return done; }, 3000));
        return v.value_or(std::nan(""));
    };
    const double slider0 = truePosition();
    bool coarseDone = false;
    QObject::connect(&session, &piezo::session::AppSession::coarseRunEnded, page,
                     [&](int ch, bool complete) {
                         if (ch == 1)
                             coarseDone = complete;
                     });
    m1->tabs()->setCurrentIndex(1);
    m1->coarseStepsSpin(0)->setValue(500);
    QTest::mouseClick(m1->coarsePlus(0), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return coarseDone; }, 30000));
    EXPECT_NEAR(truePosition() - slider0, 500 * 100.0, 500 * 100.0 * 0.01);
    ASSERT_TRUE(waitUntil(
        [&] { return m1->coarseLabel(0)->text().startsWith(QStringLiteral("500 ")); }, 3000))
        << m1->coarseLabel(0)->text().toStdString();

    // STOP mid-move: every output ends where the E-stop ramp ends (0 V), the page says so.
    // (Y travels 12 um at 40 nm/s: 300 s of device time, long enough to be seen moving.)
    setTargets(m1, 2400, 15000, 1500);
    QTest::mouseClick(m1->goAllButton(), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return session.status(2).moving; }, 5000));
    QTest::mouseClick(w.outputPanel()->stopButton(), Qt::LeftButton);
    EXPECT_TRUE(page->messageLabel()->text().contains(QStringLiteral("EMERGENCY STOP")))
        << page->messageLabel()->text().toStdString();
    EXPECT_TRUE(waitUntil(
        [&] {
            for (int ch = 1; ch <= 3; ++ch)
                if (session.status(ch).closedLoop || session.status(ch).volts > 0.0)
                    return false;
            return true;
        },
        10000))
        << session.status(1).volts << " " << session.status(2).volts << " "
        << session.status(3).volts;
    EXPECT_EQ(m1->loopCombo(0)->currentData().toInt(), static_cast<int>(LoopMode::Open));

    // A controller that starts without a saved state (a new embedded one, state=none) has
    // lost the designs this session applied: the page names the channels and re-applies.
    EXPECT_FALSE(page->restartBanner()->isVisible());
    session.disconnectDevice();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    ASSERT_TRUE(waitUntil([&] { return page->restartBanner()->isVisible(); }, 8000));
    EXPECT_TRUE(
        page->restartBanner()->text().contains(QStringLiteral("1 (M1 X), 2 (M1 Y), 3 (M1 Z)")))
        << page->restartBanner()->text().toStdString();
    EXPECT_FALSE(session.deviceSettings(1)->hasDesign());
    QTest::mouseClick(page->reapplyButton(), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(
        [&] {
            for (int ch = 1; ch <= 3; ++ch)
                if (!session.deviceSettings(ch) || !session.deviceSettings(ch)->hasDesign())
                    return false;
            return true;
        },
        8000));
    EXPECT_NEAR(session.deviceSettings(2)->gains.kd, design.gains.kd, 1e-6 * design.gains.kd);
    EXPECT_FALSE(page->restartBanner()->isVisible());
    std::printf("position page refresh: %.3f ms per refresh over %d refreshes\n",
                page->refreshMs() / std::max(1, page->refreshCount()), page->refreshCount());
}

// The operator's workspace through its widgets, on the offscreen platform: every procedure
// of the paper from its form, refused entries, cancel, a lost link, the session table, the
// export and the report. Each window has a temporary session file (and gui_test_main a
// temporary settings file); the embedded controller runs fast so each run takes seconds.
#include "gui_support.h"
#include "main_window.h"
#include "models/runs_model.h"
#include "pages/experiment_page.h"
#include "pages/result_view.h"
#include "pages/session_page.h"
#include "report.h"
#include "store/session_store.h"
#include "support/piezosim_process.h"
#include "support/wait.h"
#include "widgets/parameter_form.h"

#include <QFile>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

#include <gtest/gtest.h>

#include <cmath>

using piezo::experiment::Status;
using piezo::test::waitUntil;
using piezo::ui::ExperimentPage;
using piezo::ui::MainWindow;

namespace {

void type(ExperimentPage* page, const QString& key, const QString& text) {
    auto* edit = qobject_cast<QLineEdit*>(page->form()->field(key));
    ASSERT_NE(edit, nullptr) << key.toStdString();
    edit->selectAll();
    QTest::keyClicks(edit, text);  // typed, as an operator would
    ASSERT_EQ(edit->text(), text);
}

// One refused entry: the field, what is typed, and the sentence that refuses it.
struct Refusal {
    QString key, text, needle;
};

// Types each entry into a fresh form (after `prepare`, which fills what the entry needs
// beside it): Start goes off, the message says why, the form marks that field, and
// neither a click nor the shortcut starts anything.
void expectRefused(ExperimentPage* page, const std::vector<Refusal>& entries,
                   const std::function<void()>& prepare = {}) {
    for (const auto& [key, text, needle] : entries) {
        page->form()->resetToDefaults();
        if (prepare)
            prepare();
        ASSERT_TRUE(page->startButton()->isEnabled()) << page->validationMessage().toStdString();
        type(page, key, text);
        EXPECT_FALSE(page->startButton()->isEnabled()) << key.toStdString();
        EXPECT_TRUE(page->messageLabel()->isVisible()) << key.toStdString();
        EXPECT_TRUE(page->messageLabel()->text().contains(needle))
            << page->messageLabel()->text().toStdString();
        EXPECT_FALSE(page->form()->field(key)->styleSheet().isEmpty()) << key.toStdString();
        QTest::mouseClick(page->startButton(), Qt::LeftButton);
        QTest::keyClick(page, Qt::Key_R, Qt::ControlModifier);
    }
    page->form()->resetToDefaults();
}

// Clicks Start and waits for the run to end; the experiment it ran.
piezo::experiment::Experiment* runPage(MainWindow& w, const QString& kind, int timeoutMs) {
    auto* page = w.experimentPage(kind);
    w.showPage(kind);
    EXPECT_TRUE(page->startButton()->isEnabled())
        << kind.toStdString() << ": " << page->validationMessage().toStdString();
    QTest::mouseClick(page->startButton(), Qt::LeftButton);
    auto* e = page->experiment();
    EXPECT_NE(e, nullptr);
    if (!e)
        return nullptr;
    EXPECT_TRUE(waitUntil([&] { return e->status() != Status::Running; }, timeoutMs))
        << kind.toStdString();
    waitUntil([] { return false; }, 100);  // the page's own end handling
    return e;
}

QString fixed(const QJsonObject& r, const char* key, int prec) {
    return QString::number(r[QLatin1String(key)].toDouble(), 'f', prec);
}

}  // namespace

TEST(Workspace, EveryProcedureRunsFromItsFormAndTheResultPanelShowsCoresFigures) {
    QTemporaryDir dir;
    const QString db = dir.filePath("day.sqlite");
    MainWindow w(QStringLiteral("sim?speed=500&seed=5"), db);
    w.resize(1280, 800);
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));

    // Initialization with the paper's defaults (100 readings every 50 ms).
    auto* e = runPage(w, "init", 20000);
    ASSERT_EQ(e->status(), Status::Completed) << e->failureReason().toStdString();
    auto* summary = w.experimentPage("init")->resultView()->summary();
    EXPECT_TRUE(summary->text().contains(fixed(e->result(), "zero_nm", 2)))
        << summary->text().toStdString();
    EXPECT_EQ(e->result()["samples"].toInt(), 100);

    // A coarse sweep: the paper's form, increment and dwell typed coarser.
    auto* sweep = w.experimentPage("sweep");
    type(sweep, "increment", "30");
    type(sweep, "dwell", "300");
    e = runPage(w, "sweep", 60000);
    ASSERT_EQ(e->status(), Status::Completed) << e->failureReason().toStdString();
    const QJsonObject sr = e->result();
    const double slope = sr["fit"].toObject()["coefficients"].toArray()[0].toDouble();
    EXPECT_NEAR(slope, 1.3, 0.1) << "eq. (2)'s slope";
    EXPECT_TRUE(sweep->resultView()->summary()->text().contains(QString::number(slope, 'g', 6)));
    EXPECT_TRUE(
        sweep->resultView()->summary()->text().contains(fixed(sr, "hysteresis_percent", 2)));
    EXPECT_EQ(sr["levels"].toInt(), 11);

    auto* step = w.experimentPage("step");
    type(step, "to", "60");
    e = runPage(w, "step", 60000);
    ASSERT_EQ(e->status(), Status::Completed) << e->failureReason().toStdString();
    EXPECT_TRUE(
        step->resultView()->summary()->text().contains(fixed(e->result(), "static_gain", 4)));
    EXPECT_TRUE(e->result()["settled"].toBool());
    const qint64 stepRun = e->runId();

    // Verify inverts the sweep just made (the page says so before it starts).
    auto* verify = w.experimentPage("verify");
    w.showPage("verify");
    e = runPage(w, "verify", 60000);
    ASSERT_EQ(e->status(), Status::Completed) << e->failureReason().toStdString();
    EXPECT_TRUE(verify->resultView()->summary()->text().contains(
        fixed(e->result(), "max_error_percent_of_range", 3)));
    EXPECT_EQ(verify->resultView()->table()->rowCount(), 2);

    auto* loop = w.experimentPage("closed-loop");
    type(loop, "duration", "700");
    // An absolute target: after Verify the stack still creeps back from its last level, so
    // "present position + 10 um" can fall beyond the stroke depending on how long that took.
    type(loop, "setpoint", "15000");
    e = runPage(w, "closed-loop", 60000);
    ASSERT_EQ(e->status(), Status::Completed) << e->failureReason().toStdString();
    EXPECT_TRUE(
        loop->resultView()->summary()->text().contains(fixed(e->result(), "prediction_rms_nm", 2)));
    const qint64 loopRun = e->runId();

    // The session table lists the five runs, newest first.
    auto* sessionPage = w.sessionPage();
    w.showPage("session");
    auto* model = sessionPage->model();
    ASSERT_EQ(model->rowCount(), 5);
    EXPECT_EQ(model->run(0)->type, "closed-loop");
    EXPECT_EQ(model->run(4)->type, "init");
    for (int r = 0; r < 5; ++r)
        EXPECT_EQ(model->run(r)->status, piezo::store::RunStatus::Completed);

    // The run's records came to it alone: contiguous at its sample time (a second reader
    // on the connection would have taken half of them).
    auto* store = w.session().store();
    const auto samples = store->samples(loopRun);
    ASSERT_GT(samples.size(), 60000u);
    double worstGap = 0;
    for (std::size_t i = 1; i < samples.size(); ++i)
        worstGap = std::max(worstGap, samples[i].t - samples[i - 1].t);
    EXPECT_LT(worstGap, 0.015) << "records missing from the closed-loop run";

    // Export of the step run: the CSV rows are the stored samples.
    QStringList written;
    QString error;
    const QString csv = dir.filePath("step.csv");
    ASSERT_TRUE(sessionPage->exportRun(stepRun, csv, &written, &error)) << error.toStdString();
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().split('\n');
    const auto stored = store->samples(stepRun);
    int rows = 0;
    for (const auto& l : lines)
        if (!l.isEmpty() && !l.startsWith("t_s") && !l.startsWith('#'))
            ++rows;
    EXPECT_EQ(rows, static_cast<int>(stored.size()));
    // The first row's time is the first stored sample's, to the last digit (the CSV writes
    // the shortest text that reads back to the same double).
    EXPECT_EQ(lines.value(1).split(',').value(0).toDouble(), stored.front().t)
        << lines.value(1).toStdString();
    EXPECT_TRUE(QFile::exists(dir.filePath("step.json")));

    // Selecting a stored run shows it without re-running anything.
    sessionPage->selectRun(stepRun);
    EXPECT_TRUE(sessionPage->resultView()->summary()->text().contains("static gain"));

    // The report: a title page with the run list and one page per section at least.
    int pages = 0;
    const QString pdf = dir.filePath("report.pdf");
    ASSERT_TRUE(piezo::ui::writeSessionReport(*store, pdf, &error, &pages)) << error.toStdString();
    EXPECT_GE(pages, 6);
    QFile pf(pdf);
    ASSERT_TRUE(pf.open(QIODevice::ReadOnly));
    EXPECT_TRUE(pf.read(5) == "%PDF-");
}

TEST(Workspace, RefusedEntriesDisableStartAndSendNothing) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=50"), dir.filePath("refused.sqlite"));
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    int moves = 0;
    QObject::connect(&w.client(), &piezo::device::DeviceClient::sent, &w,
                     [&](const QString& c, bool isWrite) {
                         // The window's own traffic (status queries, heartbeat) goes on; nothing
                         // may move.
                         if (isWrite || c.startsWith("SEQ") || c.startsWith("SOUR"))
                             ++moves;
                     });
    w.showPage("sweep");
    expectRefused(w.experimentPage("sweep"),
                  {{"increment", "-1", "increment must be at least one DAC code"},
                   {"to", "200", "to must be 0..150 V"},
                   {"dwell", "0", "dwell must be more than 0"},
                   {"dwell", "abc", "dwell must be a number"}});
    // Each refusal of a step test starts with its field's key, so the form marks it.
    w.showPage("step");
    expectRefused(
        w.experimentPage("step"),
        {{"sample", "20", "sample must be 0.001..10 s"},
         {"pre-step", "-1", "pre-step must be 0..1000 s"},
         {"band", "1.5", "band (the settling band) must be in (0, 1)"},
         {"window", "0.001", "window (the settling window) must be at least one sample"}});
    // The closed-loop test's 2dof reference path: each part named, with the other given.
    auto* closed = w.experimentPage("closed-loop");
    w.showPage("closed-loop");
    expectRefused(
        closed,
        {{"impulses", "0:0.5,10", "impulses: '10' is not T:A"},
         {"impulses", "0:0.5,10:0.6", "impulses: the shaper's amplitudes must sum to 1"},
         {"setpoint-filter", "1/-10,1", "setpoint-filter: the setpoint filter is not stable"},
         {"feedforward-filter", "1,0,0/1,1",
          "feedforward-filter: The transfer function is improper"}},
        [&] {
            type(closed, "setpoint-filter", "1/10,1");
            type(closed, "feedforward-filter", "0.75/1");
        });
    waitUntil([] { return false; }, 300);
    EXPECT_EQ(moves, 0) << "a refused form sent a command";
    EXPECT_EQ(w.session().store()->runs().size(), 0u);
}

TEST(Workspace, CancelDuringASweepLeavesTheChannelAtZeroVoltsAndKeepsThePartialRun) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=20"), dir.filePath("cancel.sqlite"));
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    auto* sweep = w.experimentPage("sweep");
    w.showPage("sweep");
    type(sweep, "increment", "10");
    type(sweep, "dwell", "5");
    QTest::mouseClick(sweep->startButton(), Qt::LeftButton);
    auto* e = sweep->experiment();
    ASSERT_NE(e, nullptr);
    ASSERT_TRUE(waitUntil([&] { return sweep->progressBar()->value() > 150; }, 20000))
        << "no progress";
    EXPECT_TRUE(sweep->cancelButton()->isEnabled());
    QTest::mouseClick(sweep->cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return e->status() == Status::Cancelled; }, 3000));
    const qint64 run = e->runId();
    // The device: open loop, 0 V on the channel (read back from it; the output slews there).
    std::optional<double> volts;
    bool asked = false;
    ASSERT_TRUE(waitUntil(
        [&] {
            if (volts && *volts == 0.0)
                return true;
            if (!asked) {
                asked = true;
                w.session().controller().outputVoltage(
                    1, [&](std::optional<double> v, const QString&) {
                        volts = v;
                        asked = false;
                    });
            }
            return false;
        },
        3000))
        << (volts ? *volts : -1);
    EXPECT_FALSE(w.session().status(1).closedLoop);
    const auto info = w.session().store()->run(run);
    ASSERT_TRUE(info);
    EXPECT_EQ(info->status, piezo::store::RunStatus::Cancelled);
    EXPECT_GT(w.session().store()->sampleCount(run), 20)
        << "the levels measured before the cancel are kept";
    EXPECT_TRUE(sweep->againButton()->isEnabled());
}

TEST(Workspace, LinkLostDuringAStepTestFailsTheRunKeepsItsDataAndRunAgainCompletes) {
    QTemporaryDir dir;
    auto sim = std::make_unique<piezo::test::PiezosimProcess>(QStringList{"--speed", "100"});
    ASSERT_TRUE(sim->ok()) << sim->errorOutput().toStdString();
    const quint16 port = sim->port();
    MainWindow w(sim->address(), dir.filePath("link.sqlite"));
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    auto* step = w.experimentPage("step");
    w.showPage("step");
    type(step, "to", "60");
    QTest::mouseClick(step->startButton(), Qt::LeftButton);
    auto* e = step->experiment();
    ASSERT_NE(e, nullptr);
    ASSERT_TRUE(waitUntil(
        [&] { return step->progressBar()->value() > 0 || e->status() != Status::Running; }, 10000));
    waitUntil([] { return false; }, 500);  // some records
    sim->kill();
    ASSERT_TRUE(waitUntil([&] { return e->status() == Status::Failed; }, 3000));
    EXPECT_TRUE(waitUntil(
        [&] { return w.session().state() == piezo::device::DeviceClient::State::Reconnecting; },
        2000));
    const auto info = w.session().store()->run(e->runId());
    ASSERT_TRUE(info);
    EXPECT_EQ(info->status, piezo::store::RunStatus::Failed);
    EXPECT_GT(w.session().store()->sampleCount(e->runId()), 10) << "the measured part is kept";
    EXPECT_TRUE(step->againButton()->isEnabled() || !w.session().connected());
    EXPECT_TRUE(w.eventLog()->toPlainText().contains("reconnecting"));

    // The controller comes back on the same port with its clock at 0.
    sim = std::make_unique<piezo::test::PiezosimProcess>(QStringList{"--speed", "100"}, port);
    ASSERT_TRUE(sim->ok()) << sim->errorOutput().toStdString();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    EXPECT_TRUE(waitUntil(
        [&] { return w.eventLog()->toPlainText().contains("the controller restarted"); }, 5000))
        << "a restart must start a new trace, said in the log";
    ASSERT_TRUE(waitUntil([&] { return step->againButton()->isEnabled(); }, 3000));
    QTest::mouseClick(step->againButton(), Qt::LeftButton);
    auto* again = step->experiment();
    ASSERT_NE(again, nullptr);
    ASSERT_TRUE(waitUntil([&] { return again->status() != Status::Running; }, 30000));
    EXPECT_EQ(again->status(), Status::Completed) << again->failureReason().toStdString();
}

#include "selftest.h"

#include "experiment/kinds.h"
#include "ident/table_io.h"
#include "main_window.h"
#include "models/model_table_model.h"
#include "models/runs_model.h"
#include "pages/experiment_page.h"
#include "pages/identification/model_table_pane.h"
#include "pages/identification_page.h"
#include "pages/position_page.h"
#include "pages/session_page.h"
#include "pages/tuning_page.h"
#include "plots/live_view.h"
#include "report.h"
#include "scripted_day.h"
#include "session/app_session.h"
#include "store/session_store.h"
#include "widgets/log_slider.h"
#include "widgets/output_panel.h"

#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace piezodesk {

namespace {

using piezo::ui::MainWindow;

// CPU time of the calling thread (the GUI thread), s.
double threadCpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_THREAD, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Polls `step` every 100 ms until it returns true (done) or the deadline passes.
void poll(QObject* context, int timeoutMs, std::function<bool()> step,
          std::function<void()> timedOut) {
    auto* timer = new QTimer(context);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    QObject::connect(timer, &QTimer::timeout, context, [timer, clock, step, timedOut, timeoutMs] {
        if (step()) {
            timer->deleteLater();
        } else if (clock->elapsed() > timeoutMs) {
            timer->deleteLater();
            timedOut();
        }
    });
    timer->start(100);
}

class SelfTest : public QObject {
public:
    SelfTest(MainWindow& w, QApplication& app, QString pdf)
        : QObject(&w), w_(w), app_(app), pdf_(std::move(pdf)) {
        total_.start();
    }

    void start() {
        begin(QStringLiteral("connect"));
        poll(
            this, 15000,
            [this] {
                if (!(w_.session().connected() && w_.session().hasControl() &&
                      w_.liveView()->pointCount(w_.session().channel()) >= 5))
                    return false;
                ok(QStringLiteral("%1 at %2, control taken")
                       .arg(w_.session().identity(), w_.session().addressText()));
                outputStep();
                return true;
            },
            [this] { fail(QStringLiteral("no connection with live samples within 15 s")); });
    }

private:
    void begin(const QString& stage) {
        stage_ = stage;
        stageClock_.start();
    }
    void ok(const QString& figure) {
        std::printf("piezodesk selftest: %-14s OK %6.1f s  %s\n", qPrintable(stage_),
                    stageClock_.elapsed() / 1000.0, qPrintable(figure));
        std::fflush(stdout);
    }
    void fail(const QString& why) {
        std::fprintf(stderr, "piezodesk selftest: FAIL at %s: %s\n", qPrintable(stage_),
                     qPrintable(why));
        app_.exit(1);
    }

    // The output panel: 30 V through the spin box and Apply; the stack must move.
    void outputStep() {
        begin(QStringLiteral("output"));
        const int ch = w_.session().channel();
        const double before = w_.liveView()->latestPositionNm(ch);
        w_.outputPanel()->voltageSpin()->setValue(30.0);
        QTest::mouseClick(w_.outputPanel()->applyButton(), Qt::LeftButton);
        auto clock = std::make_shared<QElapsedTimer>();
        clock->start();
        poll(
            this, 10000,
            [this, ch, before, clock] {
                const double moved = std::abs(w_.liveView()->latestPositionNm(ch) - before);
                if (clock->elapsed() < 1000 || moved < 100.0)
                    return false;
                ok(QStringLiteral("0 -> 30 V: the displacement moved %1 nm").arg(moved, 0, 'f', 1));
                w_.outputPanel()->voltageSpin()->setValue(0.0);
                QTest::mouseClick(w_.outputPanel()->applyButton(), Qt::LeftButton);
                day();
                return true;
            },
            [this] {
                fail(QStringLiteral("the displacement did not move 100 nm after 0 -> 30 V"));
            });
    }

    // The paper's procedures, TABLE I, tuning, apply and the closed-loop step: the scripted
    // day's stages through the pages' own fields and buttons.
    void day() {
        std::vector<Stage> stages;
        for (const Stage& s : quickDay())
            if (!piezo::experiment::isKind(s.page, piezo::experiment::Kind::Verify) &&
                !piezo::experiment::isKind(s.page, piezo::experiment::Kind::ClosedLoop))
                stages.push_back(s);
        auto* script = new ScriptedDay(w_, stages, this);
        script_ = script;
        begin(stages.front().page);
        connect(script, &ScriptedDay::done, this, [this](bool good, const QString& why) {
            if (!good)
                return fail(why);
            exportFiles();
        });
        script->start([this, stages](const Stage& s, bool good, const QString&) {
            if (good)
                ok(figure(s));
            const auto it = std::find_if(stages.begin(), stages.end(),
                                         [&s](const Stage& x) { return x.page == s.page; });
            if (it != stages.end() && it + 1 != stages.end())
                begin((it + 1)->page);
        });
    }

    QString figure(const Stage& s) {
        auto* store = w_.session().store();
        if (s.kind == Stage::Kind::Identification) {
            auto* page = w_.identificationPage();
            const auto& t = page->modelTable()->model()->table();
            if (t.recommended < 0)
                return QStringLiteral("no recommendation");
            stallMs_ = page->lastStallMs();
            const auto& m = t.models[static_cast<std::size_t>(t.recommended)];
            return QStringLiteral(
                       "%1 structures on %2 samples, recommended %3 (fit %4 %, R² %5 %): %6")
                .arg(t.models.size())
                .arg(t.samples)
                .arg(QString::fromStdString(m.structure.label()))
                .arg(piezo::ident::percentQText(m.figures.fitPercent),
                     piezo::ident::percentQText(m.figures.r2Percent))
                .arg(QString::fromStdString(m.model.toString()));
        }
        if (s.kind == Stage::Kind::Tuning) {
            auto* page = w_.tuningPage();
            const auto g = page->gains();
            const auto trials =
                store ? store->pidTrials() : std::vector<piezo::store::PidTrialRecord>{};
            QString measured = QStringLiteral("?");
            for (const auto& t : trials)
                if (t.runId) {
                    closedLoopRun_ = *t.runId;
                    measured = QString::number(
                        t.measured[QLatin1String("settling_time_s")].toDouble(), 'f', 1);
                }
            return QStringLiteral(
                       "itae: Kp %1 Ki %2 Kd %3 N %4 applied; closed-loop step settled "
                       "in %5 s measured, %6 s predicted")
                .arg(g.kp, 0, 'g', 4)
                .arg(g.ki, 0, 'g', 4)
                .arg(g.kd, 0, 'g', 4)
                .arg(g.n, 0, 'g', 4)
                .arg(measured)
                .arg(page->prediction().metrics.settlingTime, 0, 'f', 1);
        }
        if (s.kind == Stage::Kind::Position) {
            // What the page's refresh of its 12 axes and top view costs at the status rate.
            auto* page = w_.positionPage();
            const double perRefreshMs = page->refreshMs() / std::max(1, page->refreshCount());
            return QStringLiteral(
                       "%1; the page's refresh: %2 ms (%3 refreshes), %4 % of a core "
                       "at 4 Hz")
                .arg(script_ ? script_->positionFigures().join(QStringLiteral("; ")) : QString())
                .arg(perRefreshMs, 0, 'f', 2)
                .arg(page->refreshCount())
                .arg(perRefreshMs * 4.0 / 10.0, 0, 'f', 2);
        }
        auto* page = w_.experimentPage(s.page);
        if (!page || !page->experiment() || !store)
            return {};
        const auto run = store->run(page->experiment()->runId());
        return run ? QStringLiteral("run %1: %2")
                         .arg(run->id)
                         .arg(piezo::ui::RunsModel::keyResult(*run))
                   : QString();
    }

    // The closed-loop run as CSV + JSON, the session as a PDF report.
    void exportFiles() {
        begin(QStringLiteral("export"));
        if (closedLoopRun_ < 0)
            return fail(QStringLiteral("no closed-loop run to export"));
        if (pdf_.isEmpty()) {
            dir_ = std::make_unique<QTemporaryDir>(
                QDir::temp().filePath(QStringLiteral("piezodesk-selftest-XXXXXX")));
            dir_->setAutoRemove(false);
            pdf_ = dir_->filePath(QStringLiteral("session-report.pdf"));
        }
        const QString csv = QFileInfo(pdf_).absoluteDir().filePath(
            QStringLiteral("closed-loop-run-%1.csv").arg(closedLoopRun_));
        QStringList written;
        QString error;
        if (!w_.sessionPage()->exportRun(closedLoopRun_, csv, &written, &error))
            return fail(error);
        int pages = 0;
        if (!piezo::ui::writeSessionReport(*w_.session().store(), pdf_, &error, &pages))
            return fail(error);
        written << pdf_;
        ok(QStringLiteral("%1 (report: %2 pages)")
               .arg(written.join(QStringLiteral(", ")))
               .arg(pages));
        sliderLatency();
    }

    // Slider -> repainted prediction, with the tuning page on show.
    void sliderLatency() {
        begin(QStringLiteral("slider"));
        w_.showPage(QStringLiteral("tuning"));
        auto* page = w_.tuningPage();
        auto* slider = page->gainSlider(piezo::ui::TuningPage::Kp);
        const auto gains = page->gains();
        const std::size_t before = page->repaintLatenciesMs().size();
        auto moves = std::make_shared<int>(0);
        poll(
            this, 20000,
            [this, page, slider, gains, before, moves] {
                const auto& l = page->repaintLatenciesMs();
                if (static_cast<int>(l.size() - before) < *moves && *moves < 25)
                    return false;  // the last move not repainted yet
                if (*moves < 20) {
                    QTest::keyClick(slider, *moves % 2 ? Qt::Key_PageDown : Qt::Key_PageUp);
                    ++*moves;
                    return false;
                }
                std::vector<double> v(l.begin() + static_cast<long>(before), l.end());
                std::sort(v.begin(), v.end());
                page->setGains(gains);  // what was applied, back in the fields
                if (v.empty()) {
                    fail(QStringLiteral("no repaint followed a slider move"));
                    return true;
                }
                ok(QStringLiteral("%1 moves: median %2 ms, p95 %3 ms; the longest event-loop "
                                  "stall while identifying was %4 ms")
                       .arg(v.size())
                       .arg(v[v.size() / 2], 0, 'f', 1)
                       .arg(v[std::min(v.size() - 1, v.size() * 95 / 100)], 0, 'f', 1)
                       .arg(stallMs_, 0, 'f', 1));
                liveLoad();
                return true;
            },
            [this] { fail(QStringLiteral("the slider moves were not repainted within 20 s")); });
    }

    // The live view's load target: 3 channels at 1 kHz, a 10-minute history, the embedded
    // controller at 10x real time (a fresh one: the day's ran at high speed).
    void liveLoad() {
        begin(QStringLiteral("live view"));
        auto& s = w_.session();
        if (s.client().address().kind == piezo::link::DeviceAddress::Kind::Sim &&
            s.client().address().simSpeed != 10.0)
            s.connectTo(QStringLiteral("sim?speed=10"));
        w_.showPage(QStringLiteral("live"));
        auto phase = std::make_shared<int>(0);
        auto cpu0 = std::make_shared<double>(0);
        auto wall = std::make_shared<QElapsedTimer>();
        poll(
            this, 40000,
            [this, phase, cpu0, wall] {
                auto& s = w_.session();
                auto* live = w_.liveView();
                const int ch = s.channel();
                if (*phase == 0) {
                    if (!(s.connected() && s.hasControl()))
                        return false;
                    s.setLiveChannels({ch, ch == 12 ? 11 : ch + 1, ch >= 11 ? 10 : ch + 2});
                    s.setLiveRateHz(1000);
                    live->setHistorySeconds(600);
                    *phase = 1;
                    wall->start();
                    return false;
                }
                if (*phase == 1) {
                    double points = 0;
                    for (int c : s.liveChannels())
                        points += static_cast<double>(live->pointCount(c));
                    // Fill most of the history (at most 8 s: bounded for CI), then measure.
                    if (points < 0.9 * 3 * 600 * 1000 && wall->elapsed() < 8000)
                        return false;
                    live->resetFigures();
                    *cpu0 = threadCpuSeconds();
                    wall->start();
                    *phase = 2;
                    return false;
                }
                if (wall->elapsed() < 5000)
                    return false;
                const double wallS = wall->elapsed() / 1000.0;
                const double cpu = (threadCpuSeconds() - *cpu0) / wallS;
                const auto f = live->figures();
                const double speed = std::max(1.0, s.client().address().simSpeed);
                const double recordsPerS =
                    speed * s.liveRateHz() * static_cast<double>(s.liveChannels().size());
                ok(QStringLiteral("%1 channels at %2 Hz, %3 s history, %4 points: %5 repaints/s, "
                                  "paint %6 ms (max %7), display latency %8 ms (p95 %9), GUI "
                                  "thread %10 % of a core taking in %11 records/s (%12x real time)")
                       .arg(s.liveChannels().size())
                       .arg(s.liveRateHz(), 0, 'f', 0)
                       .arg(live->historySeconds(), 0, 'f', 0)
                       .arg(f.points)
                       .arg(static_cast<double>(f.repaints) / wallS, 0, 'f', 1)
                       .arg(f.meanPaintMs, 0, 'f', 2)
                       .arg(f.maxPaintMs, 0, 'f', 2)
                       .arg(f.latencyMeanMs / speed, 0, 'f', 1)
                       .arg(f.latencyP95Ms / speed, 0, 'f', 1)
                       .arg(100.0 * cpu, 0, 'f', 1)
                       .arg(recordsPerS, 0, 'f', 0)
                       .arg(speed, 0, 'f', 0));
                std::printf("piezodesk selftest: the whole day passed in %.1f s\n",
                            total_.elapsed() / 1000.0);
                app_.exit(0);
                return true;
            },
            [this] { fail(QStringLiteral("the live load did not run within 40 s")); });
    }

    MainWindow& w_;
    QApplication& app_;
    QString pdf_;
    std::unique_ptr<QTemporaryDir> dir_;
    QString stage_;
    QElapsedTimer stageClock_, total_;
    qint64 closedLoopRun_ = -1;
    double stallMs_ = 0;
    ScriptedDay* script_ = nullptr;
};

}  // namespace

int runSelfTest(MainWindow& w, QApplication& app, const QString& pdfPath) {
    auto* test = new SelfTest(w, app, pdfPath);
    test->start();
    return app.exec();
}

}  // namespace piezodesk

// piezodesk: the operator GUI. With no arguments it connects to the embedded virtual
// PC/104, so it works out of the box without hardware.
#include "i18n.h"
#include "main_window.h"
#include "pages/experiment_page.h"
#include "pages/session_page.h"
#include "plots/live_view.h"
#include "report.h"
#include "scripted_day.h"
#include "session/online_model.h"
#include "settings.h"
#include "store/session_store.h"
#include "widgets/online_model_panel.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QIcon>
#include <QListWidget>
#include <QPushButton>
#include <QTableView>
#include <QTimer>

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace {

constexpr const char* kDefaultAddress = "sim?speed=10";

// --headless (and --report, which needs no window) must take effect before QApplication
// exists: it selects the offscreen platform (unless the caller chose one) by rewriting argv.
std::vector<char*> injectHeadless(int argc, char** argv, bool& headless) {
    std::vector<char*> args(argv, argv + argc);
    headless = false;
    bool hasPlatform = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--headless") == 0 || std::strcmp(argv[i], "--report") == 0)
            headless = true;
        if (std::strcmp(argv[i], "-platform") == 0 || std::strncmp(argv[i], "-platform=", 10) == 0)
            hasPlatform = true;
    }
    static char platformFlag[] = "-platform";
    static char offscreen[] = "offscreen";
    if (headless && !hasPlatform && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        args.insert(args.begin() + 1, offscreen);
        args.insert(args.begin() + 1, platformFlag);
    }
    args.push_back(nullptr);
    return args;
}

// CPU time of the calling thread (the GUI thread), s.
double threadCpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_THREAD, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Drives the real widgets: sets a voltage through the spin box and Apply, then checks
// that the live view received samples and that the displacement moved well beyond noise.
// Then measures the live view with three channels at 1 kHz and a 10-minute history.
int runSelfTest(piezo::ui::MainWindow& w, QApplication& app) {
    struct State {
        int phase = 0;
        double before = 0;
        int ticks = 0;
        double cpu0 = 0;
        qint64 wall0 = 0;
    };
    auto st = std::make_shared<State>();
    auto fail = [&app](const QString& why) {
        std::fprintf(stderr, "piezodesk selftest: FAIL: %s\n", qPrintable(why));
        app.exit(1);
    };
    auto* timer = new QTimer(&w);
    auto* clock = new QElapsedTimer;
    clock->start();
    QObject::connect(timer, &QTimer::timeout, &w, [&w, &app, st, fail, timer, clock] {
        ++st->ticks;
        auto* live = w.liveView();
        const int ch = w.session().channel();
        if (st->phase == 0) {
            if (w.session().connected() && w.session().hasControl() && live->pointCount(ch) >= 5) {
                st->before = live->latestPositionNm(ch);
                w.voltageSpin()->setValue(30.0);
                w.applyButton()->click();
                st->phase = 1;
                st->ticks = 0;
            } else if (st->ticks > 100) {
                timer->stop();
                fail(QStringLiteral("no live samples from %1 within 10 s")
                         .arg(w.session().addressText()));
            }
            return;
        }
        if (st->phase == 1) {
            if (st->ticks < 20)
                return;  // 2 s of wall time after the step
            const double moved = std::abs(live->latestPositionNm(ch) - st->before);
            if (!(moved >= 100.0)) {
                timer->stop();
                fail(QStringLiteral(
                         "displacement moved %1 nm after a 0 -> 30 V step (expected > 100 nm)")
                         .arg(moved, 0, 'f', 1));
                return;
            }
            std::printf(
                "piezodesk selftest: OK: %zu samples plotted, displacement moved %.1f nm after 0 "
                "-> 30 V\n",
                live->pointCount(ch), moved);
            const auto f = live->figures();
            const double speed = w.session().client().address().simSpeed;
            if (f.repaints > 0 && speed > 0 && f.latencyMeanMs > 0)
                std::printf(
                    "piezodesk selftest: display latency (sample taken -> drawn, wall clock) over "
                    "%zu "
                    "repaints: mean %.1f ms, p95 %.1f ms\n",
                    f.repaints, f.latencyMeanMs / speed, f.latencyP95Ms / speed);
            // The live view's load target: 3 channels at 1 kHz, a 10-minute history.
            w.session().setLiveChannels({ch, ch == 12 ? 11 : ch + 1, ch >= 11 ? 10 : ch + 2});
            w.session().setLiveRateHz(1000);
            live->setHistorySeconds(600);
            w.showPage(QStringLiteral("live"));
            st->phase = 2;
            st->ticks = 0;
            return;
        }
        if (st->phase == 2) {
            // Fill the history (at the embedded controller's speed), then measure 5 s.
            double points = 0;
            for (int c : w.session().liveChannels())
                points += static_cast<double>(live->pointCount(c));
            const double target = 0.9 * 3 * 600 * 1000;
            if (points < target && st->ticks < 80)
                return;  // at most 8 s: enough history to measure drawing, bounded for CI
            live->resetFigures();
            st->cpu0 = threadCpuSeconds();
            st->wall0 = clock->elapsed();
            st->phase = 3;
            st->ticks = 0;
            return;
        }
        if (st->ticks < 50)
            return;
        timer->stop();
        const double wallS = static_cast<double>(clock->elapsed() - st->wall0) / 1000.0;
        const double cpu = (threadCpuSeconds() - st->cpu0) / wallS;
        const auto f = live->figures();
        const double speed = std::max(1.0, w.session().client().address().simSpeed);
        const double recordsPerS = speed * w.session().liveRateHz() *
                                   static_cast<double>(w.session().liveChannels().size());
        std::printf(
            "piezodesk selftest: live view, %d channels at %.0f Hz, %.0f s history, %zu points "
            "held: "
            "%.1f repaints/s, paint mean %.2f ms (max %.2f ms), GUI thread %.1f%% of one core "
            "while "
            "taking in %.0f records/s (%.0fx the real-time load; the embedded controller runs on "
            "its "
            "own thread)\n",
            static_cast<int>(w.session().liveChannels().size()), w.session().liveRateHz(),
            live->historySeconds(), f.points, static_cast<double>(f.repaints) / wallS,
            f.meanPaintMs, f.maxPaintMs, 100.0 * cpu, recordsPerS, speed);
        app.exit(0);
    });
    timer->start(100);
    return app.exec();
}

// --screenshot DIR: the scripted day, one PNG per page showing its run, then the live
// view, the channel overview and the session page.
int runScreenshots(piezo::ui::MainWindow& w, QApplication& app, const QString& dir) {
    QDir().mkpath(dir);
    auto save = [&w, dir](const QString& name) {
        const QString file = QDir(dir).filePath(QStringLiteral("piezodesk-%1.png").arg(name));
        const bool ok = w.grab().save(file);
        std::fprintf(ok ? stdout : stderr,
                     ok ? "piezodesk: saved %s\n" : "piezodesk: cannot write %s\n",
                     qPrintable(file));
        return ok;
    };
    auto* day = new piezodesk::ScriptedDay(w, piezodesk::quickDay(), &w);
    QObject::connect(
        day, &piezodesk::ScriptedDay::done, &app, [&w, &app, save](bool ok, const QString& why) {
            if (!ok) {
                std::fprintf(stderr, "piezodesk: screenshot run failed: %s\n", qPrintable(why));
                app.exit(1);
                return;
            }
            w.showPage(QStringLiteral("session"));
            w.sessionPage()->table()->selectRow(0);
            QTimer::singleShot(300, &w, [&w, &app, save] {
                const bool saved = save(QStringLiteral("session"));
                // The online model under the live view: a 600 s window (a few of eq. (1)'s
                // time constants) every 60 s while a staircase excites the stack.
                w.showPage(QStringLiteral("live"));
                w.liveView()->setHistorySeconds(1200);
                w.onlineToggle()->click();
                auto* panel = w.onlinePanel();
                panel->windowSpin()->setValue(600);
                panel->periodSpin()->setValue(60);
                panel->startButton()->click();
                panel->exciteButton()->click();
                auto* poll = new QTimer(&w);
                auto* clock = new QElapsedTimer;
                clock->start();
                poll->start(200);
                QObject::connect(
                    poll, &QTimer::timeout, &w, [&w, &app, save, saved, panel, poll, clock] {
                        if (panel->model().history().size() < 6 && clock->elapsed() < 30000)
                            return;
                        poll->stop();
                        delete clock;
                        bool all = save(QStringLiteral("online")) && saved;
                        panel->stop();
                        w.onlineToggle()->click();
                        QTimer::singleShot(300, &w, [&app, save, all]() mutable {
                            all = save(QStringLiteral("live")) && all;
                            app.exit(all ? 0 : 1);
                        });
                    });
            });
        });
    day->start([save](const piezodesk::Stage& s, bool, const QString&) { save(s.page); });
    return app.exec();
}

// The offscreen platform warns about window hints it cannot honour; in headless runs
// that is expected and would bury real messages.
void headlessMessageFilter(QtMsgType type, const QMessageLogContext& ctx, const QString& msg) {
    if (msg.contains(QLatin1String("does not support propagateSizeHints")))
        return;
    std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, ctx, msg)));
}

}  // namespace

int main(int argc, char* argv[]) {
    bool headless = false;
    std::vector<char*> args = injectHeadless(argc, argv, headless);
    if (headless)
        qInstallMessageHandler(headlessMessageFilter);
    int qtArgc = static_cast<int>(args.size()) - 1;
    QApplication app(qtArgc, args.data());
    QApplication::setApplicationName(QStringLiteral("PiezoDesk"));
    QApplication::setOrganizationName(QStringLiteral("PiezoDesk"));
    QApplication::setApplicationVersion(QStringLiteral(PIEZODESK_VERSION));

    QCommandLineParser cli;
    cli.setApplicationDescription(
        QStringLiteral("Operator application for nanoscale piezo actuators."));
    cli.addHelpOption();
    cli.addVersionOption();
    const QCommandLineOption deviceOpt(
        QStringLiteral("device"),
        QStringLiteral("Controller address: sim[?...], tcp://HOST[:PORT], serial:PORT[?baud=N]."),
        QStringLiteral("ADDR"));
    const QCommandLineOption headlessOpt(QStringLiteral("headless"),
                                         QStringLiteral("Run on the offscreen platform."));
    const QCommandLineOption selftestOpt(
        QStringLiteral("selftest"),
        QStringLiteral("Connect, set a voltage, check the displacement moved, measure the live "
                       "view; exit 0 on success."));
    const QCommandLineOption voltOpt(QStringLiteral("set-voltage"),
                                     QStringLiteral("Apply this voltage once connected."),
                                     QStringLiteral("V"));
    const QCommandLineOption shotOpt(
        QStringLiteral("screenshot"),
        QStringLiteral("FILE.png: save the window after --after seconds and exit. DIR: run the "
                       "paper's procedures "
                       "through the window and save one PNG per page."),
        QStringLiteral("FILE|DIR"));
    const QCommandLineOption langOpt(
        QStringLiteral("lang"),
        QStringLiteral("Interface language, e.g. de or en (default: the system's)."),
        QStringLiteral("LANG"));
    const QCommandLineOption afterOpt(
        QStringLiteral("after"), QStringLiteral("Seconds before --screenshot FILE (default 8)."),
        QStringLiteral("S"), QStringLiteral("8"));
    const QCommandLineOption settingsOpt(
        QStringLiteral("settings"),
        QStringLiteral("Read and write settings in this INI file instead of the user's."),
        QStringLiteral("FILE"));
    const QCommandLineOption sessionOpt(QStringLiteral("session"),
                                        QStringLiteral("Open this session file."),
                                        QStringLiteral("FILE"));
    const QCommandLineOption reportOpt(
        QStringLiteral("report"),
        QStringLiteral("Write the PDF report of this session file (with --out) and exit."),
        QStringLiteral("SESSION"));
    const QCommandLineOption outOpt(QStringLiteral("out"),
                                    QStringLiteral("Where --report writes the PDF."),
                                    QStringLiteral("FILE"));
    cli.addOptions({deviceOpt, headlessOpt, selftestOpt, voltOpt, shotOpt, afterOpt, langOpt,
                    settingsOpt, sessionOpt, reportOpt, outOpt});
    cli.process(app);
    if (cli.isSet(settingsOpt))
        piezo::ui::Settings::useFile(cli.value(settingsOpt));
    // The language: --lang (remembered), else the one remembered, else the system's.
    auto& settings = piezo::ui::Settings::instance();
    if (cli.isSet(langOpt))
        settings.setValue(piezo::ui::Settings::kLanguage, cli.value(langOpt));
    const QString lang = settings.value(piezo::ui::Settings::kLanguage).toString();
    piezo::ui::installTranslation(app, lang.isEmpty() ? QLocale::system() : QLocale(lang));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/piezodesk.svg")));

    if (cli.isSet(reportOpt)) {
        if (!cli.isSet(outOpt)) {
            std::fprintf(stderr, "piezodesk: --report needs --out FILE.pdf\n");
            return 2;
        }
        piezo::store::SessionStore store;
        if (!QFileInfo::exists(cli.value(reportOpt)) || !store.open(cli.value(reportOpt))) {
            std::fprintf(stderr, "piezodesk: --report: cannot open %s: %s\n",
                         qPrintable(cli.value(reportOpt)),
                         qPrintable(store.lastError().isEmpty() ? QStringLiteral("no such file")
                                                                : store.lastError()));
            return 2;
        }
        QString error;
        int pages = 0;
        if (!piezo::ui::writeSessionReport(store, cli.value(outOpt), &error, &pages)) {
            std::fprintf(stderr, "piezodesk: %s\n", qPrintable(error));
            return 1;
        }
        std::printf("piezodesk: report written to %s (%d pages)\n", qPrintable(cli.value(outOpt)),
                    pages);
        return 0;
    }

    const QString shot = cli.value(shotOpt);
    const bool shotDir =
        cli.isSet(shotOpt) && !shot.endsWith(QLatin1String(".png"), Qt::CaseInsensitive);
    // The scripted run needs a fast embedded controller and a session of its own.
    QString address = cli.isSet(deviceOpt)     ? cli.value(deviceOpt)
                      : shotDir                ? QStringLiteral("sim?speed=500")
                      : cli.isSet(selftestOpt) ? QString::fromLatin1(kDefaultAddress)
                                               : piezo::ui::Settings::instance().lastAddress();
    if (address.isEmpty())
        address = QString::fromLatin1(kDefaultAddress);
    QString sessionPath = cli.value(sessionOpt);
    if (sessionPath.isEmpty() && (shotDir || cli.isSet(selftestOpt)))
        sessionPath = QDir::temp().filePath(
            QStringLiteral("piezodesk-%1-%2.sqlite")
                .arg(shotDir ? QStringLiteral("screenshots") : QStringLiteral("selftest"))
                .arg(QCoreApplication::applicationPid()));

    piezo::ui::MainWindow window(address, sessionPath);
    if (shotDir)
        window.resize(1280, 800);
    window.show();
    window.connectToDevice();

    if (cli.isSet(selftestOpt))
        return runSelfTest(window, app);
    if (shotDir)
        return runScreenshots(window, app, shot);

    if (cli.isSet(voltOpt)) {
        bool ok = false;
        const double v = cli.value(voltOpt).toDouble(&ok);
        if (!ok || v < 0 || v > 150) {
            std::fprintf(stderr, "piezodesk: --set-voltage must be 0..150 V\n");
            return 2;
        }
        QObject::connect(&window.session(), &piezo::session::AppSession::controlChanged, &window,
                         [&window, v](bool has) {
                             if (!has)
                                 return;
                             QTimer::singleShot(1500, &window, [&window, v] {
                                 window.voltageSpin()->setValue(v);
                                 window.applyButton()->click();
                             });
                         });
    }
    if (cli.isSet(shotOpt)) {
        const int ms = static_cast<int>(1000 * cli.value(afterOpt).toDouble());
        QTimer::singleShot(ms, &window, [&window, &app, shot] {
            const bool ok = window.grab().save(shot);
            std::fprintf(ok ? stdout : stderr,
                         ok ? "piezodesk: saved %s\n" : "piezodesk: cannot write %s\n",
                         qPrintable(shot));
            app.exit(ok ? 0 : 1);
        });
    }
    return app.exec();
}

// piezodesk: the operator GUI. With no arguments it connects to the embedded virtual
// PC/104, so it works out of the box without hardware.
#include "i18n.h"
#include "main_window.h"
#include "pages/experiment_page.h"
#include "pages/position_page.h"
#include "pages/session_page.h"
#include "plots/live_view.h"
#include "report.h"
#include "scripted_day.h"
#include "selftest.h"
#include "session/online_model.h"
#include "session/positioner.h"
#include "settings.h"
#include "store/session_store.h"
#include "widgets/online_model_panel.h"
#include "widgets/output_panel.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QIcon>
#include <QListWidget>
#include <QPushButton>
#include <QTableView>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace {

constexpr const char* kDefaultAddress = "sim?speed=10";

// --headless (and --report, which needs no window, and --help / --version, which only
// print) must take effect before QApplication exists: it selects the offscreen platform
// (unless the caller chose one) by rewriting argv, so that they work without a display.
std::vector<char*> injectHeadless(int argc, char** argv, bool& headless) {
    std::vector<char*> args(argv, argv + argc);
    headless = false;
    bool hasPlatform = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--headless") == 0 || std::strcmp(argv[i], "--report") == 0 ||
            std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0 ||
            std::strcmp(argv[i], "--help-all") == 0 || std::strcmp(argv[i], "--version") == 0 ||
            std::strcmp(argv[i], "-v") == 0)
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
        day, &piezodesk::ScriptedDay::done, &app,
        [&w, &app, save, dir](bool ok, const QString& why) {
            if (!ok) {
                std::fprintf(stderr, "piezodesk: screenshot run failed: %s\n", qPrintable(why));
                app.exit(1);
                return;
            }
            w.showPage(QStringLiteral("session"));
            w.sessionPage()->table()->selectRow(0);
            QTimer::singleShot(300, &w, [&w, &app, save, dir] {
                bool saved = save(QStringLiteral("session"));
                // The channel overview on its own, tall enough for all twelve channels.
                if (auto* channels = w.findChild<QDockWidget*>(QStringLiteral("channelsDock"))) {
                    channels->setFloating(true);
                    channels->resize(300, 360);
                    QCoreApplication::processEvents();
                    const QString file =
                        QDir(dir).filePath(QStringLiteral("piezodesk-channels.png"));
                    saved = channels->grab().save(file) && saved;
                    std::printf("piezodesk: saved %s\n", qPrintable(file));
                    channels->setFloating(false);
                }
                // The online model under the live view: a 600 s window (a few of eq. (1)'s
                // time constants) every 60 s while a staircase excites the stack. The
                // position stage left the loops closed; the staircase drives voltages, so
                // the loops are opened first (each stack held at its last output).
                auto& positioner = w.positionPage()->positioner();
                for (int ch = 1; ch <= piezo::session::AppSession::kChannels; ++ch)
                    positioner.setLoopMode(ch, piezo::session::LoopMode::Open);
                w.showPage(QStringLiteral("live"));
                w.liveView()->setHistorySeconds(1200);
                w.onlineToggle()->click();
                auto* panel = w.onlinePanel();
                panel->windowSpin()->setValue(600);
                panel->periodSpin()->setValue(60);
                auto* poll = new QTimer(&w);
                auto* clock = new QElapsedTimer;
                clock->start();
                poll->start(200);
                auto excited = std::make_shared<bool>(false);
                QObject::connect(
                    poll, &QTimer::timeout, &w,
                    [&w, &app, save, saved, panel, poll, clock, excited] {
                        if (!*excited) {
                            const auto& s = w.session().status(w.session().channel());
                            if (s.closedLoop && clock->elapsed() < 10000)
                                return;
                            panel->startButton()->click();
                            panel->exciteButton()->click();
                            if (!panel->model().exciting()) {
                                poll->stop();
                                std::fprintf(stderr,
                                             "piezodesk: the online model's excitation did "
                                             "not start\n");
                                app.exit(1);
                                return;
                            }
                            *excited = true;
                            clock->start();
                        }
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
    // QGuiApplication takes -session/--session (X11 session management) for itself; a
    // session file given that way would be dropped without a word.
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--session") == 0) {
            std::fprintf(stderr,
                         "piezodesk: --session is Qt's X11 session-management option; open a "
                         "session file with --open FILE\n");
            return 2;
        }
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
        QStringLiteral("The operator's whole day through the widgets (connect, output, "
                       "initialize, sweep, step test, identify, tune, apply, closed-loop step, "
                       "export), one line per stage, then the GUI's figures; exit 0 on success "
                       "(--report FILE.pdf: where the day's report goes)."));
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
        QStringLiteral(
            "Interface language: de, zh_CN or en (default: the setting, else the system's)."),
        QStringLiteral("LANG"));
    const QCommandLineOption afterOpt(
        QStringLiteral("after"), QStringLiteral("Seconds before --screenshot FILE (default 8)."),
        QStringLiteral("S"), QStringLiteral("8"));
    const QCommandLineOption settingsOpt(
        QStringLiteral("settings"),
        QStringLiteral("Read and write settings in this INI file instead of the user's."),
        QStringLiteral("FILE"));
    // Not --session: QGuiApplication takes -session/--session (X11 session management)
    // out of the arguments before this parser sees them, so that option never arrived.
    const QCommandLineOption sessionOpt(
        QStringLiteral("open"),
        QStringLiteral("Open this session file (made when it does not exist)."),
        QStringLiteral("FILE"));
    const QCommandLineOption reportOpt(
        QStringLiteral("report"),
        QStringLiteral("Write the PDF report of this session file (with --out) and exit; with "
                       "--selftest, the PDF the self-test writes."),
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
    piezo::ui::useNumberLocale();
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/piezodesk.svg")));

    if (cli.isSet(reportOpt) && !cli.isSet(selftestOpt)) {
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
                      : cli.isSet(selftestOpt) ? QString::fromLatin1(piezodesk::kSelfTestAddress)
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

    if (cli.isSet(selftestOpt)) {
        window.resize(1280, 800);
        return piezodesk::runSelfTest(window, app, cli.value(reportOpt));
    }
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
                                 window.outputPanel()->voltageSpin()->setValue(v);
                                 window.outputPanel()->applyButton()->click();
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

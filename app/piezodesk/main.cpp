// piezodesk: the operator GUI. With no arguments it connects to the embedded virtual
// PC/104, so it works out of the box without hardware.
#include "i18n.h"
#include "link/sim_link.h"
#include "live_plot.h"
#include "main_window.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDoubleSpinBox>
#include <QIcon>
#include <QPushButton>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace {

constexpr const char* kDefaultAddress = "sim?speed=10";

// --headless must take effect before QApplication exists: it selects the offscreen
// platform (unless the caller chose one) by rewriting argv.
std::vector<char*> injectHeadless(int argc, char** argv, bool& headless) {
    std::vector<char*> args(argv, argv + argc);
    headless = false;
    bool hasPlatform = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--headless") == 0) headless = true;
        if (std::strcmp(argv[i], "-platform") == 0 || std::strncmp(argv[i], "-platform=", 10) == 0) hasPlatform = true;
    }
    static char platformFlag[] = "-platform";
    static char offscreen[] = "offscreen";
    if (headless && !hasPlatform) {
        args.insert(args.begin() + 1, offscreen);
        args.insert(args.begin() + 1, platformFlag);
    }
    args.push_back(nullptr);
    return args;
}

// Drives the real widgets: sets a voltage through the spin box and Apply, then checks
// that the plot received samples and that the displacement moved well beyond noise.
int runSelfTest(piezo::ui::MainWindow& w, QApplication& app) {
    struct State {
        int phase = 0;
        double before = 0;
        int ticks = 0;
    };
    auto st = std::make_shared<State>();
    auto fail = [&app](const QString& why) {
        std::fprintf(stderr, "piezodesk selftest: FAIL: %s\n", qPrintable(why));
        app.exit(1);
    };
    auto* timer = new QTimer(&w);
    QObject::connect(timer, &QTimer::timeout, &w, [&w, &app, st, fail, timer] {
        ++st->ticks;
        const auto& samples = w.plot()->samples();
        if (st->phase == 0) {
            if (w.client().state() == piezo::device::DeviceClient::State::Connected && samples.size() >= 5) {
                // With the embedded controller "now" on the device clock is known, so the
                // plot can measure how old the newest sample is when it is drawn.
                if (auto* sim = dynamic_cast<piezo::link::SimLink*>(w.client().link()); sim && sim->firmware()) {
                    auto* fw = sim->firmware();
                    w.plot()->setDeviceClock([fw] { return static_cast<double>(fw->ticks()) / fw->servoRateHz(); });
                }
                st->before = samples.back().positionNm;
                w.voltageSpin()->setValue(30.0);
                w.applyButton()->click();
                st->phase = 1;
                st->ticks = 0;
            } else if (st->ticks > 100) {
                timer->stop();
                fail(QStringLiteral("no live samples from %1 within 10 s").arg(w.client().addressText()));
            }
            return;
        }
        if (st->ticks < 20) return;  // 2 s of wall time after the step
        timer->stop();
        const double after = samples.empty() ? st->before : samples.back().positionNm;
        const double moved = std::abs(after - st->before);
        if (moved < 100.0) {
            fail(QStringLiteral("displacement moved %1 nm after a 0 -> 30 V step (expected > 100 nm)").arg(moved, 0, 'f', 1));
            return;
        }
        std::printf("piezodesk selftest: OK: %zu samples plotted, displacement moved %.1f nm after 0 -> 30 V\n",
                    samples.size(), moved);
        const auto lat = w.plot()->latency();
        const double speed = w.client().address().simSpeed;
        if (lat.repaints > 0 && speed > 0)
            std::printf("piezodesk selftest: display latency (sample taken -> drawn, wall clock) over %zu repaints: "
                        "mean %.1f ms, p95 %.1f ms, max %.1f ms\n",
                        lat.repaints, lat.meanMs / speed, lat.p95Ms / speed, lat.maxMs / speed);
        app.exit(0);
    });
    timer->start(100);
    return app.exec();
}


// The offscreen platform warns about window hints it cannot honour; in headless runs
// that is expected and would bury real messages.
void headlessMessageFilter(QtMsgType type, const QMessageLogContext& ctx, const QString& msg) {
    if (msg.contains(QLatin1String("does not support propagateSizeHints"))) return;
    std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, ctx, msg)));
}

}  // namespace

int main(int argc, char* argv[]) {
    bool headless = false;
    std::vector<char*> args = injectHeadless(argc, argv, headless);
    if (headless) qInstallMessageHandler(headlessMessageFilter);
    int qtArgc = static_cast<int>(args.size()) - 1;
    QApplication app(qtArgc, args.data());
    QApplication::setApplicationName(QStringLiteral("PiezoDesk"));
    QApplication::setOrganizationName(QStringLiteral("PiezoDesk"));
    QApplication::setApplicationVersion(QStringLiteral(PIEZODESK_VERSION));

    QCommandLineParser cli;
    cli.setApplicationDescription(QStringLiteral("Operator application for nanoscale piezo actuators."));
    cli.addHelpOption();
    cli.addVersionOption();
    const QCommandLineOption deviceOpt(QStringLiteral("device"),
                                       QStringLiteral("Controller address: sim[?...], tcp://HOST[:PORT], serial:PORT[?baud=N]."),
                                       QStringLiteral("ADDR"), QString::fromLatin1(kDefaultAddress));
    const QCommandLineOption headlessOpt(QStringLiteral("headless"), QStringLiteral("Run on the offscreen platform."));
    const QCommandLineOption selftestOpt(QStringLiteral("selftest"),
                                         QStringLiteral("Connect, set a voltage, check the displacement moved; exit 0 on success."));
    const QCommandLineOption voltOpt(QStringLiteral("set-voltage"), QStringLiteral("Apply this voltage once connected."),
                                     QStringLiteral("V"));
    const QCommandLineOption shotOpt(QStringLiteral("screenshot"), QStringLiteral("Save a PNG of the window and exit."),
                                     QStringLiteral("FILE"));
    const QCommandLineOption langOpt(QStringLiteral("lang"),
                                     QStringLiteral("Interface language, e.g. de or en (default: the system's)."),
                                     QStringLiteral("LANG"));
    const QCommandLineOption afterOpt(QStringLiteral("after"), QStringLiteral("Seconds before --screenshot (default 8)."),
                                      QStringLiteral("S"), QStringLiteral("8"));
    cli.addOptions({deviceOpt, headlessOpt, selftestOpt, voltOpt, shotOpt, afterOpt, langOpt});
    cli.process(app);
    piezo::ui::installTranslation(app, cli.isSet(langOpt) ? QLocale(cli.value(langOpt)) : QLocale::system());
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/piezodesk.svg")));

    piezo::ui::MainWindow window(cli.value(deviceOpt));
    window.show();
    window.connectToDevice();

    if (cli.isSet(selftestOpt)) return runSelfTest(window, app);

    if (cli.isSet(voltOpt)) {
        bool ok = false;
        const double v = cli.value(voltOpt).toDouble(&ok);
        if (!ok || v < 0 || v > 150) {
            std::fprintf(stderr, "piezodesk: --set-voltage must be 0..150 V\n");
            return 2;
        }
        QObject::connect(&window.client(), &piezo::device::DeviceClient::stateChanged, &window,
                         [&window, v](piezo::device::DeviceClient::State s) {
                             if (s != piezo::device::DeviceClient::State::Connected) return;
                             QTimer::singleShot(1500, &window, [&window, v] {
                                 window.voltageSpin()->setValue(v);
                                 window.applyButton()->click();
                             });
                         });
    }
    if (cli.isSet(shotOpt)) {
        const QString file = cli.value(shotOpt);
        const int ms = static_cast<int>(1000 * cli.value(afterOpt).toDouble());
        QTimer::singleShot(ms, &window, [&window, &app, file] {
            const bool ok = window.grab().save(file);
            std::fprintf(ok ? stdout : stderr, ok ? "piezodesk: saved %s\n" : "piezodesk: cannot write %s\n",
                         qPrintable(file));
            app.exit(ok ? 0 : 1);
        });
    }
    return app.exec();
}

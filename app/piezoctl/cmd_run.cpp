// piezoctl run: the paper's experiments on a device, stored as runs of a session file.
#include "cli_device.h"
#include "cli_options.h"

#include "experiment/catalog.h"
#include "experiment/kinds.h"
#include "ident/table_io.h"
#include "link/link_budget.h"
#include "store/session_store.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace {

using namespace piezo::experiment;

// Generated from the experiment catalog, so the help lists exactly what the GUI's forms do.
QString usage() {
    QString u = QStringLiteral(
        "usage: piezoctl run KIND --device ADDR --channel N [--KEY VALUE ...] [--db FILE]\n"
        "                    [--format text|json]\n\n");
    for (const auto& e : catalog()) {
        u += QStringLiteral("  %1: %2\n").arg(e.kind, e.title);
        for (const auto& p : e.parameters) {
            QString def = p.optional() ? QStringLiteral("none") : p.defaultValue.toString();
            if (p.type == ParameterSpec::Type::Choice)
                def = p.choices.join(QLatin1Char('|'));
            u += QStringLiteral("      --%1 %2%3  %4\n")
                     .arg(p.key, -14)
                     .arg(def)
                     .arg(p.unit.isEmpty() ? QString() : QStringLiteral(" ") + p.unit)
                     .arg(p.help);
        }
    }
    u += QStringLiteral(
        "\nDefaults are the paper's values (docs/experiments.md). verify inverts the fit of the\n"
        "session's last completed sweep of the channel (or --sweep-run N), else eq. (2); a\n"
        "given --slope/--intercept wins. --db defaults to a new session file under the user's\n"
        "data folder. Ctrl-C cancels: the channel is left at 0 V in open loop and the run is\n"
        "marked cancelled. Exit 0 done, 1 failed or cancelled, 2 bad input.\n");
    return u;
}

QString progressLine(double fraction, double eta, const QString& message, bool tty) {
    const int width = 30;
    const int filled = static_cast<int>(fraction * width + 0.5);
    const QString etaText = eta >= 0 ? QStringLiteral(" ETA %1 s").arg(eta, 0, 'f', 0) : QString();
    if (!tty)
        return QStringLiteral("%1% %2%3\n").arg(fraction * 100, 0, 'f', 0).arg(message, etaText);
    return QStringLiteral("\r[%1%2] %3% %4%5\x1b[K")
        .arg(QString(filled, QLatin1Char('#')), QString(width - filled, QLatin1Char('-')))
        .arg(fraction * 100, 3, 'f', 0)
        .arg(message, etaText);
}

int runRun(piezoctl::CommandOptions& opt, piezoctl::CommandIo& io) {
    const QStringList& pos = opt.positional;
    if (pos.size() != 1 || !findExperiment(pos.first())) {
        io.err << "piezoctl run: name one experiment: init, sweep, step, verify, closed-loop or "
                  "identify (see --help)\n";
        return 2;
    }
    const QString kind = pos.first();
    const ExperimentKind& entry = *findKind(kind);
    // A refusal that names a parameter names its option: "--to must be 0..150 V, not 200".
    auto bad = [&io, &entry](const QString& why) {
        const piezo::experiment::ParameterSpec* p = entry.spec.named(why);
        return io.fail(p && why.startsWith(p->key) ? QStringLiteral("--") + why : why, 2);
    };
    if (!opt.has("device"))
        return bad(QStringLiteral("--device ADDR is required"));
    QString error;
    if (!piezo::link::DeviceAddress::parse(opt.text("device"), &error))
        return bad(QStringLiteral("--device: %1").arg(error));
    bool ok = false;
    const int channel = opt.has("channel") ? opt.text("channel").toInt(&ok) : 1;
    if (opt.has("channel") && !ok)
        return bad(QStringLiteral("--channel must be a whole number 1..12"));
    const QString format = opt.has("format") ? opt.text("format") : QStringLiteral("text");
    if (format != QLatin1String("text") && format != QLatin1String("json"))
        return bad(QStringLiteral("--format must be text or json, not '%1'").arg(format));

    ParameterValues values;
    for (const auto& key : allParameterKeys())
        if (opt.has(key.toStdString()))
            values.insert(key, opt.text(key.toStdString()));

    const QString dbPath =
        opt.has("db") ? opt.text("db") : piezo::store::SessionStore::defaultPath();
    piezo::store::SessionStore store;
    // Verify reads the session's last sweep, and so do a step test or a closed-loop test
    // through the PI inverse: open an existing session first.
    const bool readsSweep =
        entry.inverts || values.value(QStringLiteral("inverse")) == QLatin1String("pi");
    if (readsSweep && QFile::exists(dbPath) && !store.open(dbPath)) {
        return io.fail(store.lastError(), 2);
    }
    piezo::store::SessionStore* session = store.isOpen() ? &store : nullptr;

    // Validation before the device is even opened: nothing can move on bad input.
    std::unique_ptr<piezo::device::DeviceClient> client;
    auto build = [&](piezo::device::DeviceClient& c) {
        return createExperiment(kind, c, channel, values, session, &error);
    };
    {
        piezo::device::DeviceClient unconnected;
        const auto probe = build(unconnected);
        if (!probe)
            return bad(error);
        const QString invalid = probe->validate();
        if (!invalid.isEmpty())
            return bad(invalid);
        const QJsonObject p = probe->parameters();
        if (entry.inverts)
            io.err << "piezoctl run: " << kind << " inverts "
                   << p[QLatin1String("inverse_source")].toString() << "\n";
        else if (p[QLatin1String("inverse")] == QLatin1String("pi"))
            io.err << "piezoctl run: through the device's PI inverse, "
                   << p[QLatin1String("inverse_source")].toString() << "\n";
    }

    if (!store.isOpen() && !store.open(dbPath)) {
        return io.fail(store.lastError(), 2);
    }
    auto writer = store.createWriter();
    if (!writer) {
        return io.fail(store.lastError(), 1);
    }

    client = piezoctl::connectDevice(opt.text("device"), io);
    if (!client)
        return 1;  // the address parsed above: nothing answered there
    if (const auto line = piezo::link::linkCapacity(client->address()); line.bytesPerS > 0)
        io.err << "piezoctl run: serial line budget for one channel: "
               << piezo::link::planRecorder(line, {}).reason << "\n";
    auto experiment = build(*client);
    experiment->attachStore(&store, writer.get());

    const bool tty = ::isatty(STDERR_FILENO) != 0;
    QEventLoop loop;
    int rc = 0;
    // A bar redrawn at most 10 times a second; plain lines only when the whole percent
    // changes, so a log file gets at most 101 of them.
    QElapsedTimer sinceDraw;
    sinceDraw.start();
    int lastPercent = -1;
    QObject::connect(
        experiment.get(), &Experiment::progress, &loop,
        [&io, tty, &sinceDraw, &lastPercent](double f, double eta, const QString& m) {
            const int percent = static_cast<int>(f * 100);
            if (tty ? sinceDraw.elapsed() < 100 && percent < 100 : percent == lastPercent)
                return;
            sinceDraw.restart();
            lastPercent = percent;
            io.err << progressLine(f, eta, m, tty);
            io.err.flush();
        });
    QObject::connect(experiment.get(), &Experiment::finished, &loop,
                     [&](const QJsonObject&) { loop.quit(); });
    QObject::connect(experiment.get(), &Experiment::failed, &loop, [&](const QString&) {
        rc = 1;
        loop.quit();
    });
    QObject::connect(client.get(), &piezo::device::DeviceClient::stateChanged, &loop,
                     [&](piezo::device::DeviceClient::State s) {
                         if (s == piezo::device::DeviceClient::State::Disconnected)
                             experiment->cancel();
                     });

    // Ctrl-C through a self-pipe: the handler only writes a byte; the event loop cancels.
    piezoctl::InterruptWatch interrupt([&] {
        io.err << (tty ? "\n" : "") << "piezoctl run: cancelling (the channel goes to 0 V)\n";
        io.err.flush();
        experiment->cancel();
    });
    if (!experiment->start()) {
        return io.fail(experiment->failureReason(), 2);
    }
    if (experiment->status() == Status::Running)
        loop.exec();
    interrupt.stop();
    if (tty)
        io.err << "\n";
    for (const auto& w : experiment->warnings())
        io.err << "warning: " << w << "\n";
    if (experiment->status() != Status::Completed) {
        io.err << "piezoctl run: " << kind << " " << statusName(experiment->status()) << ": "
               << experiment->failureReason() << " (run " << experiment->runId() << " in " << dbPath
               << ")\n";
        return 1;
    }
    const QJsonObject& result = experiment->result();
    if (format == QLatin1String("json")) {
        auto* identify = dynamic_cast<IdentifyExperiment*>(experiment.get());
        if (identify && identify->table())  // byte for byte what `piezoctl identify` writes
            io.out << QString::fromUtf8(piezo::ident::tableToJsonText(*identify->table()));
        else
            io.out << QString::fromUtf8(QJsonDocument(result).toJson());
    } else {
        io.out << entry.text(*experiment);
        io.out << "run " << experiment->runId() << " stored in " << dbPath << "\n";
    }
    return rc;
}

// The options: the device's and the store's, and every experiment's parameters.
piezoctl::OptionSpec options() {
    std::vector<std::string> valued{"device", "channel", "db", "format"};
    for (const QString& key : allParameterKeys())
        valued.push_back(key.toStdString());
    return {valued, {}, true};
}

const piezoctl::CommandRegistrar reg{
    "run", "run an experiment (init, sweep, step, verify, closed-loop, identify)", usage, options,
    runRun};

}  // namespace

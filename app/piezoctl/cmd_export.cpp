// piezoctl export: a run (CSV samples with a JSON sidecar, or JSON) or a whole session
// (a folder) out of a session database, in the formats of docs/data.md.
#include "cli_options.h"

#include "store/session_export.h"
#include "store/session_store.h"

#include <QDir>
#include <QFileInfo>

namespace {

using namespace piezo::store;

const char* const kUsage =
    "usage: piezoctl export --db FILE --run ID|all [--format csv|json] --out PATH\n"
    "\n"
    "Writes a run's samples as CSV (RFC 4180, units in the header, exact numbers) with a\n"
    "JSON sidecar PATH.meta.json, or the run with its models, PID trials and events as\n"
    "JSON; `--run all` writes the whole session into the folder PATH. Prints the files\n"
    "written, one per line.\n"
    "\n"
    "  --db FILE      the session database\n"
    "  --run ID       a run id (see piezoctl runs), or all\n"
    "  --format F     csv (default) or json; ignored with --run all (both are written)\n"
    "  --out PATH     the file to write; a run with several channels gets one CSV per\n"
    "                 channel, PATH's name with -chN; with --run all, the folder\n"
    "  --channel N    CSV of that channel only\n";
const piezoctl::OptionSpec kOptions{{"db", "run", "format", "out", "channel"}};

// Where an output file would go must be an existing, writable folder: checked up front
// so a bad --out is a bad-input error (exit 2) before anything is read.
bool folderWritable(const QString& folder, QString* why) {
    const QFileInfo info(folder);
    if (!info.exists()) {
        *why = folder + QStringLiteral(": no such folder");
        return false;
    }
    if (!info.isDir()) {
        *why = folder + QStringLiteral(": not a folder");
        return false;
    }
    if (!info.isWritable()) {
        *why = folder + QStringLiteral(": not writable");
        return false;
    }
    return true;
}

int runExport(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    auto bad = [&](const QString& line) { return io.fail(line, 2); };
    for (const char* required : {"db", "run", "out"})
        if (!options.has(required))
            return bad(
                QStringLiteral("--%1 is required (see --help)").arg(QLatin1String(required)));
    const QString fmt = options.text("format", QStringLiteral("csv"));
    if (fmt != QLatin1String("csv") && fmt != QLatin1String("json"))
        return bad(QStringLiteral("--format must be csv or json, not '%1'").arg(fmt));
    const bool all = options.text("run") == QLatin1String("all");
    bool ok = false;
    const qint64 runId = options.text("run").toLongLong(&ok);
    if (!all && (!ok || runId < 1))
        return bad(QStringLiteral("--run must be a run id (1, 2, ...) or all, not '%1'")
                       .arg(options.text("run")));
    int channel = 0;
    if (options.has("channel")) {
        channel = options.text("channel").toInt(&ok);
        if (!ok || channel < 1)
            return bad(QStringLiteral("--channel must be a channel number from 1, not '%1'")
                           .arg(options.text("channel")));
    }
    const QString path = options.text("out");
    QString why;
    if (all) {
        // The folder may be new; its nearest existing ancestor must take it.
        QFileInfo target(path);
        if (target.exists() && !target.isDir())
            return bad(path + QStringLiteral(": exists and is not a folder"));
        QString existing = target.absoluteFilePath();
        while (!QFileInfo::exists(existing))
            existing = QFileInfo(existing).absolutePath();
        if (!folderWritable(existing, &why))
            return bad(why);
    } else {
        if (QFileInfo(path).isDir())
            return bad(path + QStringLiteral(": is a folder; --out names the file to write"));
        if (!folderWritable(QFileInfo(path).absolutePath(), &why))
            return bad(why);
    }

    SessionStore store;
    if (!store.open(options.text("db"), {/*create=*/false, /*allowShared=*/true}))
        return bad(store.lastError());
    if (!all && !store.run(runId)) {
        QStringList ids;
        for (const RunInfo& r : store.runs())
            ids << QString::number(r.id);
        return bad(store.path() + QStringLiteral(": no run %1 (runs: %2)")
                                      .arg(runId)
                                      .arg(ids.isEmpty() ? QStringLiteral("none")
                                                         : ids.join(QStringLiteral(", "))));
    }

    QStringList written;
    QString err;
    bool done = false;
    if (all)
        done = exportSession(store, path, &written, &err);
    else if (fmt == QLatin1String("csv"))
        done = exportRunCsv(store, runId, path, channel, &written, &err);
    else if ((done = exportRunJson(store, runId, path, &err)))
        written << path;
    if (!done) {
        io.err << "piezoctl export: " << err << "\n";
        // A file that cannot be written or a channel the run lacks is the user's input;
        // anything else (a database read failing) is a failure at run time.
        const bool input = err.contains(QLatin1String("cannot be written")) ||
                           err.contains(QLatin1String("cannot create the folder")) ||
                           err.contains(QLatin1String("has no samples of channel"));
        return input ? 2 : 1;
    }
    for (const QString& f : written)
        io.out << QDir::toNativeSeparators(f) << "\n";
    return 0;
}

const piezoctl::CommandRegistrar reg{"export", "write runs or a session as CSV and JSON files",
                                     kUsage, kOptions, runExport};

}  // namespace

// piezoctl runs: the runs of a session database, as a table or JSON.
#include "cli_options.h"

#include "store/session_export.h"
#include "store/session_store.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <vector>

namespace {

using namespace piezo::store;

const char* const kUsage =
    "usage: piezoctl runs --db FILE [--format table|json]\n"
    "\n"
    "Lists the runs of a session database: id, type, status, start (UTC), duration,\n"
    "samples and channels, and the device. Works while another process records into the\n"
    "file; a run whose process has died is reported (and marked) interrupted.\n"
    "\n"
    "  --db FILE      the session database\n"
    "  --format F     table (default) or json\n";
const piezoctl::OptionSpec kOptions{{"db", "format"}};

// Seconds from start to end; for a run still going, to now.
double durationS(const RunInfo& r) {
    const QDateTime end = r.endedAt.isValid() ? r.endedAt : QDateTime::currentDateTimeUtc();
    return static_cast<double>(r.startedAt.msecsTo(end)) / 1000.0;
}

QString channelList(const std::vector<ChannelSampleCount>& counts) {
    QStringList c;
    for (const ChannelSampleCount& n : counts)
        c << QString::number(n.channel);
    return c.isEmpty() ? QStringLiteral("-") : c.join(QLatin1Char(','));
}

int runRuns(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    if (!options.has("db")) {
        io.err << "piezoctl runs: --db FILE is required (see --help)\n";
        return 2;
    }
    const QString fmt = options.text("format", QStringLiteral("table"));
    if (fmt != QLatin1String("table") && fmt != QLatin1String("json")) {
        io.err << "piezoctl runs: --format must be table or json, not '" << fmt << "'\n";
        return 2;
    }
    SessionStore store;
    if (!store.open(options.text("db"), {/*create=*/false, /*allowShared=*/true})) {
        return io.fail(store.lastError(), 2);
    }
    const std::vector<RunInfo> runs = store.runs();
    if (!store.lastError().isEmpty()) {
        return io.fail(store.lastError(), 1);
    }
    for (qint64 id : store.recoveredRuns())
        io.err << "piezoctl runs: run " << id
               << " was still 'running' with no live process: marked interrupted\n";
    std::vector<std::vector<ChannelSampleCount>> counts;
    for (const RunInfo& r : runs)
        counts.push_back(store.sampleCounts(r.id));

    if (fmt == QLatin1String("json")) {
        QJsonArray list;
        for (std::size_t i = 0; i < runs.size(); ++i) {
            QJsonObject o = runToJson(runs[i]);
            qint64 total = 0;
            QJsonArray perChannel;
            for (const ChannelSampleCount& c : counts[i]) {
                total += c.samples;
                perChannel.append(QJsonObject{{QStringLiteral("channel"), c.channel},
                                              {QStringLiteral("count"), c.samples}});
            }
            o.insert(QStringLiteral("samples"), total);
            o.insert(QStringLiteral("channels"), perChannel);
            o.insert(QStringLiteral("duration_s"), durationS(runs[i]));
            list.append(o);
        }
        const QJsonObject doc{
            {QStringLiteral("db"), QFileInfo(store.path()).absoluteFilePath()},
            {QStringLiteral("schema_version"), store.schemaVersion()},
            {QStringLiteral("recovered"), static_cast<int>(store.recoveredRuns().size())},
            {QStringLiteral("runs"), list},
        };
        io.out << QString::fromUtf8(QJsonDocument(doc).toJson(QJsonDocument::Indented));
        return 0;
    }

    if (runs.empty()) {
        io.out << QFileInfo(store.path()).fileName() << ": no runs\n";
        return 0;
    }
    const QStringList header{QStringLiteral("id"),       QStringLiteral("type"),
                             QStringLiteral("status"),   QStringLiteral("started (UTC)"),
                             QStringLiteral("duration"), QStringLiteral("samples"),
                             QStringLiteral("channels"), QStringLiteral("device")};
    std::vector<QStringList> rows{header};
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const RunInfo& r = runs[i];
        qint64 total = 0;
        for (const ChannelSampleCount& c : counts[i])
            total += c.samples;
        const QString duration = QString::number(durationS(r), 'f', 1) + QStringLiteral(" s") +
                                 (r.endedAt.isValid() ? QString() : QStringLiteral("+"));
        rows.push_back({QString::number(r.id), r.type, runStatusName(r.status),
                        r.startedAt.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")), duration,
                        QString::number(total), channelList(counts[i]),
                        r.deviceIdn.isEmpty() ? QStringLiteral("-") : r.deviceIdn});
    }
    std::vector<int> width(header.size(), 0);
    for (const QStringList& row : rows)
        for (int c = 0; c < row.size(); ++c)
            width[static_cast<std::size_t>(c)] =
                std::max(width[static_cast<std::size_t>(c)], static_cast<int>(row[c].size()));
    for (const QStringList& row : rows) {
        QString line;
        for (int c = 0; c < row.size(); ++c) {
            const int w = width[static_cast<std::size_t>(c)];
            // Numbers right-aligned, text left-aligned; the last column is not padded.
            const bool numeric = c == 0 || c == 4 || c == 5;
            if (c > 0)
                line += QStringLiteral("  ");
            line += c + 1 == row.size() ? row[c]
                    : numeric           ? row[c].rightJustified(w)
                                        : row[c].leftJustified(w);
        }
        io.out << line << "\n";
    }
    return 0;
}

const piezoctl::CommandRegistrar reg{"runs", "list the runs of a session database", kUsage,
                                     kOptions, runRuns};

}  // namespace

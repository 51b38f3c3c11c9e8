// piezoctl runs and export as a user runs them, on a session database made here; bad input
// gives exactly one line on stderr and exit code 2.
#include "experiment/stored_runs.h"
#include "store/session_store.h"
#include "store_test_util.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include "support/piezoctl_process.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace piezo::store;
using piezo::store::test::fullSample;
using piezo::store::test::readFile;
using piezo::store::test::str;

namespace {

using piezo::test::CliRun;

CliRun piezoctl(const QStringList& args) {
    return piezo::test::runPiezoctl(args, 60000);
}

// A session with a completed 2-channel sweep and a failed init, then closed.
class CliStoreTest : public ::testing::Test {
protected:
    void SetUp() override {
        db_ = dir_.filePath(QStringLiteral("session.sqlite"));
        SessionStore store;
        ASSERT_TRUE(store.open(db_)) << str(store.lastError());
        sweep_ =
            *store.beginRun({QStringLiteral("sweep"), QJsonObject{{QStringLiteral("to_V"), 150.0}},
                             QStringLiteral("PIEZODESK,PC104-SIM,SIM0001,0.1.0")});
        std::vector<SampleRecord> samples;
        for (int k = 0; k < 40; ++k)
            samples.push_back(fullSample(1 + k % 2, k));
        ASSERT_TRUE(store.appendSamples(sweep_, samples));
        ASSERT_TRUE(store.addModel({0,
                                    sweep_,
                                    1,
                                    QStringLiteral("2p1z"),
                                    true,
                                    QJsonObject{{QStringLiteral("poles"), 2}},
                                    {}}));
        ASSERT_TRUE(store.finishRun(sweep_, RunStatus::Completed));
        init_ = *store.beginRun({QStringLiteral("init"), {}, QStringLiteral("IDN")});
        ASSERT_TRUE(store.finishRun(init_, RunStatus::Failed, QStringLiteral("sensor fault")));
    }
    // stderr holds exactly one line, and it contains `text`.
    static void expectOneLine(const CliRun& r, const QString& text) {
        EXPECT_EQ(r.exitCode, 2) << r.err.constData();
        EXPECT_EQ(r.err.count('\n'), 1) << r.err.constData();
        EXPECT_TRUE(QString::fromUtf8(r.err).contains(text)) << r.err.constData();
        EXPECT_TRUE(r.out.isEmpty()) << r.out.constData();
    }
    QTemporaryDir dir_;
    QString db_;
    qint64 sweep_ = 0, init_ = 0;
};

TEST_F(CliStoreTest, RunsListsEveryRunAsTableAndJson) {
    const CliRun table = piezoctl({QStringLiteral("runs"), QStringLiteral("--db"), db_});
    ASSERT_EQ(table.exitCode, 0) << table.err.constData();
    const QList<QByteArray> lines = table.out.trimmed().split('\n');
    ASSERT_EQ(lines.size(), 3) << table.out.constData();
    EXPECT_TRUE(lines[0].startsWith("id  type ")) << lines[0].constData();
    EXPECT_NE(lines[1].indexOf("sweep"), -1);
    EXPECT_NE(lines[1].indexOf("completed"), -1);
    EXPECT_NE(lines[1].indexOf(" 40  1,2 "), -1) << lines[1].constData();
    EXPECT_NE(lines[1].indexOf("PIEZODESK,PC104-SIM,SIM0001,0.1.0"), -1);
    EXPECT_NE(lines[2].indexOf("failed"), -1);

    const CliRun json = piezoctl({QStringLiteral("runs"), QStringLiteral("--db"), db_,
                                  QStringLiteral("--format"), QStringLiteral("json")});
    ASSERT_EQ(json.exitCode, 0) << json.err.constData();
    const QJsonObject doc = QJsonDocument::fromJson(json.out).object();
    const QJsonArray runs = doc.value(QStringLiteral("runs")).toArray();
    ASSERT_EQ(runs.size(), 2) << json.out.constData();
    const QJsonObject sweep = runs[0].toObject();
    EXPECT_EQ(sweep.value(QStringLiteral("id")).toInt(), sweep_);
    EXPECT_EQ(sweep.value(QStringLiteral("samples")).toInt(), 40);
    EXPECT_EQ(sweep.value(QStringLiteral("channels")).toArray().size(), 2);
    EXPECT_EQ(sweep.value(QStringLiteral("parameters"))
                  .toObject()
                  .value(QStringLiteral("to_V"))
                  .toDouble(),
              150.0);
    EXPECT_EQ(runs[1].toObject().value(QStringLiteral("message")).toString(),
              QStringLiteral("sensor fault"));
}

TEST_F(CliStoreTest, RunsWorksWhileAnotherProcessRecords) {
    SessionStore owner;  // this test process owns the file with a run in progress
    ASSERT_TRUE(owner.open(db_)) << str(owner.lastError());
    const qint64 live = *owner.beginRun({QStringLiteral("step"), {}, {}});
    const CliRun r = piezoctl({QStringLiteral("runs"), QStringLiteral("--db"), db_});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    ASSERT_EQ(lines.size(), 4);
    EXPECT_TRUE(lines[3].trimmed().startsWith(QByteArray::number(live) + "  step"))
        << lines[3].constData();
    EXPECT_NE(lines[3].indexOf("running"), -1) << lines[3].constData();  // not "interrupted"
    EXPECT_EQ(owner.run(live)->status, RunStatus::Running);
}

TEST_F(CliStoreTest, ExportWritesCsvJsonAndSessionFolders) {
    const QString csv = dir_.filePath(QStringLiteral("sweep.csv"));
    CliRun r =
        piezoctl({QStringLiteral("export"), QStringLiteral("--db"), db_, QStringLiteral("--run"),
                  QString::number(sweep_), QStringLiteral("--format"), QStringLiteral("csv"),
                  QStringLiteral("--out"), csv, QStringLiteral("--channel"), QStringLiteral("2")});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    EXPECT_EQ(r.out, (csv + QStringLiteral("\n") +
                      dir_.filePath(QStringLiteral("sweep.meta.json")) + QStringLiteral("\n"))
                         .toUtf8());
    const QByteArray text = readFile(csv);
    EXPECT_TRUE(text.startsWith("t_s,volts_V,dac_code,counts,position_nm,setpoint_nm,mode\r\n"));
    EXPECT_EQ(text.count("\r\n"), 21);

    const QString json = dir_.filePath(QStringLiteral("sweep.json"));
    r = piezoctl({QStringLiteral("export"), QStringLiteral("--db"), db_, QStringLiteral("--run"),
                  QString::number(sweep_), QStringLiteral("--format"), QStringLiteral("json"),
                  QStringLiteral("--out"), json});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject doc = QJsonDocument::fromJson(readFile(json)).object();
    EXPECT_EQ(doc.value(QStringLiteral("models")).toArray().size(), 1);

    const QString folder = dir_.filePath(QStringLiteral("all/of/it"));
    r = piezoctl({QStringLiteral("export"), QStringLiteral("--db"), db_, QStringLiteral("--run"),
                  QStringLiteral("all"), QStringLiteral("--out"), folder});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    EXPECT_TRUE(QFileInfo::exists(QDir(folder).filePath(QStringLiteral("session.json"))));
    EXPECT_TRUE(
        QFileInfo::exists(QDir(folder).filePath(QStringLiteral("run-%1-ch2.csv").arg(sweep_))));
    EXPECT_EQ(r.out.count('\n'), 7)
        << r.out.constData();  // 2 run JSON, 2 CSV + 2 sidecars, session
}

TEST_F(CliStoreTest, BadInputGivesOneLineAndExitCode2) {
    const QString missing = dir_.filePath(QStringLiteral("nope.sqlite"));
    expectOneLine(piezoctl({QStringLiteral("runs"), QStringLiteral("--db"), missing}),
                  missing + QStringLiteral(": no such session database"));
    EXPECT_FALSE(QFileInfo::exists(missing));  // listing never creates a database
    expectOneLine(piezoctl({QStringLiteral("runs")}), QStringLiteral("--db FILE is required"));
    expectOneLine(piezoctl({QStringLiteral("runs"), QStringLiteral("--db"), db_,
                            QStringLiteral("--format"), QStringLiteral("xml")}),
                  QStringLiteral("--format must be table or json"));

    const QString out = dir_.filePath(QStringLiteral("x.csv"));
    const QStringList base{QStringLiteral("export"), QStringLiteral("--db"), db_,
                           QStringLiteral("--out"), out};
    expectOneLine(piezoctl(base + QStringList{QStringLiteral("--run"), QStringLiteral("99")}),
                  QStringLiteral(": no run 99 (runs: %1, %2)").arg(sweep_).arg(init_));
    expectOneLine(piezoctl(base + QStringList{QStringLiteral("--run"), QStringLiteral("first")}),
                  QStringLiteral("--run must be a run id"));
    expectOneLine(piezoctl(base), QStringLiteral("--run is required"));
    expectOneLine(piezoctl(base + QStringList{QStringLiteral("--run"), QStringLiteral("1"),
                                              QStringLiteral("--format"), QStringLiteral("xls")}),
                  QStringLiteral("--format must be csv or json"));
    expectOneLine(piezoctl(base + QStringList{QStringLiteral("--run"), QString::number(sweep_),
                                              QStringLiteral("--channel"), QStringLiteral("7")}),
                  QStringLiteral("has no samples of channel 7 (channels: 1, 2)"));
    expectOneLine(
        piezoctl({QStringLiteral("export"), QStringLiteral("--db"), missing,
                  QStringLiteral("--run"), QStringLiteral("1"), QStringLiteral("--out"), out}),
        QStringLiteral("no such session database"));

    const QString unwritable = dir_.filePath(QStringLiteral("no/such/folder/x.csv"));
    expectOneLine(
        piezoctl({QStringLiteral("export"), QStringLiteral("--db"), db_, QStringLiteral("--run"),
                  QString::number(sweep_), QStringLiteral("--out"), unwritable}),
        QStringLiteral("no/such/folder: no such folder"));
    piezo::store::test::writeFile(dir_.filePath(QStringLiteral("afile")), "x");
    expectOneLine(piezoctl({QStringLiteral("export"), QStringLiteral("--db"), db_,
                            QStringLiteral("--run"), QStringLiteral("all"), QStringLiteral("--out"),
                            dir_.filePath(QStringLiteral("afile/sub"))}),
                  QStringLiteral("afile: not a folder"));
    EXPECT_FALSE(QFileInfo::exists(out));
}

// A step recorded elsewhere, in DAC codes and counts, becomes a step run the Identify page
// reads (experiment::stepRecord) and runs lists; bad input stores nothing.
TEST_F(CliStoreTest, ImportStoresAStepRunThatIdentificationReads) {
    QByteArray text = "time,code,reading,note\n";
    for (int k = 0; k < 300; ++k)
        text += QByteArray::number(k * 0.01, 'f', 2) + ',' + (k < 50 ? "0" : "26214") + ',' +
                QByteArray::number(k < 50 ? 3400 : 3400 + 29000 * (1 - std::exp(-(k - 50) / 40.0)),
                                   'f', 0) +
                ",x\n";
    const QString csv = dir_.filePath(QStringLiteral("other-tool.csv"));
    piezo::store::test::writeFile(csv, text);
    const QString db = dir_.filePath(QStringLiteral("imported.sqlite"));  // made by import
    const CliRun r =
        piezoctl({QStringLiteral("import"), QStringLiteral("--db"), db, QStringLiteral("--input"),
                  csv, QStringLiteral("--t-col"), QStringLiteral("time"), QStringLiteral("--u-col"),
                  QStringLiteral("code"), QStringLiteral("--y-col"), QStringLiteral("reading"),
                  QStringLiteral("--u-unit"), QStringLiteral("code"), QStringLiteral("--y-unit"),
                  QStringLiteral("counts"), QStringLiteral("--channel"), QStringLiteral("3"),
                  QStringLiteral("--recorded-by"), QStringLiteral("bench logger")});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    EXPECT_EQ(r.out, "run 1: 300 samples on channel 3 from other-tool.csv\n");
    EXPECT_TRUE(r.err.isEmpty()) << r.err.constData();

    const CliRun runs = piezoctl({QStringLiteral("runs"), QStringLiteral("--db"), db});
    ASSERT_EQ(runs.exitCode, 0) << runs.err.constData();
    const QList<QByteArray> lines = runs.out.trimmed().split('\n');
    ASSERT_EQ(lines.size(), 2) << runs.out.constData();
    for (const char* field : {"step", "completed", " 300 ", " 3 ", "bench logger"})
        EXPECT_NE(lines[1].indexOf(field), -1) << field << ": " << lines[1].constData();

    SessionStore store;
    ASSERT_TRUE(store.open(db)) << str(store.lastError());
    const auto listed = piezo::experiment::stepRuns(store);
    ASSERT_EQ(listed.size(), 1u);
    QString why;
    const auto rec = piezo::experiment::stepRecord(store, listed.front().id, &why);
    ASSERT_TRUE(rec) << str(why);
    EXPECT_EQ(rec->channel, 3);
    ASSERT_EQ(rec->data.u.size(), 300);
    EXPECT_EQ(rec->data.u(49), 0);
    EXPECT_EQ(rec->data.u(50), 26214);
    EXPECT_EQ(rec->data.y(0), 3400);
    EXPECT_DOUBLE_EQ(rec->t(299), 2.99);
    store.close();

    // Bad input: one line naming what, exit 2, and the session gains no run.
    const QStringList base{QStringLiteral("import"), QStringLiteral("--db"), db,
                           QStringLiteral("--input"), csv};
    expectOneLine(piezoctl(base),
                  QStringLiteral("other-tool.csv:1: no column 't' (nor 't_s') in the header"));
    expectOneLine(piezoctl(base + QStringList{QStringLiteral("--u-unit"), QStringLiteral("volts")}),
                  QStringLiteral("--u-unit must be V or code, not 'volts'"));
    expectOneLine(piezoctl(base + QStringList{QStringLiteral("--channel"), QStringLiteral("13")}),
                  QStringLiteral("--channel must be a channel from 1 to 12, not '13'"));
    expectOneLine(piezoctl(base + QStringList{QStringLiteral("--ts"), QStringLiteral("-1")}),
                  QStringLiteral("--ts '-1' is not a positive number of seconds"));
    expectOneLine(piezoctl({QStringLiteral("import"), QStringLiteral("--db"), db,
                            QStringLiteral("--input"), dir_.filePath(QStringLiteral("no.csv"))}),
                  QStringLiteral("no.csv: no such file"));
    expectOneLine(piezoctl({QStringLiteral("import"), QStringLiteral("--input"), csv}),
                  QStringLiteral("--db is required"));
    ASSERT_TRUE(store.open(db));
    EXPECT_EQ(store.runs().size(), 1u);

    // Into a session that another process records: refused before the file is read.
    expectOneLine(piezoctl(base + QStringList{QStringLiteral("--t-col"), QStringLiteral("time")}),
                  QStringLiteral("in use by"));
    store.close();
    // A bad file for a new session leaves no session file behind.
    const QString fresh = dir_.filePath(QStringLiteral("fresh.sqlite"));
    expectOneLine(piezoctl({QStringLiteral("import"), QStringLiteral("--db"), fresh,
                            QStringLiteral("--input"), csv}),
                  QStringLiteral("no column 't'"));
    EXPECT_FALSE(QFileInfo::exists(fresh));
}

}  // namespace

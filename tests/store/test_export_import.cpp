// Export (CSV with units and exact numbers, its JSON sidecar, run JSON, session folders)
// and import of step data from other tools, checked by reading the files back with the
// project's CSV reader and identify's record loader.
#include "data/csv.h"
#include "firmware/dac.h"
#include "ident/record_csv.h"
#include "store/session_export.h"
#include "store/session_store.h"
#include "store/step_import.h"
#include "store_test_util.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <random>

using namespace piezo::store;
using piezo::store::test::fullSample;
using piezo::store::test::readFile;
using piezo::store::test::str;
using piezo::store::test::writeFile;

namespace {

QJsonObject readJson(const QString& path) {
    return QJsonDocument::fromJson(readFile(path)).object();
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(FormatDouble, EveryDoubleReadsBackExactly) {
    std::vector<double> values{0.0,
                               0.1,
                               1.0 / 3.0,
                               2.0 / 3.0 * 1e-9,
                               5e-324,
                               DBL_MIN,
                               DBL_MAX,
                               -DBL_MAX,
                               0.0023,
                               149.99771118164062,
                               1e21,
                               1e-7,
                               123456789012345678.0};
    std::mt19937_64 rng(42);
    for (int i = 0; i < 20000; ++i) {
        const std::uint64_t bits = rng();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        if (std::isfinite(v))
            values.push_back(v);
        values.push_back(std::ldexp(static_cast<double>(rng() >> 11), -53) * 150.0);
    }
    for (double v : values) {
        const QByteArray text = formatDouble(v);
        double back = 0;
        const auto res = std::from_chars(text.constData(), text.constData() + text.size(), back);
        ASSERT_EQ(res.ec, std::errc()) << text.constData();
        ASSERT_TRUE(sameBits(v, back)) << text.constData();
    }
    EXPECT_EQ(formatDouble(0.1), QByteArray("0.1"));  // shortest, not 0.10000000000000001
    EXPECT_TRUE(formatDouble(std::nan("")).isEmpty());
    EXPECT_TRUE(formatDouble(HUGE_VAL).isEmpty());
}

// A session with a calibrated channel, a 2-channel run, a model, a trial and events.
class ExportTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(store_.open(dir_.filePath(QStringLiteral("s.sqlite"))))
            << str(store_.lastError());
        ASSERT_TRUE(store_.setChannel({1, QStringLiteral("X"), 0.25, 150.0 / 65536, {}}));
        run_ = *store_.beginRun(
            {QStringLiteral("step"),
             QJsonObject{{QStringLiteral("from_V"), 10.0}, {QStringLiteral("to_V"), 20.0}},
             QStringLiteral("PIEZODESK,PC104-SIM,SIM0001,0.1.0")});
        ASSERT_TRUE(store_.addCalibration({0,
                                           1,
                                           run_,
                                           QStringLiteral("zero"),
                                           QJsonObject{{QStringLiteral("zero_nm"), 658.65}},
                                           {}}));
        for (int k = 0; k < 300; ++k) {
            SampleRecord s = fullSample(1, k, 100.0);
            s.t = k * 0.01 + 1.0 / 3.0;  // not short in decimal: needs all 17 digits
            s.positionNm = std::sqrt(2.0) * k;
            ch1_.push_back(s);
        }
        SampleRecord gap;  // no DAC code, counts or setpoint
        gap.channel = 1;
        gap.t = 3.5;
        gap.volts = 20.0;
        ch1_.push_back(gap);
        std::vector<SampleRecord> all = ch1_;
        for (int k = 0; k < 50; ++k)
            all.push_back(fullSample(3, k));
        ASSERT_TRUE(store_.appendSamples(run_, all));
        ASSERT_TRUE(store_.addModel({0,
                                     run_,
                                     1,
                                     QStringLiteral("2p1z"),
                                     true,
                                     QJsonObject{{QStringLiteral("poles"), 2}},
                                     {}}));
        ASSERT_TRUE(
            store_.addPidTrial({0,
                                run_,
                                1,
                                0.4,
                                90.0,
                                0.0,
                                QJsonObject{{QStringLiteral("shape"), QStringLiteral("sine")}},
                                QJsonObject{{QStringLiteral("iae"), 0.5}},
                                QJsonObject{{QStringLiteral("iae"), 0.6}},
                                {}}));
        ASSERT_TRUE(store_.logEvent({0,
                                     {},
                                     run_,
                                     1,
                                     QStringLiteral("experiment:step"),
                                     QStringLiteral("voltage"),
                                     20.0,
                                     {}}));
        ASSERT_TRUE(store_.finishRun(run_, RunStatus::Completed));
        empty_ = *store_.beginRun({QStringLiteral("init"), {}, {}});
    }
    QTemporaryDir dir_;
    SessionStore store_;
    qint64 run_ = 0, empty_ = 0;
    std::vector<SampleRecord> ch1_;
};

TEST_F(ExportTest, CsvIsRfc4180WithUnitsAndExactNumbers) {
    const QString out = dir_.filePath(QStringLiteral("step.csv"));
    QStringList written;
    QString err;
    ASSERT_TRUE(exportRunCsv(store_, run_, out, 1, &written, &err)) << str(err);
    ASSERT_EQ(written.size(), 2);
    EXPECT_EQ(written[0], out);
    EXPECT_EQ(written[1], dir_.filePath(QStringLiteral("step.meta.json")));

    const QByteArray csv = readFile(out);
    EXPECT_TRUE(csv.startsWith("t_s,volts_V,dac_code,counts,position_nm,setpoint_nm,mode\r\n"));
    EXPECT_EQ(csv.count("\r\n"), csv.count('\n'));  // every line ends in CRLF
    EXPECT_EQ(csv.count("\r\n"), static_cast<qsizetype>(ch1_.size() + 1));
    EXPECT_TRUE(csv.endsWith(",20,,,,,open\r\n")) << csv.right(40).constData();
    EXPECT_NE(csv.indexOf(",closed\r\n"), -1);

    std::string perr;
    const auto back = piezo::data::parseCsvColumns(
        csv.toStdString(), "step.csv", {{"t_s", true}, {"volts_V", true}, {"position_nm", true}},
        &perr);
    // The last row has empty cells, which the numeric reader refuses: check it separately.
    ASSERT_FALSE(back);
    EXPECT_NE(perr.find("step.csv:302: column 'position_nm'"), std::string::npos) << perr;
    const QByteArray full = csv.left(csv.lastIndexOf("\r\n", csv.size() - 3) + 2);
    const auto rows = piezo::data::parseCsvColumns(
        full.toStdString(), "step.csv", {{"t_s", true}, {"volts_V", true}, {"position_nm", true}},
        &perr);
    ASSERT_TRUE(rows) << perr;
    ASSERT_EQ(rows->values[0].size(), 300u);
    for (std::size_t k = 0; k < 300; ++k) {
        ASSERT_TRUE(sameBits(rows->values[0][k], ch1_[k].t)) << k;
        ASSERT_TRUE(sameBits(rows->values[1][k], *ch1_[k].volts)) << k;
        ASSERT_TRUE(sameBits(rows->values[2][k], *ch1_[k].positionNm)) << k;
    }
    // Identify's record reader takes the export as it is under its default columns (t, u,
    // y): time, DAC code and counts.
    const auto record = piezo::ident::parseRecordCsv(full.toStdString(), "step.csv", {}, &perr);
    ASSERT_TRUE(record) << perr;
    ASSERT_EQ(record->u.size(), 300);
    for (int k = 0; k < 300; k += 37) {
        EXPECT_EQ(record->u(k), *ch1_[static_cast<std::size_t>(k)].dacCode) << k;
        EXPECT_EQ(record->y(k), *ch1_[static_cast<std::size_t>(k)].counts) << k;
    }
    EXPECT_NEAR(record->ts, 0.01, 1e-12);
    // Named columns are not swapped for the export's: a missing one names both.
    const auto named = piezo::ident::parseRecordCsv(full.toStdString(), "step.csv",
                                                    {"t_s", "volts", "counts", {}}, &perr);
    EXPECT_FALSE(named);
    EXPECT_NE(perr.find("step.csv:1: no column 'volts' in the header"), std::string::npos) << perr;
    const auto text = "time,u\n0,1\n1,2\n";
    EXPECT_FALSE(piezo::ident::parseRecordCsv(text, "other.csv", {}, &perr));
    EXPECT_NE(perr.find("other.csv:1: no column 't' (nor 't_s') in the header (columns: time, u)"),
              std::string::npos)
        << perr;

    const QJsonObject meta = readJson(written[1]);
    EXPECT_EQ(meta.value(QStringLiteral("csv")).toString(), QStringLiteral("step.csv"));
    EXPECT_EQ(meta.value(QStringLiteral("channel")).toInt(), 1);
    EXPECT_EQ(meta.value(QStringLiteral("samples")).toInt(), 301);
    const QJsonObject run = meta.value(QStringLiteral("run")).toObject();
    EXPECT_EQ(run.value(QStringLiteral("device_idn")).toString(),
              QStringLiteral("PIEZODESK,PC104-SIM,SIM0001,0.1.0"));
    EXPECT_EQ(run.value(QStringLiteral("software_version")).toString(),
              QStringLiteral(PIEZODESK_VERSION));
    EXPECT_EQ(run.value(QStringLiteral("status")).toString(), QStringLiteral("completed"));
    EXPECT_EQ(
        run.value(QStringLiteral("parameters")).toObject().value(QStringLiteral("to_V")).toDouble(),
        20.0);
    const QJsonObject cal = meta.value(QStringLiteral("channel_calibration")).toObject();
    EXPECT_EQ(cal.value(QStringLiteral("nm_per_count")).toDouble(), 0.25);
    EXPECT_EQ(cal.value(QStringLiteral("calibrations"))
                  .toObject()
                  .value(QStringLiteral("zero"))
                  .toObject()
                  .value(QStringLiteral("values"))
                  .toObject()
                  .value(QStringLiteral("zero_nm"))
                  .toDouble(),
              658.65);
    const QJsonArray columns = meta.value(QStringLiteral("columns")).toArray();
    ASSERT_EQ(columns.size(), 7);
    EXPECT_EQ(columns[0].toObject().value(QStringLiteral("unit")).toString(), QStringLiteral("s"));
}

TEST_F(ExportTest, SeveralChannelsGiveOneFilePerChannel) {
    QStringList written;
    QString err;
    ASSERT_TRUE(
        exportRunCsv(store_, run_, dir_.filePath(QStringLiteral("r.csv")), 0, &written, &err))
        << str(err);
    QStringList names;
    for (const QString& f : written)
        names << QFileInfo(f).fileName();
    EXPECT_EQ(names, (QStringList{QStringLiteral("r-ch1.csv"), QStringLiteral("r-ch1.meta.json"),
                                  QStringLiteral("r-ch3.csv"), QStringLiteral("r-ch3.meta.json")}));
    EXPECT_EQ(readFile(written[2]).count("\r\n"), 51);

    EXPECT_FALSE(
        exportRunCsv(store_, run_, dir_.filePath(QStringLiteral("r5.csv")), 5, nullptr, &err));
    EXPECT_EQ(err, QStringLiteral("run %1 has no samples of channel 5 (channels: 1, 3)").arg(run_));
    EXPECT_FALSE(
        exportRunCsv(store_, 999, dir_.filePath(QStringLiteral("r.csv")), 0, nullptr, &err));
    EXPECT_NE(err.indexOf(QStringLiteral("no run 999")), -1);

    // A run without samples still gives its header and its metadata.
    written.clear();
    ASSERT_TRUE(
        exportRunCsv(store_, empty_, dir_.filePath(QStringLiteral("e.csv")), 0, &written, &err));
    EXPECT_EQ(readFile(written[0]), QByteArray(kSampleCsvHeader) + "\r\n");
}

TEST_F(ExportTest, RunJsonHasModelsTrialsAndEvents) {
    const QString out = dir_.filePath(QStringLiteral("run.json"));
    QString err;
    ASSERT_TRUE(exportRunJson(store_, run_, out, &err)) << str(err);
    const QJsonObject doc = readJson(out);
    EXPECT_EQ(doc.value(QStringLiteral("format")).toString(), QStringLiteral("piezodesk-run"));
    EXPECT_EQ(doc.value(QStringLiteral("run")).toObject().value(QStringLiteral("id")).toInt(),
              run_);
    const QJsonArray models = doc.value(QStringLiteral("models")).toArray();
    ASSERT_EQ(models.size(), 1);
    EXPECT_EQ(models[0].toObject().value(QStringLiteral("model")).toObject(),
              (QJsonObject{{QStringLiteral("poles"), 2}}));
    const QJsonArray trials = doc.value(QStringLiteral("pid_trials")).toArray();
    ASSERT_EQ(trials.size(), 1);
    EXPECT_EQ(trials[0]
                  .toObject()
                  .value(QStringLiteral("gains"))
                  .toObject()
                  .value(QStringLiteral("ki"))
                  .toDouble(),
              90.0);
    EXPECT_EQ(trials[0]
                  .toObject()
                  .value(QStringLiteral("measured"))
                  .toObject()
                  .value(QStringLiteral("iae"))
                  .toDouble(),
              0.6);
    EXPECT_EQ(doc.value(QStringLiteral("events")).toArray().size(), 1);
    EXPECT_EQ(doc.value(QStringLiteral("calibrations")).toArray().size(), 1);
    const QJsonArray samples = doc.value(QStringLiteral("samples")).toArray();
    ASSERT_EQ(samples.size(), 2);
    EXPECT_EQ(samples[1].toObject().value(QStringLiteral("count")).toInt(), 50);
}

TEST_F(ExportTest, WholeSessionIsAFolderOfThoseFiles) {
    const QString folder = dir_.filePath(QStringLiteral("export/session-1"));
    QStringList written;
    QString err;
    ASSERT_TRUE(exportSession(store_, folder, &written, &err)) << str(err);
    QStringList expected{QStringLiteral("run-%1.json").arg(run_),
                         QStringLiteral("run-%1-ch1.csv").arg(run_),
                         QStringLiteral("run-%1-ch1.meta.json").arg(run_),
                         QStringLiteral("run-%1-ch3.csv").arg(run_),
                         QStringLiteral("run-%1-ch3.meta.json").arg(run_),
                         QStringLiteral("run-%1.json").arg(empty_),
                         QStringLiteral("session.json")};
    QStringList names;
    for (const QString& f : written) {
        names << QFileInfo(f).fileName();
        EXPECT_TRUE(QFileInfo::exists(f)) << str(f);
    }
    EXPECT_EQ(names, expected);
    const QJsonObject session = readJson(QDir(folder).filePath(QStringLiteral("session.json")));
    EXPECT_EQ(session.value(QStringLiteral("format")).toString(),
              QStringLiteral("piezodesk-session"));
    const QJsonArray runs = session.value(QStringLiteral("runs")).toArray();
    ASSERT_EQ(runs.size(), 2);
    EXPECT_EQ(runs[0].toObject().value(QStringLiteral("files")).toArray().size(), 5);
    EXPECT_EQ(runs[1].toObject().value(QStringLiteral("status")).toString(),
              QStringLiteral("running"));
    EXPECT_EQ(session.value(QStringLiteral("channels")).toArray().size(), 1);
    EXPECT_EQ(session.value(QStringLiteral("events")).toArray().size(), 1);
}

TEST_F(ExportTest, UnwritablePathsFailWithTheirName) {
    const QString file = dir_.filePath(QStringLiteral("plain-file"));
    writeFile(file, "x");
    QString err;
    const QString inside = file + QStringLiteral("/out.csv");  // a file cannot hold files
    EXPECT_FALSE(exportRunCsv(store_, run_, inside, 1, nullptr, &err));
    EXPECT_TRUE(err.startsWith(inside + QStringLiteral(": cannot be written"))) << str(err);
    EXPECT_FALSE(exportRunJson(store_, run_, file + QStringLiteral("/r.json"), &err));
    EXPECT_TRUE(err.contains(QStringLiteral("cannot be written"))) << str(err);
    EXPECT_FALSE(exportSession(store_, file + QStringLiteral("/folder"), nullptr, &err));
    EXPECT_EQ(err, file + QStringLiteral("/folder: cannot create the folder"));
    EXPECT_EQ(readFile(file), QByteArray("x"));
}

// Import of CSV step data.
class ImportTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(store_.open(dir_.filePath(QStringLiteral("s.sqlite")))); }
    QString csv(const QByteArray& text) {
        const QString path = dir_.filePath(QStringLiteral("in%1.csv").arg(++files_));
        writeFile(path, text);
        return path;
    }
    QTemporaryDir dir_;
    SessionStore store_;
    int files_ = 0;
};

TEST_F(ImportTest, StepDataBecomesACompletedRunThatIdentifyCanReadBack) {
    QByteArray text = "# recorded by another tool\nt;u;y;note\n";
    for (int k = 0; k < 500; ++k)
        text += QByteArray::number(k * 0.01, 'g', 17) + ';' + (k < 100 ? "10" : "20") + ';' +
                QByteArray::number(std::sin(k * 0.37) + k * 0.0001, 'g', 17) + ";ok\n";
    const QString in = csv(text);
    QString err;
    const auto id = importStepCsv(store_, in, {}, &err);
    ASSERT_TRUE(id) << str(err);
    const auto run = store_.run(*id);
    EXPECT_EQ(run->status, RunStatus::Completed);
    EXPECT_EQ(run->type, QStringLiteral("step"));
    EXPECT_EQ(run->parameters.value(QStringLiteral("rows")).toInt(), 500);
    EXPECT_EQ(run->parameters.value(QStringLiteral("source")).toString(),
              QFileInfo(in).absoluteFilePath());
    const auto samples = store_.samples(*id);
    ASSERT_EQ(samples.size(), 500u);
    EXPECT_EQ(samples[150].volts, 20.0);
    EXPECT_FALSE(samples[150].dacCode);
    EXPECT_FALSE(samples[150].counts);

    // Exported, the run is a record `piezoctl identify` reads with --t-col/--u-col/--y-col.
    const QString out = dir_.filePath(QStringLiteral("step.csv"));
    ASSERT_TRUE(exportRunCsv(store_, *id, out, 0, nullptr, &err)) << str(err);
    std::string ierr;
    const auto record = piezo::ident::loadRecordCsv(out.toStdString(),
                                                    {"t_s", "volts_V", "position_nm", {}}, &ierr);
    ASSERT_TRUE(record) << ierr;
    ASSERT_EQ(record->u.size(), 500);
    EXPECT_NEAR(record->ts, 0.01, 1e-12);
    for (int k = 0; k < 500; ++k)
        ASSERT_TRUE(sameBits(record->y(k), std::sin(k * 0.37) + k * 0.0001)) << k;
}

TEST_F(ImportTest, DacCodesAndCountsAreConvertedWithTheChannelCalibration) {
    ASSERT_TRUE(store_.setChannel({2, QStringLiteral("Y"), 0.25, {}, {}}));
    StepImportOptions options;
    options.input = StepImportOptions::Input::DacCode;
    options.output = StepImportOptions::Output::Counts;
    options.channel = 2;
    options.ts = 0.01;
    options.uColumn = QStringLiteral("dac");
    options.yColumn = QStringLiteral("counts");
    QString err;
    const auto id =
        importStepCsv(store_, csv("dac,counts\n15322,2634\n44927,57220\n"), options, &err);
    ASSERT_TRUE(id) << str(err);
    const auto s = store_.samples(*id);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[1].channel, 2);
    EXPECT_EQ(s[1].t, 0.01);
    EXPECT_EQ(s[1].dacCode, 44927);
    EXPECT_EQ(s[1].volts, piezo::firmware::codeToVolts(44927));
    EXPECT_EQ(s[1].counts, 57220);
    EXPECT_EQ(s[1].positionNm, 57220 * 0.25);
}

// A run's CSV export imports as it is (piezoctl import without column options): its
// t_s, dac_code and counts, in codes and counts.
TEST_F(ImportTest, AnExportImportsAsItIsInCodesAndCounts) {
    QString err;
    const auto first = importStepCsv(
        store_, csv("t,u,y\n0,0,3400\n0.01,26214,3410\n0.02,26214,9000\n"),
        [] {
            StepImportOptions o;
            o.input = StepImportOptions::Input::DacCode;
            o.output = StepImportOptions::Output::Counts;
            return o;
        }(),
        &err);
    ASSERT_TRUE(first) << str(err);
    const QString exported = dir_.filePath(QStringLiteral("run.csv"));
    ASSERT_TRUE(exportRunCsv(store_, *first, exported, 0, nullptr, &err)) << str(err);
    StepImportOptions o;
    o.readExport = true;
    const auto second = importStepCsv(store_, exported, o, &err);
    ASSERT_TRUE(second) << str(err);
    const auto a = store_.samples(*first), b = store_.samples(*second);
    ASSERT_EQ(b.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(b[k].t, a[k].t);
        EXPECT_EQ(b[k].dacCode, a[k].dacCode);
        EXPECT_EQ(b[k].counts, a[k].counts);
    }
    const QJsonObject p = store_.run(*second)->parameters;
    EXPECT_EQ(p[QStringLiteral("input_unit")].toString(), QStringLiteral("dac_code"));
    EXPECT_EQ(p[QStringLiteral("columns")].toObject()[QStringLiteral("y")].toString(),
              QStringLiteral("counts"));
    // Without readExport the default names are asked for, and the message names them.
    EXPECT_FALSE(importStepCsv(store_, exported, {}, &err));
    EXPECT_NE(err.indexOf(QStringLiteral("no column 't'")), -1) << str(err);
}

TEST_F(ImportTest, BadFilesAreRefusedWithFileLineAndColumnAndStoreNothing) {
    QString err;
    EXPECT_FALSE(importStepCsv(store_, csv("t,u,y\n0,1,2\n0.02,1,2\n0.01,1,2\n"), {}, &err));
    EXPECT_TRUE(
        err.endsWith(QStringLiteral("in1.csv:4: column 't': time 0.01 is not after the "
                                    "previous row's 0.02 (time must increase)")))
        << str(err);
    EXPECT_FALSE(importStepCsv(store_, csv("t,u\n0,1\n"), {}, &err));
    EXPECT_NE(err.indexOf(QStringLiteral("no column 'y'")), -1) << str(err);
    EXPECT_FALSE(importStepCsv(store_, csv("t,u,y\n0,1,2\n0.1,abc,2\n"), {}, &err));
    EXPECT_NE(err.indexOf(QStringLiteral("in3.csv:3: column 'u' (2nd): 'abc' is not a number")), -1)
        << str(err);
    EXPECT_FALSE(importStepCsv(store_, csv("t,u,y\n0,1,2\n"), {}, &err));
    EXPECT_NE(err.indexOf(QStringLiteral("at least 2")), -1) << str(err);
    StepImportOptions codes;
    codes.input = StepImportOptions::Input::DacCode;
    EXPECT_FALSE(importStepCsv(store_, csv("t,u,y\n0,1,2\n0.1,70000,2\n"), codes, &err));
    EXPECT_NE(err.indexOf(QStringLiteral("in5.csv:3: column 'u': 70000 is not a DAC code")), -1)
        << str(err);
    EXPECT_FALSE(importStepCsv(store_, dir_.filePath(QStringLiteral("missing.csv")), {}, &err));
    EXPECT_NE(err.indexOf(QStringLiteral("cannot be read")), -1) << str(err);
    EXPECT_TRUE(store_.runs().empty());
}

}  // namespace

// piezoctl simulate-pid and tune, and the option layer every command shares, run as a
// process the way scripts use them.
#include "support/paper_models.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace {

const QString kEq1 = QString::fromLatin1(piezo::test::kEq1Text);

struct Result {
    int code = -1;
    QByteArray out, err;
};

Result piezoctl(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezoctl/piezoctl"), args);
    Result r;
    if (!p.waitForFinished(120000))
        return r;
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

QJsonObject json(const Result& r) {
    return QJsonDocument::fromJson(r.out).object();
}

const char* const kMetricKeys[] = {"rise_time_s",
                                   "overshoot_percent",
                                   "undershoot_percent",
                                   "settling_time_s",
                                   "steady_state_error",
                                   "iae",
                                   "ise",
                                   "itae",
                                   "peak_u",
                                   "gain_margin_db",
                                   "phase_margin_deg",
                                   "crossover_rad_s",
                                   "ms",
                                   "stable"};

}  // namespace

TEST(PiezoctlSimulatePid, PaperGainsOnEq1AsJson) {
    const Result r =
        piezoctl({"simulate-pid", "--model", kEq1, "--kp", "0.25", "--ki", "0.005", "--kd", "1"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = json(r);
    for (const char* key : kMetricKeys)
        EXPECT_TRUE(o.contains(QLatin1String(key))) << key;
    EXPECT_EQ(o.size(), 14);
    EXPECT_TRUE(o.value("stable").toBool());
    EXPECT_NEAR(o.value("overshoot_percent").toDouble(), 2.2, 0.3);
    EXPECT_NEAR(o.value("settling_time_s").toDouble(), 517, 10);
    EXPECT_NEAR(o.value("ms").toDouble(), 1.83, 0.01);
}

TEST(PiezoctlSimulatePid, CsvHasTheFourColumns) {
    const Result r = piezoctl({"simulate-pid", "--model", kEq1, "--kp", "0.25", "--ki", "0.005",
                               "--kd", "1", "--ts", "1", "--duration", "100", "--format", "csv"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    ASSERT_EQ(lines.size(), 102);
    EXPECT_EQ(lines[0], "t,r,y,u");
    EXPECT_EQ(lines[1].split(',').size(), 4);
    EXPECT_EQ(lines[101].split(',')[0], "100");
}

TEST(PiezoctlSimulatePid, ReadsTheRecommendedModelOfIdentifysJson) {
    QTemporaryDir dir;
    const QString path = dir.filePath("identify.json");
    QJsonObject wrong{{"poles", 1},
                      {"zeros", 0},
                      {"num", QJsonArray{0.0499}},
                      {"den", QJsonArray{1, 0.0373}},
                      {"delay_s", 0.0}};
    QJsonObject chosen{{"poles", 2},
                       {"zeros", 1},
                       {"num", QJsonArray{-0.024, 5.7117e-4}},
                       {"den", QJsonArray{1, 0.0277, 4.3183e-4}},
                       {"delay_s", 0.0}};
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QJsonDocument(QJsonObject{{"samples", 1000},
                                      {"ts", 0.01},
                                      {"recommended", 1},
                                      {"models", QJsonArray{wrong, chosen}}})
                .toJson());
    f.close();
    const QStringList gains{"--kp", "0.25", "--ki", "0.005", "--kd", "1"};
    const Result fromFile = piezoctl(QStringList{"simulate-pid", "--model", path} + gains);
    const Result fromText = piezoctl(QStringList{"simulate-pid", "--model", kEq1} + gains);
    ASSERT_EQ(fromFile.code, 0) << fromFile.err.toStdString();
    EXPECT_EQ(fromFile.out, fromText.out);
}

TEST(PiezoctlSimulatePid, BadModelsAndGainsExitWithTwoAndSayWhy) {
    const QStringList gains{"--kp", "1", "--ki", "0.1", "--kd", "0"};
    for (const QString& model :
         {QStringLiteral("a,b/1,2"), QStringLiteral("1,2,3/1,2"), QStringLiteral("1/"),
          QStringLiteral("1,1/1,1"), QStringLiteral("missing.json")}) {
        const Result r = piezoctl(QStringList{"simulate-pid", "--model", model} + gains);
        EXPECT_EQ(r.code, 2) << model.toStdString();
        EXPECT_TRUE(r.err.contains("bad model")) << r.err.toStdString();
        EXPECT_TRUE(r.out.isEmpty());
    }
    const QList<QStringList> badGains{{"--kp", "abc", "--ki", "0", "--kd", "0"},
                                      {"--kp", "-1", "--ki", "0", "--kd", "0"},
                                      {"--kp", "1", "--ki", "nan", "--kd", "0"},
                                      {"--kp", "1", "--ki", "0", "--kd", "0", "--n", "0"},
                                      {"--kp", "1", "--ki", "0"}};
    for (const QStringList& g : badGains) {
        const Result r = piezoctl(QStringList{"simulate-pid", "--model", kEq1} + g);
        EXPECT_EQ(r.code, 2) << g.join(' ').toStdString();
        EXPECT_FALSE(r.err.isEmpty());
    }
}

TEST(PiezoctlTune, ItaeMeetsTheTargetAndSimulatePidReproducesIt) {
    const Result r = piezoctl({"tune", "--model", kEq1, "--method", "itae", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = json(r);
    for (const char* key : {"kp", "ki", "kd", "n"})
        EXPECT_TRUE(o.value(QLatin1String(key)).isDouble()) << key;
    for (const char* key : kMetricKeys)
        EXPECT_TRUE(o.contains(QLatin1String(key))) << key;
    EXPECT_LE(o.value("settling_time_s").toDouble(), 345);
    EXPECT_LE(o.value("overshoot_percent").toDouble(), 5);
    EXPECT_LE(o.value("ms").toDouble(), 1.83);
    EXPECT_LE(o.value("undershoot_percent").toDouble(), 10.2);  // the default bound
    auto arg = [&](const char* k) {
        return QString::number(o.value(QLatin1String(k)).toDouble(), 'g', 17);
    };
    const Result sim = piezoctl({"simulate-pid", "--model", kEq1, "--kp", arg("kp"), "--ki",
                                 arg("ki"), "--kd", arg("kd"), "--n", arg("n")});
    ASSERT_EQ(sim.code, 0) << sim.err.toStdString();
    EXPECT_NEAR(json(sim).value("settling_time_s").toDouble(),
                o.value("settling_time_s").toDouble(), 1e-6);
}

TEST(PiezoctlTune, NoneLiftsTheUndershootBound) {
    const Result r = piezoctl({"tune", "--model", kEq1, "--method", "itae", "--max-undershoot",
                               "none", "--max-ms", "1.8", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_GT(json(r).value("undershoot_percent").toDouble(), 30);
    EXPECT_LT(json(r).value("settling_time_s").toDouble(), 200);
}

TEST(PiezoctlTune, BadInputExitsWithTwo) {
    EXPECT_EQ(piezoctl({"tune", "--model", kEq1, "--method", "magic"}).code, 2);
    EXPECT_EQ(piezoctl({"tune", "--model", "1/0,1", "--method", "pm"}).code, 2);
    EXPECT_EQ(piezoctl({"tune", "--model", kEq1, "--method", "pm", "--max-ms", "x"}).code, 2);
    EXPECT_EQ(piezoctl({"tune", "--model", kEq1, "--method", "pm", "--max-ms", "1"}).code, 2);
    EXPECT_EQ(
        piezoctl({"tune", "--model", kEq1, "--method", "itae", "--max-undershoot", "-1"}).code, 2);
    const Result paper = piezoctl({"tune", "--model", kEq1, "--method", "paper"});
    EXPECT_EQ(paper.code, 0);
    EXPECT_TRUE(paper.out.contains("kp                  0.25")) << paper.out.toStdString();
}

// tune --method 2dof: the feedback and the reference path in JSON, the RHP-zero limit,
// and simulate-pid given the same path reproduces the prediction; csv is t,r,y,u.
TEST(PiezoctlTune, TwoDofReportsItsReferencePathAndTheLimitAndSimulatePidReproducesIt) {
    const Result r = piezoctl({"tune", "--model", kEq1, "--method", "2dof", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = json(r);
    EXPECT_EQ(o.value("method").toString(), "2dof");
    for (const char* key :
         {"kp", "ki", "kd", "n", "b", "c", "setpoint_filter", "feedforward_filter", "impulses",
          "limit_settling_time_s", "rhp_zero_rad_s", "disturbance_peak_percent",
          "disturbance_recovery_s", "disturbance_iae"})
        EXPECT_TRUE(o.contains(QLatin1String(key))) << key;
    const double settle = o.value("settling_time_s").toDouble();
    EXPECT_LE(settle, 150.0);
    EXPECT_GE(settle, o.value("limit_settling_time_s").toDouble());
    EXPECT_NEAR(o.value("limit_settling_time_s").toDouble(), 100.7, 1.0);
    QStringList impulses;
    for (const QJsonValue& v : o.value("impulses").toArray())
        impulses << QString::number(v.toArray().at(0).toDouble(), 'g', 17) + ":" +
                        QString::number(v.toArray().at(1).toDouble(), 'g', 17);
    auto g = [&](const char* k) { return QString::number(o.value(k).toDouble(), 'g', 17); };
    const Result s = piezoctl(
        {"simulate-pid", "--model", kEq1, "--kp", g("kp"), "--ki", g("ki"), "--kd", g("kd"), "--n",
         g("n"), "--setpoint-filter", o.value("setpoint_filter").toString(), "--feedforward-filter",
         o.value("feedforward_filter").toString(), "--impulses", impulses.join(',')});
    ASSERT_EQ(s.code, 0) << s.err.toStdString();
    const QJsonObject so = json(s);
    EXPECT_NEAR(so.value("settling_time_s").toDouble(), settle, 0.05);
    EXPECT_NEAR(so.value("undershoot_percent").toDouble(), o.value("undershoot_percent").toDouble(),
                1e-6);
    // Without the reference path the same feedback is a slow, kicking 1-DOF loop.
    const Result oneDof = piezoctl({"simulate-pid", "--model", kEq1, "--kp", g("kp"), "--ki",
                                    g("ki"), "--kd", g("kd"), "--n", g("n")});
    EXPECT_GT(json(oneDof).value("undershoot_percent").toDouble(), 20.0);
    // A path that does not sum to 1 is refused.
    const Result bad = piezoctl({"simulate-pid", "--model", kEq1, "--kp", "0.2", "--ki", "0.005",
                                 "--kd", "1", "--setpoint-filter", "1/1,1", "--feedforward-filter",
                                 "0.5/1", "--impulses", "0:0.5"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_TRUE(bad.err.contains("sum to 1")) << bad.err.toStdString();
    const Result csv = piezoctl({"tune", "--model", kEq1, "--method", "paper", "--format", "csv"});
    ASSERT_EQ(csv.code, 0);
    EXPECT_TRUE(csv.out.startsWith("t,r,y,u\n"));
    EXPECT_GT(csv.out.count('\n'), 1000);
}

// Issue 22: `tune --method 2dof --rest-output 0 --step 10000` on eq. (1) prints the
// headroom and a design whose simulated input stays within 0..65535; simulate-pid with the
// same range and the design's gains and path reproduces it, and the paper's gains on the
// same step saturate.
TEST(PiezoctlTune, RestOutputAndStepPutTheDesignInsideTheDacRange) {
    const QStringList range{"--rest-output", "0", "--step", "10000"};
    const Result text = piezoctl(QStringList{"tune", "--model", kEq1, "--method", "2dof"} + range);
    ASSERT_EQ(text.code, 0) << text.err.toStdString();
    EXPECT_TRUE(
        text.out.contains("headroom            65535 codes above, 0 below the rest "
                          "output 0 codes"))
        << text.out.toStdString();
    EXPECT_TRUE(text.out.contains("saturates           no")) << text.out.toStdString();
    const Result r = piezoctl(
        QStringList{"tune", "--model", kEq1, "--method", "2dof", "--format", "json"} + range);
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = json(r);
    EXPECT_EQ(o.value("saturates").toBool(true), false);
    EXPECT_EQ(o.value("headroom_above_codes").toDouble(), 65535);
    EXPECT_EQ(o.value("headroom_below_codes").toDouble(), 0);
    EXPECT_GE(o.value("input_min_codes").toDouble(), 0);
    EXPECT_LE(o.value("input_max_codes").toDouble(), 65535);
    EXPECT_LE(o.value("settling_time_s").toDouble(), 1.2 * 122);
    QStringList impulses;
    for (const QJsonValue& v : o.value("impulses").toArray())
        impulses << QString::number(v.toArray().at(0).toDouble(), 'g', 17) + ":" +
                        QString::number(v.toArray().at(1).toDouble(), 'g', 17);
    auto g = [&](const char* k) { return QString::number(o.value(k).toDouble(), 'g', 17); };
    const Result s = piezoctl(
        QStringList{"simulate-pid", "--model", kEq1, "--kp", g("kp"), "--ki", g("ki"), "--kd",
                    g("kd"), "--n", g("n"), "--setpoint-filter",
                    o.value("setpoint_filter").toString(), "--feedforward-filter",
                    o.value("feedforward_filter").toString(), "--impulses", impulses.join(',')} +
        range);
    ASSERT_EQ(s.code, 0) << s.err.toStdString();
    const QJsonObject so = json(s);
    EXPECT_EQ(so.value("saturates").toBool(true), false);
    EXPECT_NEAR(so.value("settling_time_s").toDouble(), o.value("settling_time_s").toDouble(), 0.5);
    EXPECT_GE(so.value("input_min_codes").toDouble(), 0);
    EXPECT_LE(so.value("input_max_codes").toDouble(), 65535);
    const Result paper = piezoctl(
        QStringList{"simulate-pid", "--model", kEq1, "--kp", "0.25", "--ki", "0.005", "--kd", "1"} +
        range);
    ASSERT_EQ(paper.code, 0) << paper.err.toStdString();
    EXPECT_EQ(json(paper).value("saturates").toBool(false), true);
    EXPECT_EQ(json(paper).value("input_max_codes").toDouble(), 65535);
    // Refused, naming the option.
    const Result both = piezoctl(QStringList{"simulate-pid", "--model", kEq1, "--kp", "0.25",
                                             "--ki", "0.005", "--kd", "1", "--setpoint", "2"} +
                                 range);
    EXPECT_EQ(both.code, 2);
    EXPECT_TRUE(both.err.contains("--setpoint")) << both.err.toStdString();
    const Result stepAlone =
        piezoctl({"tune", "--model", kEq1, "--method", "pm", "--step", "10000"});
    EXPECT_EQ(stepAlone.code, 2);
    EXPECT_TRUE(stepAlone.err.contains("--rest-output")) << stepAlone.err.toStdString();
    const Result high =
        piezoctl({"tune", "--model", kEq1, "--method", "pm", "--rest-output", "151"});
    EXPECT_EQ(high.code, 2);
    EXPECT_TRUE(high.err.contains("0..150 V")) << high.err.toStdString();
    const Result far = piezoctl(
        {"tune", "--model", kEq1, "--method", "2dof", "--rest-output", "100", "--step", "14000"});
    EXPECT_EQ(far.code, 1);
    EXPECT_TRUE(far.err.contains("final input")) << far.err.toStdString();
}

// One option layer for every command (app/piezoctl/cli_options.h): --help and -h print the
// command's usage and exit 0; an unknown option, a missing value, an option given twice or a
// flag given a value is one line naming the option and exit 2, before any device is opened.
TEST(PiezoctlOptions, EveryCommandHasHelpAndNamesABadOption) {
    const char* const commands[] = {"coarse",   "compensate",   "config", "export", "fit-static",
                                    "identify", "import",       "move",   "run",    "runs",
                                    "scpi",     "simulate-pid", "tune"};
    for (const char* c : commands) {
        const QString command = QString::fromLatin1(c);
        for (const char* help : {"--help", "-h"}) {
            const Result r = piezoctl({command, QString::fromLatin1(help)});
            EXPECT_EQ(r.code, 0) << c << " " << help;
            EXPECT_TRUE(r.out.startsWith("usage: piezoctl " + QByteArray(c) + " "))
                << c << ": " << r.out.left(80).toStdString();
        }
        const Result unknown = piezoctl({command, "--no-such-option", "1"});
        EXPECT_EQ(unknown.code, 2) << c;
        EXPECT_EQ(unknown.err,
                  "piezoctl " + QByteArray(c) + ": unknown option '--no-such-option'\n")
            << unknown.err.toStdString();
        EXPECT_TRUE(unknown.out.isEmpty()) << c;
    }
    const struct {
        QStringList args;
        const char* says;
    } bad[] = {
        {{"runs", "--db"}, "piezoctl runs: option '--db' needs a value\n"},
        {{"runs", "--db", "a", "--db", "b"}, "piezoctl runs: option '--db' given twice\n"},
        {{"identify", "--input", "a.csv", "--stable=yes"},
         "piezoctl identify: option '--stable' takes no value\n"},
        {{"export", "--db", "a", "stray"},
         "piezoctl export: unexpected argument 'stray' (options are --name value)\n"},
        {{"move", "--channel", "1", "--to", "5", "--timeout", "soon"},
         "piezoctl move: --timeout 'soon' is not a number in s\n"},
    };
    for (const auto& b : bad) {
        const Result r = piezoctl(b.args);
        EXPECT_EQ(r.code, 2) << b.args.join(' ').toStdString();
        EXPECT_EQ(r.err, QByteArray(b.says)) << r.err.toStdString();
    }
    // --name=value is read as --name value, and -name as --name (as QCommandLineParser did).
    const Result equals = piezoctl({"runs", "--db=/nonexistent/x.db"});
    EXPECT_EQ(equals.code, 2);
    EXPECT_TRUE(equals.err.contains("/nonexistent/x.db")) << equals.err.toStdString();
    const Result dash = piezoctl({"runs", "-db", "/nonexistent/x.db"});
    EXPECT_EQ(dash.code, 2);
    EXPECT_TRUE(dash.err.contains("/nonexistent/x.db")) << dash.err.toStdString();
}

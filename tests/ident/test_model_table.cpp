// The model table: structure lists, the paper's recommendation rule, parallel runs with
// progress and cancellation, validation, and the JSON schema of issue 4.
#include "ident/model_table.h"
#include "ident/table_io.h"
#include "ident_test_data.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <sstream>

using namespace piezo::ident;
using piezo::ident::testing::addNoise;
using piezo::ident::testing::paperRows;
using piezo::ident::testing::paperStep;

namespace {

// A table whose figures are TABLE I's own fit rates.
ModelTable paperFigureTable() {
    ModelTable t;
    t.samples = 30000;
    t.ts = 0.01;
    for (const auto& row : paperRows()) {
        IdentifiedModel m;
        m.structure = row.structure;
        m.model = row.model;
        m.figures.fitPercent = row.fitPercent;
        m.figures.aicc = -row.fitPercent;
        m.stable = row.model.isStable();
        m.minimumPhase = row.model.isMinimumPhase();
        t.models.push_back(m);
    }
    return t;
}

TransferFunction chosenModel() {
    return paperRows().at(2).model;
}

// 1 - R² = (1 - fit)², both in percent.
double relationGap(double fitPercent, double r2Percent) {
    const double miss = 1.0 - fitPercent / 100.0;
    return std::fabs((1.0 - r2Percent / 100.0) - miss * miss);
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        out.push_back(l);
    return out;
}

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string c; std::getline(in, c, ',');)
        out.push_back(c);
    return out;
}

int column(const std::vector<std::string>& header, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

}  // namespace

TEST(IdentStructures, PresetsAndLists) {
    const auto paper = paperStructures();
    ASSERT_EQ(paper.size(), 9u);
    const auto rows = paperRows();
    for (std::size_t i = 0; i < paper.size(); ++i)
        EXPECT_EQ(paper[i], rows[i].structure) << i;
    EXPECT_EQ(allStructures(4).size(), 20u);
    std::string err;
    const auto list = parseStructures("2:1,3:2:d", &err);
    ASSERT_TRUE(list) << err;
    ASSERT_EQ(list->size(), 2u);
    EXPECT_EQ((*list)[0], (Structure{2, 1, false}));
    EXPECT_EQ((*list)[1], (Structure{3, 2, true}));
    EXPECT_EQ((*list)[1].label(), "3p2z+d");
    EXPECT_EQ((*list)[1].spec(), "3:2:d");
    for (const char* bad : {"", "2:2", "x", "2:1:q", "7:0", "2:1,2:1", "2", "2:1,"}) {
        EXPECT_FALSE(parseStructures(bad, &err)) << bad;
        EXPECT_FALSE(err.empty()) << bad;
    }
}

// The paper chose 2p1z (90.35%) over 3p2z (93.4%) as simpler and good enough.
TEST(IdentRanking, PaperFiguresRecommendSecondOrderOneZero) {
    ModelTable t = paperFigureTable();
    rankTable(&t, 4.0);
    ASSERT_EQ(t.recommended, 2);
    EXPECT_EQ(t.models[2].structure.label(), "2p1z");
    EXPECT_NE(t.reason.find("3p2z"), std::string::npos) << t.reason;
    EXPECT_NE(t.reason.find("non-minimum-phase"), std::string::npos) << t.reason;
    EXPECT_EQ(t.byFit.front(), 7);  // 3p2z, 93.4%
    EXPECT_EQ(t.byFit.back(), 0);   // 1p0z, 84.39%
    // A tighter margin leaves only third-order models; the simplest of them wins.
    rankTable(&t, 2.0);
    EXPECT_EQ(t.models[static_cast<std::size_t>(t.recommended)].structure.label(), "3p1z");
    // An unstable best model is flagged and never recommended.
    t.models[7].stable = false;
    rankTable(&t, 0.05);
    EXPECT_EQ(t.models[static_cast<std::size_t>(t.recommended)].structure.label(), "3p1z+d");
    EXPECT_NE(t.reason.find("unstable"), std::string::npos) << t.reason;
}

TEST(IdentTable, PaperPresetOnChosenModelRecommendsIt) {
    IdentData data = paperStep(chosenModel());
    data.y = addNoise(data.y, 30.0, 7);
    std::mutex m;
    std::vector<int> seen;
    TableOptions opt;
    opt.progress = [&](int done, int total, const Structure&) {
        std::lock_guard<std::mutex> lock(m);
        EXPECT_EQ(total, 9);
        seen.push_back(done);
    };
    const ModelTable t = identifyTable(data, paperStructures(), opt);
    ASSERT_EQ(t.models.size(), 9u);
    EXPECT_FALSE(t.cancelled);
    EXPECT_EQ(seen, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
    ASSERT_GE(t.recommended, 0);
    EXPECT_EQ(t.models[static_cast<std::size_t>(t.recommended)].structure.label(), "2p1z")
        << t.reason;
    for (std::size_t k = 1; k < t.byFit.size(); ++k)
        EXPECT_GE(t.models[static_cast<std::size_t>(t.byFit[k - 1])].figures.fitPercent,
                  t.models[static_cast<std::size_t>(t.byFit[k])].figures.fitPercent);
    // The simpler structures cannot describe the dip of the right-half-plane zero.
    EXPECT_LT(t.models[0].figures.fitPercent, t.models[2].figures.fitPercent - 5.0);
    EXPECT_FALSE(t.models[2].minimumPhase);
    EXPECT_TRUE(t.models[2].stable);
    const std::string text = tableToText(t);
    EXPECT_NE(text.find("G(s)"), std::string::npos);
    EXPECT_NE(text.find("recommended"), std::string::npos);
    EXPECT_NE(text.find(t.models[2].model.toString()), std::string::npos);
}

TEST(IdentTable, CancelStopsAfterTheRunningStructure) {
    const IdentData data = paperStep(chosenModel(), 5000);
    std::atomic<bool> cancel{false};
    TableOptions opt;
    opt.threads = 1;
    opt.estimation.cancel = &cancel;
    opt.progress = [&](int, int, const Structure&) { cancel = true; };
    const ModelTable t = identifyTable(data, paperStructures(), opt);
    EXPECT_TRUE(t.cancelled);
    EXPECT_EQ(t.models.size(), 1u);
    cancel = true;
    const ModelTable none = identifyTable(data, paperStructures(), opt);
    EXPECT_TRUE(none.cancelled);
    EXPECT_TRUE(none.models.empty());
}

TEST(IdentTable, RejectsTooFewSamplesBeforeStarting) {
    IdentData d;
    d.ts = 0.01;
    d.u = Eigen::VectorXd::LinSpaced(6, 0.0, 1.0);
    d.y = d.u;
    EXPECT_THROW(identifyTable(d, paperStructures()), std::invalid_argument);
}

// Fit on one step amplitude, score on another (the issue's validation example).
TEST(IdentTable, ValidationOnASecondStepTest) {
    const TransferFunction g = chosenModel();
    IdentData fitData = paperStep(g, 30000);
    fitData.y = addNoise(fitData.y, 30.0, 3);
    IdentData other = paperStep(g, 20000, 0.01, 20000.0, 30000.0);
    other.y = addNoise(other.y, 30.0, 4);
    ModelTable t = identifyTable(fitData, *parseStructures("1:0,2:1,3:2", nullptr));
    validateTable(&t, other);
    ASSERT_EQ(t.validation.size(), 3u);
    const double truthFit =
        computeFigures(other.y, paperStep(g, 20000, 0.01, 20000.0, 30000.0).y, 0).fitPercent;
    EXPECT_GT(t.validation[1].fitPercent, truthFit - 0.2);
    EXPECT_LT(t.validation[0].fitPercent, t.validation[1].fitPercent - 5.0);
    EXPECT_EQ(t.models[static_cast<std::size_t>(t.recommended)].structure.label(), "2p1z");
    EXPECT_NE(t.reason.find("validation"), std::string::npos);
}

TEST(IdentTableJson, ExactlyTheIssueSchemaAndRoundTrip) {
    const IdentData data = paperStep(chosenModel(), 8000);
    const ModelTable t = identifyTable(data, *parseStructures("2:1,3:0:d", nullptr));
    const QJsonObject root = tableToJson(t);
    const QStringList rootKeys = root.keys();
    // Issue 4's keys, and the recommendation's reason, criterion and rankings (so a stored
    // table reads back as it was ranked: the report prints them).
    EXPECT_EQ(QSet<QString>(rootKeys.begin(), rootKeys.end()),
              (QSet<QString>{"samples", "ts", "recommended", "models", "reason", "criterion",
                             "by_fit", "by_criterion"}));
    EXPECT_EQ(root.value("samples").toInt(), 8000);
    EXPECT_DOUBLE_EQ(root.value("ts").toDouble(), 0.01);
    const QJsonArray models = root.value("models").toArray();
    ASSERT_EQ(models.size(), 2);
    // Issue 4's keys, and issue 13's: the initial condition used (with its state when it
    // was estimated), the starts, d, and the residual analysis; the offset and the input at
    // rest, so a stored model simulates on its record.
    const QSet<QString> keys{"poles",
                             "offset",
                             "input_rest",
                             "zeros",
                             "delay",
                             "num",
                             "den",
                             "delay_s",
                             "fit_percent",
                             "r2_percent",
                             "mse",
                             "fpe",
                             "aic",
                             "bic",
                             "stable",
                             "dc_gain",
                             "pole_values",
                             "zero_values",
                             "param_std",
                             "ms",
                             "parameters",
                             "initial",
                             "starts",
                             "starts_converged",
                             "starts_at_best",
                             "residuals"};
    for (const auto& v : models) {
        const QJsonObject o = v.toObject();
        QSet<QString> expected = keys;
        if (o.value("initial").toString() == "estimate")
            expected.insert("initial_state");
        const QStringList k = o.keys();
        EXPECT_EQ(QSet<QString>(k.begin(), k.end()), expected);
        EXPECT_TRUE(
            QSet<QString>({"zero", "steady", "estimate"}).contains(o.value("initial").toString()));
        EXPECT_EQ(o.value("residuals").toObject().value("lags").toArray().size(), 26);
    }
    const QJsonObject m0 = models[0].toObject();
    EXPECT_EQ(m0.value("poles").toInt(), 2);
    EXPECT_EQ(m0.value("den").toArray().size(), 3);
    EXPECT_DOUBLE_EQ(m0.value("den").toArray()[0].toDouble(), 1.0);
    EXPECT_NEAR(m0.value("num").toArray()[0].toDouble(), -0.024, 1e-6);
    EXPECT_EQ(m0.value("pole_values").toArray().size(), 2);
    EXPECT_EQ(m0.value("pole_values").toArray()[0].toArray().size(), 2);
    EXPECT_EQ(m0.value("param_std").toArray().size(), 4);
    EXPECT_TRUE(models[1].toObject().value("delay").toBool());

    std::string err;
    const auto back = tableFromJson(QJsonDocument::fromJson(tableToJsonText(t)).object(), &err);
    ASSERT_TRUE(back) << err;
    ASSERT_EQ(back->models.size(), t.models.size());
    EXPECT_EQ(back->recommended, t.recommended);
    EXPECT_EQ(back->reason, t.reason);
    EXPECT_EQ(back->byFit, t.byFit);
    EXPECT_EQ(back->byCriterion, t.byCriterion);
    // Each criterion is written by its name and read back (one table prints and parses them).
    for (Criterion c : {Criterion::Aic, Criterion::Aicc, Criterion::Bic, Criterion::Fpe}) {
        ModelTable ranked = t;
        ranked.criterion = c;
        const auto read = tableFromJson(tableToJson(ranked), &err);
        ASSERT_TRUE(read) << err;
        EXPECT_EQ(read->criterion, c) << criterionName(c);
        EXPECT_EQ(parseCriterion(criterionName(c)), c);
    }
    EXPECT_FALSE(parseCriterion("aicc"));
    // A stored model simulates as the fitted one did (its offset and input at rest kept).
    for (std::size_t i = 0; i < t.models.size(); ++i)
        EXPECT_NEAR(
            (back->models[i].simulate(data.u, data.ts) - t.models[i].simulate(data.u, data.ts))
                .cwiseAbs()
                .maxCoeff(),
            0.0, 1e-6);
    for (std::size_t i = 0; i < t.models.size(); ++i) {
        EXPECT_EQ(back->models[i].model.num, t.models[i].model.num);
        EXPECT_EQ(back->models[i].model.den, t.models[i].model.den);
        EXPECT_EQ(back->models[i].figures.parameters, t.models[i].figures.parameters);
        EXPECT_NEAR(back->models[i].figures.aicc, t.models[i].figures.aicc, 1e-6);
        EXPECT_EQ(back->models[i].figures.r2Percent, t.models[i].figures.r2Percent);
        EXPECT_EQ(back->models[i].initial, t.models[i].initial);
        EXPECT_EQ(back->models[i].initialState, t.models[i].initialState);
        EXPECT_EQ(back->models[i].starts, t.models[i].starts);
        EXPECT_EQ(back->models[i].residuals.white, t.models[i].residuals.white);
        EXPECT_EQ(back->models[i].residuals.autocorrelation, t.models[i].residuals.autocorrelation);
    }
    // A file from before issue 13 (no "parameters", no "initial") still reads: d from AIC,
    // fitted at rest in steady state.
    QJsonObject old = root;
    QJsonArray oldModels = old.value("models").toArray();
    for (auto&& v : oldModels) {
        QJsonObject o = v.toObject();
        for (const char* key : {"parameters", "initial", "initial_state", "starts",
                                "starts_converged", "starts_at_best", "residuals", "r2_percent"})
            o.remove(QLatin1String(key));
        v = o;
    }
    old.insert("models", oldModels);
    const auto oldBack = tableFromJson(old, &err);
    ASSERT_TRUE(oldBack) << err;
    for (std::size_t i = 0; i < t.models.size(); ++i) {
        EXPECT_EQ(oldBack->models[i].figures.parameters, t.models[i].figures.parameters);
        EXPECT_EQ(oldBack->models[i].initial, InitialCondition::Steady);
        // No r2_percent (before issue 25): from the fit by the exact relation.
        EXPECT_NEAR(oldBack->models[i].figures.r2Percent, t.models[i].figures.r2Percent, 1e-9);
    }
    QJsonObject broken = root;
    QJsonArray ms = broken.value("models").toArray();
    QJsonObject bad = ms[1].toObject();
    bad.insert("den", QJsonArray{1.0});
    ms[1] = bad;
    broken.insert("models", ms);
    EXPECT_FALSE(tableFromJson(broken, &err));
    EXPECT_NE(err.find("Model 1"), std::string::npos) << err;
}

TEST(IdentTableCsv, OneLinePerModel) {
    const IdentData data = paperStep(chosenModel(), 6000);
    const ModelTable t = identifyTable(data, *parseStructures("1:0,2:1", nullptr));
    const std::string csv = tableToCsv(t);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
    EXPECT_EQ(csv.rfind("index,poles,zeros,delay,num,den,delay_s,fit_percent,r2_percent", 0), 0u);
}

// R² beside the fit on every row of a real identification (eq. (1)'s step at 20 dB): each
// figure is its definition on the model's own simulated output, and 1 - R² = (1 - fit)² on
// every row, in the table and in its JSON, CSV and text.
TEST(IdentTable, RSquaredBesideFitOnEveryRowOfARealTable) {
    IdentData data = paperStep(chosenModel(), 20000);
    data.y = addNoise(data.y, 20.0, 11);
    const ModelTable t = identifyTable(data, paperStructures());
    ASSERT_EQ(t.models.size(), 9u);
    const double sst = (data.y.array() - data.y.mean()).square().sum();
    for (const auto& m : t.models) {
        SCOPED_TRACE(m.structure.label());
        const double sse = (data.y - m.simulate(data.u, data.ts)).squaredNorm();
        EXPECT_NEAR(m.figures.fitPercent, 100.0 * (1.0 - std::sqrt(sse / sst)), 1e-7);
        EXPECT_NEAR(m.figures.r2Percent, 100.0 * (1.0 - sse / sst), 1e-7);
        EXPECT_LT(relationGap(m.figures.fitPercent, m.figures.r2Percent), 1e-12);
        EXPECT_GT(m.figures.r2Percent, m.figures.fitPercent);
    }

    // JSON: r2_percent on every model.
    const QJsonArray models = tableToJson(t).value("models").toArray();
    ASSERT_EQ(models.size(), 9);
    for (int i = 0; i < models.size(); ++i) {
        const QJsonObject o = models[i].toObject();
        ASSERT_TRUE(o.value("r2_percent").isDouble()) << "model " << i;
        EXPECT_EQ(o.value("r2_percent").toDouble(), t.models[std::size_t(i)].figures.r2Percent);
        EXPECT_LT(relationGap(o.value("fit_percent").toDouble(), o.value("r2_percent").toDouble()),
                  1e-12);
    }

    // CSV: the r2_percent column right after fit_percent, on every row.
    const auto csv = lines(tableToCsv(t));
    ASSERT_EQ(csv.size(), 10u);
    const auto header = cells(csv[0]);
    const int fitCol = column(header, "fit_percent"), r2Col = column(header, "r2_percent");
    ASSERT_GE(fitCol, 0);
    EXPECT_EQ(r2Col, fitCol + 1);
    for (std::size_t i = 0; i < 9; ++i) {
        const auto row = cells(csv[i + 1]);
        ASSERT_EQ(row.size(), header.size()) << csv[i + 1];
        const double fit = std::stod(row[std::size_t(fitCol)]);
        const double r2 = std::stod(row[std::size_t(r2Col)]);
        EXPECT_NEAR(r2, t.models[i].figures.r2Percent, 1e-7);
        EXPECT_LT(relationGap(fit, r2), 1e-9) << csv[i + 1];
    }

    // Text: an "R² %" column right after "Fit %", each row showing both, and the note that
    // says which is which.
    const std::string text = tableToText(t);
    const auto rows = lines(text);
    const std::size_t fitAt = rows[0].find("Fit %"), r2At = rows[0].find("R² %");
    ASSERT_NE(fitAt, std::string::npos) << rows[0];
    ASSERT_NE(r2At, std::string::npos) << rows[0];
    EXPECT_EQ(r2At, fitAt + 9);
    for (std::size_t i = 0; i < 9; ++i) {
        const std::string both = formatFixed(t.models[i].figures.fitPercent, 2);
        const std::string r2 = formatFixed(t.models[i].figures.r2Percent, 2);
        const std::size_t at = rows[i + 1].find(" " + both + " ");
        ASSERT_NE(at, std::string::npos) << rows[i + 1];
        EXPECT_EQ(rows[i + 1].compare(at + 1 + 9, r2.size(), r2), 0) << rows[i + 1];
    }
    EXPECT_NE(text.find("the paper's fitting rate"), std::string::npos) << text;
}

// The validation record's R² beside its fit: JSON validation_r2_percent on every model (read
// back, and computed from the fit for a file without it), CSV and text columns.
TEST(IdentTable, ValidationRSquaredOnEveryModel) {
    const TransferFunction g = chosenModel();
    IdentData fitData = paperStep(g, 12000);
    fitData.y = addNoise(fitData.y, 25.0, 3);
    IdentData other = paperStep(g, 10000, 0.01, 20000.0, 30000.0);
    other.y = addNoise(other.y, 25.0, 4);
    ModelTable t = identifyTable(fitData, *parseStructures("1:0,2:0,2:1,3:1", nullptr));
    validateTable(&t, other);
    ASSERT_EQ(t.validation.size(), 4u);
    const double sst = (other.y.array() - other.y.mean()).square().sum();
    for (std::size_t i = 0; i < t.models.size(); ++i) {
        Eigen::VectorXd yhat;
        const FitFigures v = validate(t.models[i], other, ValidationOffset::Refit, &yhat);
        const double sse = (other.y - yhat).squaredNorm();
        EXPECT_NEAR(t.validation[i].r2Percent, 100.0 * (1.0 - sse / sst), 1e-7);
        EXPECT_EQ(t.validation[i].r2Percent, v.r2Percent);
        EXPECT_LT(relationGap(t.validation[i].fitPercent, t.validation[i].r2Percent), 1e-12);
    }
    QJsonObject root = tableToJson(t);
    QJsonArray models = root.value("models").toArray();
    for (int i = 0; i < models.size(); ++i) {
        const QJsonObject o = models[i].toObject();
        ASSERT_TRUE(o.value("validation_r2_percent").isDouble()) << i;
        EXPECT_EQ(o.value("validation_r2_percent").toDouble(),
                  t.validation[std::size_t(i)].r2Percent);
    }
    std::string err;
    const auto back = tableFromJson(root, &err);
    ASSERT_TRUE(back) << err;
    ASSERT_EQ(back->validation.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(back->validation[i].r2Percent, t.validation[i].r2Percent);
    for (auto&& v : models) {
        QJsonObject o = v.toObject();
        o.remove("validation_r2_percent");
        v = o;
    }
    root.insert("models", models);
    const auto old = tableFromJson(root, &err);
    ASSERT_TRUE(old) << err;
    ASSERT_EQ(old->validation.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(old->validation[i].r2Percent, t.validation[i].r2Percent, 1e-9);

    const auto csv = lines(tableToCsv(t));
    const auto header = cells(csv[0]);
    const int vfit = column(header, "validation_fit_percent");
    ASSERT_GE(vfit, 0);
    EXPECT_EQ(column(header, "validation_r2_percent"), vfit + 1);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(std::stod(cells(csv[i + 1]).at(std::size_t(vfit + 1))),
                    t.validation[i].r2Percent, 1e-7);
    const std::string text = tableToText(t);
    EXPECT_NE(lines(text)[0].find("Val. R² %"), std::string::npos) << text;
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_NE(lines(text)[i + 1].find(formatFixed(t.validation[i].r2Percent, 2)),
                  std::string::npos);
}

// Parallel runs give the same table as a single thread: results never depend on scheduling.
TEST(IdentTable, DeterministicAcrossThreadCounts) {
    IdentData data = paperStep(chosenModel(), 6000);
    data.y = addNoise(data.y, 30.0, 5);
    TableOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const ModelTable a = identifyTable(data, paperStructures(), one);
    const ModelTable b = identifyTable(data, paperStructures(), two);
    ASSERT_EQ(a.models.size(), b.models.size());
    for (std::size_t i = 0; i < a.models.size(); ++i) {
        EXPECT_EQ(a.models[i].model.num, b.models[i].model.num) << i;
        EXPECT_EQ(a.models[i].model.den, b.models[i].model.den) << i;
        EXPECT_EQ(a.models[i].model.delay, b.models[i].model.delay) << i;
    }
    EXPECT_EQ(a.recommended, b.recommended);
    EXPECT_EQ(a.byFit, b.byFit);
}

// Issue 25: the paper's TABLE I "fitting rate" reads as R², not as fit % (NRMSE). Eq. (1)'s
// step, 435 s at 10 ms (the paper profile's step test), with white noise of a given fraction
// of std(y), fitted with TABLE I's first four structures:
//  - noise of 9.65% of std(y) brings 2p1z's fit to the paper's 90.35, but 1p0z's fit then
//    stays near 69, nowhere near the paper's 84.39: no record gives TABLE I as fit %;
//  - noise of 30% of std(y) gives R² within 3 points of the paper's figure on every row.
TEST(IdentPaperComparison, TableOneReadsAsRSquaredNotAsFit) {
    const auto paper = paperRows();  // TABLE I's figures, as printed
    auto table = [](double noiseOfStd) {
        IdentData d = paperStep(chosenModel(), 43500);
        d.y = addNoise(d.y, -20.0 * std::log10(noiseOfStd), 1);
        return identifyTable(d, *parseStructures("1:0,2:0,2:1,3:0", nullptr));
    };
    const ModelTable asFit = table(0.0965);
    ASSERT_EQ(asFit.models.size(), 4u);
    EXPECT_NEAR(asFit.models[2].figures.fitPercent, paper[2].fitPercent, 1.0);  // 2p1z
    EXPECT_LT(asFit.models[0].figures.fitPercent, paper[0].fitPercent - 10.0);  // 1p0z
    const ModelTable asR2 = table(0.30);
    ASSERT_EQ(asR2.models.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        const auto& m = asR2.models[i];
        ASSERT_EQ(m.structure, paper[i].structure);
        std::printf(
            "%s: paper %.2f, R² %.2f, fit %.2f (noise 30%% of std y); fit %.2f, R² %.2f "
            "(noise 9.65%%)\n",
            m.structure.label().c_str(), paper[i].fitPercent, m.figures.r2Percent,
            m.figures.fitPercent, asFit.models[i].figures.fitPercent,
            asFit.models[i].figures.r2Percent);
        EXPECT_NEAR(m.figures.r2Percent, paper[i].fitPercent, 3.0) << m.structure.label();
    }
    EXPECT_LT(asR2.models[0].figures.fitPercent, paper[0].fitPercent - 15.0);
}

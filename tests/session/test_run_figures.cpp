// session::Figure's ranges and the report legend's corner: a symbol at the end of the data
// stays inside the plot, and the legend goes where it hides the fewest points (the
// verification's rising line and its tallest error stem sit top right, so its legend
// goes top left; a decay leaves the top right empty).
#include "experiment/kinds.h"
#include "session/run_figures.h"

#include <QJsonArray>

#include <gtest/gtest.h>

#include <cmath>

using piezo::session::Figure;
using piezo::session::FigureSeries;
using piezo::session::RunFigures;

namespace {

// The screenshot day's verification of eq. (2)'s targets through the sweep's fit.
RunFigures paperVerification() {
    QJsonArray points;
    for (auto [target, input, measured, percent] : {std::tuple{17779.0, 13626.0, 18075.7, 0.348},
                                                    std::tuple{57220.0, 43934.0, 54882.8, 2.743}})
        points.append(QJsonObject{{QStringLiteral("target_counts"), target},
                                  {QStringLiteral("input_code"), input},
                                  {QStringLiteral("measured_counts"), measured},
                                  {QStringLiteral("error_counts"), measured - target},
                                  {QStringLiteral("error_percent_of_range"), percent}});
    return RunFigures::describe(
        piezo::experiment::kindName(piezo::experiment::Kind::Verify),
        {{QStringLiteral("points"), points}, {QStringLiteral("max_error_percent_of_range"), 2.743}},
        {});
}

}  // namespace

TEST(RunFigures, TheLastTargetsDotAndStemStayInsideThePlot) {
    const RunFigures f = paperVerification();
    ASSERT_EQ(f.figures.size(), 2u);
    for (const Figure& g : f.figures) {
        const auto x = g.xRange();
        // 57220 counts is the right-most point: at least 5 % of the width from the border
        // (a 2 % margin put the dot half outside a 200-pixel plot).
        EXPECT_GE((x.hi - 57220.0) / (x.hi - x.lo), 0.05) << g.title.toStdString();
        EXPECT_GE((17779.0 - x.lo) / (x.hi - x.lo), 0.05) << g.title.toStdString();
    }
}

TEST(RunFigures, TheLegendGoesWhereItHidesTheFewestPoints) {
    const RunFigures f = paperVerification();
    ASSERT_EQ(f.figures.size(), 2u);
    // Target against measured rises to the top right; the error's tall stem is on the right.
    EXPECT_EQ(f.figures[0].emptiestCorner(), Qt::AlignTop | Qt::AlignLeft);
    EXPECT_EQ(f.figures[1].emptiestCorner(), Qt::AlignTop | Qt::AlignLeft);

    // A step response that decays from the top left: the top right is free.
    Figure decay;
    FigureSeries s;
    for (int i = 0; i <= 100; ++i) {
        s.x.push_back(i);
        s.y.push_back(std::exp(-i / 10.0));
    }
    decay.series.push_back(s);
    EXPECT_EQ(decay.emptiestCorner(), Qt::AlignTop | Qt::AlignRight);
    // A rise that settles high, as a step test: the bottom right is free.
    Figure rise;
    for (double& y : s.y)
        y = 1 - y;
    rise.series.push_back(s);
    EXPECT_EQ(rise.emptiestCorner(), Qt::AlignBottom | Qt::AlignRight);
}

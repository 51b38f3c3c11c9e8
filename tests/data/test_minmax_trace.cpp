// data::MinMaxTrace is what every live and result plot draws from: its columns must say
// exactly what the raw points say (the benchmark in tests/bench measures only its speed).
// Each column's min and max equal those of the raw points it covers, its first and last
// value those of its first and last point, the columns tile the points in view without a
// gap or an overlap, and range() agrees with the raw data, at every zoom, after a trim and
// across segments.
#include "data/minmax_trace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using piezo::data::MinMaxTrace;

struct Raw {
    double t;
    float y;
    std::uint32_t segment;
};

// A random walk with spikes (what a min/max pyramid must not lose) over three segments.
std::vector<Raw> makeData(std::size_t n) {
    std::mt19937 gen(7);
    std::normal_distribution<double> step(0.0, 1.0);
    std::uniform_int_distribution<int> spike(0, 997);
    std::vector<Raw> raw;
    raw.reserve(n);
    double y = 0;
    for (std::size_t i = 0; i < n; ++i) {
        y += step(gen);
        double v = y;
        if (spike(gen) == 0)
            v += (i % 2 ? 500.0 : -500.0);
        const std::uint32_t segment = i < n / 3 ? 0 : i < 2 * n / 3 ? 1 : 2;
        raw.push_back({0.001 * static_cast<double>(i), static_cast<float>(v), segment});
    }
    return raw;
}

// The raw points with t in [t0, t1].
std::pair<std::size_t, std::size_t> indexRange(const std::vector<Raw>& raw, double t0, double t1) {
    const auto lo = std::lower_bound(raw.begin(), raw.end(), t0,
                                     [](const Raw& r, double t) { return r.t < t; });
    const auto hi = std::upper_bound(raw.begin(), raw.end(), t1,
                                     [](double t, const Raw& r) { return t < r.t; });
    return {static_cast<std::size_t>(lo - raw.begin()), static_cast<std::size_t>(hi - raw.begin())};
}

void expectColumnsMatch(const MinMaxTrace& trace, const std::vector<Raw>& raw, double t0, double t1,
                        std::size_t maxColumns) {
    std::vector<MinMaxTrace::Column> cols;
    trace.columns(t0, t1, maxColumns, cols);
    ASSERT_FALSE(cols.empty());
    std::size_t next = indexRange(raw, cols.front().tFirst, cols.front().tFirst).first;
    for (std::size_t c = 0; c < cols.size(); ++c) {
        const MinMaxTrace::Column& col = cols[c];
        SCOPED_TRACE(testing::Message() << "column " << c << " of " << cols.size() << " at "
                                        << maxColumns << " columns, t " << col.tFirst);
        const auto [first, end] = indexRange(raw, col.tFirst, col.tLast);
        ASSERT_LT(first, end);
        // No gap, no overlap: each column starts where the previous one ended.
        EXPECT_EQ(first, next);
        next = end;
        float lo = raw[first].y, hi = raw[first].y;
        for (std::size_t i = first; i < end; ++i) {
            lo = std::min(lo, raw[i].y);
            hi = std::max(hi, raw[i].y);
        }
        EXPECT_EQ(col.yMin, lo);
        EXPECT_EQ(col.yMax, hi);
        EXPECT_EQ(col.yFirst, raw[first].y);
        EXPECT_EQ(col.yLast, raw[end - 1].y);
        EXPECT_EQ(col.firstSegment, raw[first].segment);
        EXPECT_EQ(col.lastSegment, raw[end - 1].segment);
    }
    // The columns reach the edges of the view (one column beyond each, when there is one).
    EXPECT_LE(cols.front().tFirst, t0);
    EXPECT_GE(cols.back().tLast, std::min(t1, raw.back().t));
}

void expectRangeMatches(const MinMaxTrace& trace, const std::vector<Raw>& raw, double t0,
                        double t1) {
    const auto [first, end] = indexRange(raw, t0, t1);
    double lo = 0, hi = 0;
    ASSERT_EQ(trace.range(t0, t1, &lo, &hi), first < end);
    if (first == end)
        return;
    float rawLo = raw[first].y, rawHi = raw[first].y;
    for (std::size_t i = first; i < end; ++i) {
        rawLo = std::min(rawLo, raw[i].y);
        rawHi = std::max(rawHi, raw[i].y);
    }
    EXPECT_EQ(lo, rawLo) << "range over [" << t0 << ", " << t1 << "]";
    EXPECT_EQ(hi, rawHi) << "range over [" << t0 << ", " << t1 << "]";
}

TEST(MinMaxTrace, EveryColumnHasTheRawDataMinMaxAtEveryZoom) {
    const auto raw = makeData(300000);
    MinMaxTrace trace;
    for (const Raw& r : raw)
        trace.append(r.t, r.y, r.segment);
    ASSERT_EQ(trace.size(), raw.size());
    const double end = raw.back().t;
    for (std::size_t columns : {7u, 64u, 500u, 1920u, 20000u, 400000u}) {
        expectColumnsMatch(trace, raw, 0.0, end, columns);       // everything
        expectColumnsMatch(trace, raw, 12.3456, 13.0, columns);  // a short, unaligned window
        expectColumnsMatch(trace, raw, 99.9, 200.1, columns);    // across a segment change
    }
}

TEST(MinMaxTrace, RangeAgreesWithTheRawData) {
    const auto raw = makeData(100000);
    MinMaxTrace trace;
    for (const Raw& r : raw)
        trace.append(r.t, r.y, r.segment);
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> t(-1.0, 101.0);
    for (int i = 0; i < 200; ++i) {
        double a = t(gen), b = t(gen);
        if (a > b)
            std::swap(a, b);
        expectRangeMatches(trace, raw, a, b);
    }
    expectRangeMatches(trace, raw, 200.0, 300.0);  // after the last point: nothing
}

TEST(MinMaxTrace, ColumnsStayExactAfterTrimmingAndAppending) {
    const auto raw = makeData(600000);
    MinMaxTrace trace;
    const std::size_t before = 400000;
    for (std::size_t i = 0; i < before; ++i)
        trace.append(raw[i].t, raw[i].y, raw[i].segment);
    const double cut = 250.0;
    trace.trimBefore(cut);
    ASSERT_GE(trace.firstTime(), cut);
    for (std::size_t i = before; i < raw.size(); ++i)
        trace.append(raw[i].t, raw[i].y, raw[i].segment);
    const auto dropped = static_cast<std::size_t>(
        std::count_if(raw.begin(), raw.end(), [cut](const Raw& r) { return r.t < cut; }));
    ASSERT_EQ(trace.size(), raw.size() - dropped);
    // A trim frees whole top-level blocks: a column may still summarize points of the
    // block the cut fell in (as documented), never older ones, and always exactly.
    const double topBlock =
        0.001 *
        static_cast<double>(std::size_t{1} << (MinMaxTrace::kMinShift + MinMaxTrace::kLevels - 1));
    for (std::size_t columns : {10u, 1000u, 100000u}) {
        expectColumnsMatch(trace, raw, trace.firstTime(), raw.back().t, columns);
        std::vector<MinMaxTrace::Column> cols;
        trace.columns(trace.firstTime(), raw.back().t, columns, cols);
        ASSERT_FALSE(cols.empty());
        EXPECT_GT(cols.front().tFirst, cut - topBlock - 1e-9);
    }
    expectRangeMatches(trace, raw, 300.0, 450.5);
}

void expectSameColumns(const std::vector<MinMaxTrace::Column>& a,
                       const std::vector<MinMaxTrace::Column>& b, std::size_t width) {
    ASSERT_EQ(a.size(), b.size()) << width;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].tFirst, b[i].tFirst);
        EXPECT_EQ(a[i].tLast, b[i].tLast);
        EXPECT_EQ(a[i].yFirst, b[i].yFirst);
        EXPECT_EQ(a[i].yLast, b[i].yLast);
        EXPECT_EQ(a[i].yMin, b[i].yMin);
        EXPECT_EQ(a[i].yMax, b[i].yMax);
        EXPECT_EQ(a[i].firstSegment, b[i].firstSegment);
        EXPECT_EQ(a[i].lastSegment, b[i].lastSegment);
    }
}

}  // namespace

// assign() builds what appending the same points one by one builds: every column at every
// zoom, and then appending goes on from it alike.
TEST(MinMaxTrace, AssignBuildsWhatAppendBuilds) {
    std::vector<Raw> raw = makeData(200000);
    std::vector<double> t, y;
    for (const Raw& r : raw) {
        t.push_back(r.t);
        y.push_back(r.y);
    }
    MinMaxTrace appended, assigned;
    for (std::size_t i = 0; i < raw.size(); ++i)
        appended.append(t[i], y[i], 3);
    assigned.assign(t.data(), y.data(), t.size(), 3);
    for (int more = 0; more < 2; ++more) {
        ASSERT_EQ(assigned.size(), appended.size());
        for (std::size_t width : {std::size_t{50}, std::size_t{700}, std::size_t{4000},
                                  std::size_t{100000}, std::size_t{1000000}}) {
            for (auto [t0, t1] : {std::pair{0.0, 1e9}, std::pair{12.345, 97.5}}) {
                std::vector<MinMaxTrace::Column> a, b;
                appended.columns(t0, t1, width, a);
                assigned.columns(t0, t1, width, b);
                expectSameColumns(a, b, width);
            }
        }
        for (int i = 1; i <= 5000; ++i) {
            appended.append(200.0 + 0.001 * i, i % 17, 4);
            assigned.append(200.0 + 0.001 * i, i % 17, 4);
        }
    }
}

// recordColumns() gives, in one pass, the columns of a whole record that assign() and then
// columns() over it give, at every size and width (raw points, fine groups, every level).
TEST(MinMaxTrace, RecordColumnsAreTheColumnsOfTheAssignedRecord) {
    std::vector<Raw> raw = makeData(200000);
    std::vector<double> t, y;
    for (const Raw& r : raw) {
        t.push_back(r.t);
        y.push_back(r.y);
    }
    for (std::size_t n : {std::size_t{1}, std::size_t{37}, std::size_t{2000}, std::size_t{2001},
                          std::size_t{65000}, std::size_t{150001}, std::size_t{200000}}) {
        MinMaxTrace trace;
        trace.assign(t.data(), y.data(), n, 2);
        for (std::size_t width :
             {std::size_t{50}, std::size_t{700}, std::size_t{2000}, std::size_t{100000}}) {
            std::vector<MinMaxTrace::Column> a, b;
            trace.columns(t[0], t[n - 1], width, a);
            MinMaxTrace::recordColumns(t.data(), y.data(), n, 2, width, b);
            expectSameColumns(a, b, width);
        }
    }
}

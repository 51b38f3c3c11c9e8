#pragma once
// A time series kept for drawing: the raw points plus min/max summaries of blocks of
// 2, 4, 8 ... points, updated as points arrive. A plot asks for the level whose blocks are
// about as wide as a pixel column, so drawing costs what the pixels cost, not what the
// points cost: 1.8 million points in view are drawn from a few thousand blocks. Segments
// (a controller restart, a gap in the record) are kept, so a plot never joins across them.
// Not thread-safe: one owner (the GUI thread) appends and draws.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace piezo::data {

class MinMaxTrace {
public:
    struct Point {
        double t = 0;
        float y = 0;  // 7 significant digits: far below a pixel at any zoom
        std::uint32_t segment = 0;
    };
    /// A block of points as one pixel column draws it.
    struct Column {
        double tFirst = 0, tLast = 0;
        double yFirst = 0, yLast = 0, yMin = 0, yMax = 0;
        std::uint32_t firstSegment = 0, lastSegment = 0;
    };

    // Levels hold blocks of 2^kMinShift ... 2^(kMinShift + kLevels - 1) points; finer
    // groupings are computed from the raw points when drawn (at most 32 per column).
    static constexpr int kMinShift = 5;
    static constexpr int kLevels = 13;  // blocks of 32 ... 131072 points

    /// Points must come in time order within a segment.
    void append(double t, double y, std::uint32_t segment);
    void clear();
    /// Replaces the trace by n points of one segment (t ascending): what n appends would
    /// build, each level made from the one below it, for a whole record at once.
    void assign(const double* t, const double* y, std::size_t n, std::uint32_t segment);
    /// Drops the points older than t (in whole top-level blocks, so it costs nothing per
    /// point; up to one top-level block more than asked for may stay).
    void trimBefore(double t);

    std::size_t size() const { return points_.size() - (front_ - base()); }
    bool empty() const { return size() == 0; }
    const Point& point(std::size_t i) const { return points_[front_ - base() + i]; }
    double firstTime() const { return empty() ? 0 : point(0).t; }
    double lastTime() const { return empty() ? 0 : points_.back().t; }

    /// The columns covering [t0, t1] with at most about `maxColumns` of them: the raw points
    /// (as one-point columns) when few enough are in range, else the blocks of the finest
    /// level that fits. Includes one column on each side so lines run to the edges.
    void columns(double t0, double t1, std::size_t maxColumns, std::vector<Column>& out) const;
    /// The columns that assign(t, y, n, segment) followed by columns(t[0], t[n - 1],
    /// maxColumns) gives, in one pass over the record and without keeping its points: a
    /// record drawn once and then replaced (the Tune PID page's predictions, 150,000 points
    /// a curve, re-simulated on every slider move).
    static void recordColumns(const double* t, const double* y, std::size_t n,
                              std::uint32_t segment, std::size_t maxColumns,
                              std::vector<Column>& out);
    /// Min and max of y over [t0, t1] (false when no point is in range).
    bool range(double t0, double t1, double* yMin, double* yMax) const;

private:
    std::size_t lowerBound(double t) const;  // first point index (absolute) with t >= t
    std::vector<Point> points_;
    std::size_t front_ = 0;    // absolute index of the first live point (a block boundary)
    std::size_t base() const;  // absolute index of points_[0]
    static int shift(int level) { return level + kMinShift; }
    // levels_[k][b] summarises absolute points [b, b + 1) * 2^shift(k), from base() on.
    std::vector<Column> levels_[kLevels];
};

}  // namespace piezo::data

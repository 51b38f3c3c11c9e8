#include "data/minmax_trace.h"

#include <algorithm>

namespace piezo::data {

namespace {
constexpr std::size_t kTopBlock = std::size_t{1}
                                  << (MinMaxTrace::kMinShift + MinMaxTrace::kLevels - 1);

MinMaxTrace::Column pointColumn(const MinMaxTrace::Point& p) {
    return {p.t, p.t, p.y, p.y, p.y, p.y, p.segment, p.segment};
}

void merge(MinMaxTrace::Column& c, const MinMaxTrace::Point& p) {
    c.tLast = p.t;
    c.yLast = p.y;
    c.yMin = std::min<double>(c.yMin, p.y);
    c.yMax = std::max<double>(c.yMax, p.y);
    c.lastSegment = p.segment;
}
}  // namespace

std::size_t MinMaxTrace::base() const {
    return front_ - front_ % kTopBlock;
}

void MinMaxTrace::append(double t, double y, std::uint32_t segment) {
    const std::size_t i = base() + points_.size();  // absolute index of the new point
    const Point p{t, static_cast<float>(y), segment};
    points_.push_back(p);
    for (int k = 0; k < kLevels; ++k) {
        auto& level = levels_[k];
        const std::size_t block = i >> shift(k);
        const std::size_t first = base() >> shift(k);
        if (first + level.size() <= block)
            level.push_back(pointColumn(p));
        else
            merge(level.back(), p);
    }
}

void MinMaxTrace::assign(const double* t, const double* y, std::size_t n, std::uint32_t segment) {
    clear();
    points_.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        points_.push_back({t[i], static_cast<float>(y[i]), segment});
    // Level 0 from the points, each further level from pairs of the blocks below.
    auto& first = levels_[0];
    first.reserve((n >> kMinShift) + 1);
    for (std::size_t i = 0; i < n; ++i) {
        if ((i >> kMinShift) == first.size())
            first.push_back(pointColumn(points_[i]));
        else
            merge(first.back(), points_[i]);
    }
    for (int k = 1; k < kLevels; ++k) {
        const auto& below = levels_[k - 1];
        auto& level = levels_[k];
        level.reserve(below.size() / 2 + 1);
        for (std::size_t b = 0; b < below.size(); b += 2) {
            Column c = below[b];
            if (b + 1 < below.size()) {
                const Column& d = below[b + 1];
                c.tLast = d.tLast;
                c.yLast = d.yLast;
                c.yMin = std::min(c.yMin, d.yMin);
                c.yMax = std::max(c.yMax, d.yMax);
                c.lastSegment = d.lastSegment;
            }
            level.push_back(c);
        }
    }
}

void MinMaxTrace::recordColumns(const double* t, const double* y, std::size_t n,
                                std::uint32_t segment, std::size_t maxColumns,
                                std::vector<Column>& out) {
    out.clear();
    if (n == 0)
        return;
    maxColumns = std::max<std::size_t>(maxColumns, 2);
    auto point = [&](std::size_t i) { return Point{t[i], static_cast<float>(y[i]), segment}; };
    // The grouping columns() chooses for the whole trace: raw points, groups of fewer than
    // 2^kMinShift points, or the blocks of the finest level that fits.
    std::size_t perColumn = 1;
    if (n > maxColumns) {
        perColumn = (n + maxColumns - 1) / maxColumns;
        if (perColumn >= (std::size_t{1} << kMinShift)) {
            int k = 0;
            while (k + 1 < kLevels && (n >> shift(k)) > maxColumns)
                ++k;
            perColumn = std::size_t{1} << shift(k);
        }
    }
    out.reserve(n / perColumn + 1);
    for (std::size_t i = 0; i < n; i += perColumn) {
        Column c = pointColumn(point(i));
        for (std::size_t j = i + 1; j < std::min(n, i + perColumn); ++j)
            merge(c, point(j));
        out.push_back(c);
    }
}

void MinMaxTrace::clear() {
    points_.clear();
    front_ = 0;
    for (auto& l : levels_)
        l.clear();
}

void MinMaxTrace::trimBefore(double t) {
    // The live front moves to the first point at or after t; memory is given back in
    // whole top-level blocks, so every level's blocks stay aligned.
    const std::size_t oldBase = base();
    const std::size_t cut = std::min(lowerBound(t), oldBase + points_.size());
    if (cut <= front_)
        return;
    front_ = cut;
    const std::size_t drop = base() - oldBase;  // a multiple of the top block
    if (drop == 0)
        return;
    points_.erase(points_.begin(), points_.begin() + static_cast<std::ptrdiff_t>(drop));
    for (int k = 0; k < kLevels; ++k) {
        auto& level = levels_[k];
        const std::size_t n = std::min(level.size(), drop >> shift(k));
        level.erase(level.begin(), level.begin() + static_cast<std::ptrdiff_t>(n));
    }
}

std::size_t MinMaxTrace::lowerBound(double t) const {
    const auto it = std::lower_bound(points_.begin(), points_.end(), t,
                                     [](const Point& p, double v) { return p.t < v; });
    return base() + static_cast<std::size_t>(it - points_.begin());
}

void MinMaxTrace::columns(double t0, double t1, std::size_t maxColumns,
                          std::vector<Column>& out) const {
    out.clear();
    if (empty() || t1 < t0)
        return;
    const std::size_t b0 = base();
    const std::size_t end = b0 + points_.size();
    std::size_t a = lowerBound(t0);
    a = a > front_ ? a - 1 : front_;
    const std::size_t b = std::min(end, lowerBound(t1) + 1);
    if (b <= a)
        return;
    maxColumns = std::max<std::size_t>(maxColumns, 2);
    const std::size_t n = b - a;
    if (n <= maxColumns) {
        out.reserve(n);
        for (std::size_t i = a; i < b; ++i)
            out.push_back(pointColumn(points_[i - b0]));
        return;
    }
    const std::size_t perColumn = (n + maxColumns - 1) / maxColumns;
    if (perColumn < (std::size_t{1} << kMinShift)) {
        // Fine zoom: group the raw points (at most 32 per column).
        out.reserve(maxColumns + 1);
        for (std::size_t i = a; i < b; i += perColumn) {
            Column c = pointColumn(points_[i - b0]);
            for (std::size_t j = i + 1; j < std::min(b, i + perColumn); ++j)
                merge(c, points_[j - b0]);
            out.push_back(c);
        }
        return;
    }
    int k = 0;
    while (k + 1 < kLevels && (n >> shift(k)) > maxColumns)
        ++k;
    const auto& level = levels_[k];
    const std::size_t levelBase = b0 >> shift(k);
    const std::size_t first = (a >> shift(k)) - levelBase;
    const std::size_t last = std::min(level.size(), ((b - 1) >> shift(k)) - levelBase + 1);
    if (first < last)
        out.assign(level.begin() + static_cast<std::ptrdiff_t>(first),
                   level.begin() + static_cast<std::ptrdiff_t>(last));
}

bool MinMaxTrace::range(double t0, double t1, double* yMin, double* yMax) const {
    std::vector<Column> cols;
    columns(t0, t1, 2048, cols);
    bool any = false;
    for (const Column& c : cols) {
        if (c.tLast < t0 || c.tFirst > t1)
            continue;
        *yMin = any ? std::min(*yMin, c.yMin) : c.yMin;
        *yMax = any ? std::max(*yMax, c.yMax) : c.yMax;
        any = true;
    }
    return any;
}

}  // namespace piezo::data

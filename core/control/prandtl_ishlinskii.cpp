#include "control/prandtl_ishlinskii.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>

namespace piezo::control {

namespace {

inline double play(double x, double r, double z) {
    return std::max(x - r, std::min(x + r, z));
}

// Moves every play operator to input x and returns `start` plus the weighted sum of their
// outputs: the operator and its inverse are both this, with their own thresholds, weights
// and states.
double playSum(double x, double start, const std::vector<double>& thresholds,
               const std::vector<double>& weights, std::vector<double>& states) {
    double sum = start;
    for (std::size_t i = 0; i < thresholds.size(); ++i) {
        states[i] = play(x, thresholds[i], states[i]);
        sum += weights[i] * states[i];
    }
    return sum;
}

}  // namespace

PrandtlIshlinskii::PrandtlIshlinskii(std::vector<double> thresholds, std::vector<double> weights,
                                     double offset)
    : offset_(offset) {
    bool ok = !thresholds.empty() && thresholds.size() == weights.size() &&
              thresholds.front() == 0.0 && std::isfinite(offset);
    for (std::size_t i = 0; ok && i < thresholds.size(); ++i) {
        ok = std::isfinite(thresholds[i]) && std::isfinite(weights[i]) &&
             (i == 0 || thresholds[i] > thresholds[i - 1]);
    }
    if (ok) {
        thresholds_ = std::move(thresholds);
        weights_ = std::move(weights);
        states_.assign(thresholds_.size(), 0.0);
    }
    reset(0.0);
}

std::vector<double> PrandtlIshlinskii::uniformThresholds(int operators, double inputRange) {
    std::vector<double> r(static_cast<std::size_t>(std::max(operators, 0)));
    for (int i = 0; i < operators; ++i)
        r[static_cast<std::size_t>(i)] = i * inputRange / (2.0 * operators);
    return r;
}

double PrandtlIshlinskii::update(double input) {
    output_ = playSum(input, offset_, thresholds_, weights_, states_);
    return output_;
}

void PrandtlIshlinskii::reset(double input) {
    std::fill(states_.begin(), states_.end(), input);
    double w = 0;
    for (double wi : weights_)
        w += wi;
    output_ = offset_ + w * input;
}

bool PrandtlIshlinskii::invertible() const {
    if (weights_.empty() || !(weights_[0] > 0))
        return false;
    return std::all_of(weights_.begin() + 1, weights_.end(), [](double w) { return w >= 0; });
}

PrandtlIshlinskiiInverse PrandtlIshlinskii::inverse() const {
    PrandtlIshlinskiiInverse inv;
    if (!invertible())
        return inv;
    const std::size_t n = thresholds_.size();
    inv.thresholds_.resize(n);
    inv.weights_.resize(n);
    inv.states_.assign(n, 0.0);
    inv.offset_ = offset_;
    // Kuhnen: r'_i is the initial loading curve at r_i, and the inverse's slopes are the
    // reciprocals of the forward slopes on each segment.
    double sumPrev = 0;
    for (std::size_t i = 0; i < n; ++i) {
        double ri = 0;
        for (std::size_t j = 0; j <= i; ++j)
            ri += weights_[j] * (thresholds_[i] - thresholds_[j]);
        inv.thresholds_[i] = ri;
        const double sum = sumPrev + weights_[i];
        inv.weights_[i] = i == 0 ? 1.0 / weights_[0] : -weights_[i] / (sum * sumPrev);
        sumPrev = sum;
    }
    // Duplicate thresholds (w_i = 0) are harmless: both plays then move together.
    inv.reset(offset_);
    return inv;
}

PrandtlIshlinskiiInverse PrandtlIshlinskii::inverseAtState() const {
    PrandtlIshlinskiiInverse inv = inverse();
    continueInverse(inv);
    return inv;
}

void PrandtlIshlinskii::continueInverse(PrandtlIshlinskiiInverse& inv) const {
    const std::size_t n = thresholds_.size();
    if (inv.operators() != static_cast<int>(n) || n == 0)
        return;
    // Inverse play i: S_i z_i + sum_{j>i} w_j z_j, its input the output minus the offset.
    double tail = 0;  // sum_{j>i} w_j z_j
    for (std::size_t j = 0; j < n; ++j)
        tail += weights_[j] * states_[j];
    double cumulative = 0;  // S_i
    double x = 0;
    for (std::size_t i = 0; i < n; ++i) {
        cumulative += weights_[i];
        tail -= weights_[i] * states_[i];
        inv.states_[i] = cumulative * states_[i] + tail;
        x += inv.weights_[i] * inv.states_[i];
    }
    inv.output_ = x;
}

double PrandtlIshlinskii::sweepLoopWidth(double inputRange, int pointsPerBranch) const {
    PrandtlIshlinskii m = *this;
    m.reset(0.0);
    const int k = std::max(pointsPerBranch, 2);
    std::vector<double> up(static_cast<std::size_t>(k) + 1);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i <= k; ++i) {
        const double y = m.update(inputRange * i / k);
        up[static_cast<std::size_t>(i)] = y;
        lo = std::min(lo, y);
        hi = std::max(hi, y);
    }
    double width = 0;
    for (int i = k; i >= 0; --i) {
        const double y = m.update(inputRange * i / k);
        lo = std::min(lo, y);
        hi = std::max(hi, y);
        width = std::max(width, y - up[static_cast<std::size_t>(i)]);
    }
    return hi > lo ? width / (hi - lo) : 0.0;
}

PrandtlIshlinskii PrandtlIshlinskii::withLoopWidth(int operators, double inputRange,
                                                   double loopWidthFraction) {
    if (operators < 2 || !(inputRange > 0) || !(loopWidthFraction >= 0) ||
        !std::isfinite(inputRange))
        return {};
    const std::vector<double> r = uniformThresholds(operators, inputRange);
    auto make = [&](double w0, double beta) {
        std::vector<double> w(r.size(), beta);
        w[0] = w0;
        return PrandtlIshlinskii(r, w);
    };
    // The opening grows monotonically with the hysteretic share beta / w_0; its supremum
    // is the opening with no linear part at all.
    const double widest = make(0.0, 1.0).sweepLoopWidth(inputRange);
    if (loopWidthFraction >= widest)
        return {};
    double lo = 0, hi = 1;
    while (make(1.0, hi).sweepLoopWidth(inputRange) < loopWidthFraction)
        hi *= 2;
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (make(1.0, mid).sweepLoopWidth(inputRange) < loopWidthFraction ? lo : hi) = mid;
    }
    const double beta = 0.5 * (lo + hi);
    // Scale so that the virgin branch ends at inputRange: y(range) = sum w_i (range - r_i).
    double top = 0;
    std::vector<double> w(r.size(), beta);
    w[0] = 1.0;
    for (std::size_t i = 0; i < r.size(); ++i)
        top += w[i] * (inputRange - r[i]);
    for (double& wi : w)
        wi *= inputRange / top;
    return PrandtlIshlinskii(r, w);
}

double PrandtlIshlinskiiInverse::update(double desiredOutput) {
    const double y = desiredOutput - offset_;
    if (thresholds_.empty())
        return output_ = y;
    output_ = playSum(y, 0.0, thresholds_, weights_, states_);
    return output_;
}

void PrandtlIshlinskiiInverse::reset(double desiredOutput) {
    const double y = desiredOutput - offset_;
    std::fill(states_.begin(), states_.end(), y);
    double w = 0;
    for (double wi : weights_)
        w += wi;
    output_ = w * y;
}

std::string validateHysteresisModel(const std::vector<double>& thresholds,
                                    const std::vector<double>& weights, double offset,
                                    double inputRange) {
    const std::size_t n = thresholds.size();
    if (n == 0 || n > static_cast<std::size_t>(kMaxHysteresisOperators))
        return "a hysteresis model has 1 to " + std::to_string(kMaxHysteresisOperators) +
               " operators, not " + std::to_string(n);
    if (weights.size() != n)
        return "every threshold needs its weight";
    if (!std::isfinite(offset))
        return "the offset must be finite";
    for (std::size_t i = 0; i < n; ++i) {
        const std::string at = " (operator " + std::to_string(i) + ")";
        if (!std::isfinite(thresholds[i]) || !std::isfinite(weights[i]))
            return "thresholds and weights must be finite" + at;
        if (i == 0 && thresholds[0] != 0.0)
            return "the first threshold must be 0 (the linear part)";
        if (i > 0 && !(thresholds[i] > thresholds[i - 1]))
            return "the thresholds must ascend" + at;
        if (thresholds[i] > inputRange)
            return "a threshold beyond the input range of " + std::to_string(inputRange) + at;
        if (i == 0 && !(weights[0] > 0))
            return "the first weight must be > 0, or the model has no inverse";
        if (weights[i] < 0)
            return "weights must be >= 0, or the model has no inverse" + at;
    }
    return {};
}

HysteresisFeedforward::HysteresisFeedforward(PrandtlIshlinskii model, double input, double inputMin,
                                             double inputMax)
    : model_(std::move(model)), inputMin_(inputMin), inputMax_(inputMax) {
    model_.reset(std::clamp(input, inputMin_, inputMax_));
    engage();
}

HysteresisTargetRange hysteresisTargetRange(const PrandtlIshlinskii& model, double restInput,
                                            double inputMin, double inputMax, double riseAbove) {
    PrandtlIshlinskii m = model;
    HysteresisTargetRange r;
    m.reset(inputMin);
    r.min = m.update(inputMin);
    r.rest = m.update(restInput);
    const PrandtlIshlinskii atRest = m;
    r.max = m.update(inputMax);
    r.returnMin = m.update(inputMin);
    r.returnMax = m.update(inputMax);
    r.peak = r.max;
    if (std::isfinite(riseAbove) && riseAbove > 0 && r.rest + riseAbove < r.max) {
        // The input that rises from rest to that target (the loading curve is monotonic).
        double lo = restInput, hi = inputMax;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            PrandtlIshlinskii up = atRest;
            (up.update(mid) < r.rest + riseAbove ? lo : hi) = mid;
        }
        PrandtlIshlinskii up = atRest;
        r.peak = up.update(hi);
        r.returnMin = up.update(inputMin);
    }
    return r;
}

double HysteresisFeedforward::reachableMin() const {
    if (!hasModel() || !std::isfinite(inputMin_))
        return -std::numeric_limits<double>::infinity();
    PrandtlIshlinskii m = model_;
    m.reset(inputMin_);
    return m.update(inputMin_);
}

double HysteresisFeedforward::reachableMax() const {
    if (!hasModel() || !std::isfinite(inputMin_) || !std::isfinite(inputMax_))
        return std::numeric_limits<double>::infinity();
    PrandtlIshlinskii m = model_;
    m.reset(inputMin_);
    return m.update(inputMax_);
}

void HysteresisFeedforward::observe(double appliedInput) {
    if (hasModel())
        model_.update(appliedInput);
}

void HysteresisFeedforward::engage() {
    if (!hasModel())
        return;
    commanded_ = model_;
    inverse_ = model_.inverseAtState();
}

double HysteresisFeedforward::inputFor(double target) {
    if (!hasModel())
        return target;
    const double x = inverse_.update(target);
    const double limited = std::clamp(x, inputMin_, inputMax_);
    commanded_.update(limited);
    if (limited != x)
        commanded_.continueInverse(inverse_);  // the memory of the limit, not of x
    return limited;
}

Eigen::VectorXd nonNegativeLeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
    const Eigen::Index n = a.cols();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    if (n == 0 || a.rows() != b.size())
        return x;
    std::vector<bool> passive(static_cast<std::size_t>(n), false);
    const double tol = 10 * std::numeric_limits<double>::epsilon() *
                       a.cwiseAbs().colwise().sum().maxCoeff() *
                       static_cast<double>(std::max(a.rows(), n));

    auto solvePassive = [&](Eigen::VectorXd& s) {
        std::vector<Eigen::Index> idx;
        for (Eigen::Index j = 0; j < n; ++j)
            if (passive[static_cast<std::size_t>(j)])
                idx.push_back(j);
        Eigen::MatrixXd ap(a.rows(), static_cast<Eigen::Index>(idx.size()));
        for (std::size_t k = 0; k < idx.size(); ++k)
            ap.col(static_cast<Eigen::Index>(k)) = a.col(idx[k]);
        const Eigen::VectorXd sp = ap.colPivHouseholderQr().solve(b);
        s.setZero(n);
        for (std::size_t k = 0; k < idx.size(); ++k)
            s(idx[k]) = sp(static_cast<Eigen::Index>(k));
    };

    Eigen::VectorXd w = a.transpose() * (b - a * x);
    Eigen::VectorXd s(n);
    for (int outer = 0; outer < 3 * n + 10; ++outer) {
        Eigen::Index t = -1;
        double best = tol;
        for (Eigen::Index j = 0; j < n; ++j)
            if (!passive[static_cast<std::size_t>(j)] && w(j) > best) {
                best = w(j);
                t = j;
            }
        if (t < 0)
            break;
        passive[static_cast<std::size_t>(t)] = true;
        for (int inner = 0; inner < 3 * n + 10; ++inner) {
            solvePassive(s);
            double alpha = std::numeric_limits<double>::infinity();
            for (Eigen::Index j = 0; j < n; ++j)
                if (passive[static_cast<std::size_t>(j)] && s(j) <= 0)
                    alpha = std::min(alpha, x(j) / (x(j) - s(j)));
            if (!std::isfinite(alpha)) {
                x = s;
                break;
            }
            x += alpha * (s - x);
            for (Eigen::Index j = 0; j < n; ++j)
                if (passive[static_cast<std::size_t>(j)] && x(j) <= tol) {
                    passive[static_cast<std::size_t>(j)] = false;
                    x(j) = 0;
                }
        }
        w = a.transpose() * (b - a * x);
    }
    return x;
}

PrandtlIshlinskiiFit fitPrandtlIshlinskii(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                                          int operators, Eigen::Index firstFitted) {
    PrandtlIshlinskiiFit fit;
    const Eigen::Index total = x.size();
    const Eigen::Index m = total - firstFitted;
    if (firstFitted < 0 || firstFitted >= total) {
        fit.error = "the first fitted sample lies outside the record";
        return fit;
    }
    if (total != y.size() || m < 2 * operators + 2 || operators < 1) {
        fit.error = "need as many outputs as inputs and more samples than operators";
        return fit;
    }
    if (!x.allFinite() || !y.allFinite()) {
        fit.error = "the sweep contains NaN or Inf";
        return fit;
    }
    const double range = x.maxCoeff() - x.minCoeff();
    if (!(range > 0)) {
        fit.error = "the input does not move";
        return fit;
    }
    const std::vector<double> r = PrandtlIshlinskii::uniformThresholds(operators, range);
    const auto n = static_cast<Eigen::Index>(r.size());

    Eigen::MatrixXd z(m, n);
    std::vector<double> state(r.size(), x(0));
    for (Eigen::Index k = 0; k < total; ++k)
        for (Eigen::Index i = 0; i < n; ++i) {
            auto& s = state[static_cast<std::size_t>(i)];
            s = play(x(k), r[static_cast<std::size_t>(i)], s);
            if (k >= firstFitted)
                z(k - firstFitted, i) = s;
        }
    const Eigen::VectorXd yf = y.tail(m);
    // The offset is free: centring both sides removes it exactly from the problem.
    const Eigen::RowVectorXd zMean = z.colwise().mean();
    const double yMean = yf.mean();
    const Eigen::MatrixXd zc = z.rowwise() - zMean;
    const Eigen::VectorXd yc = yf.array() - yMean;
    Eigen::VectorXd w = nonNegativeLeastSquares(zc, yc);
    if (!(w.sum() > 0)) {
        fit.error = "the output does not increase with the input";
        return fit;
    }
    const double w0Min = 1e-3 * w.sum();
    if (w(0) < w0Min) {
        const Eigen::VectorXd rest =
            nonNegativeLeastSquares(zc.rightCols(n - 1), yc - w0Min * zc.col(0));
        w(0) = w0Min;
        w.tail(n - 1) = rest;
    }
    const double offset = yMean - zMean.dot(w);
    fit.model = PrandtlIshlinskii(r, std::vector<double>(w.data(), w.data() + n), offset);
    const Eigen::VectorXd residual = (z * w).array() + offset - yf.array();
    fit.rmsError = std::sqrt(residual.squaredNorm() / static_cast<double>(m));
    const double yRange = yf.maxCoeff() - yf.minCoeff();
    fit.rmsErrorPercentOfRange = yRange > 0 ? 100.0 * fit.rmsError / yRange : 0.0;
    return fit;
}

}  // namespace piezo::control

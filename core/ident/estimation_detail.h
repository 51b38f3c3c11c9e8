#pragma once
// Internals of the output-error estimator shared by its translation units: the streaming
// continuous-time filters (ct_filters.cpp), the linear starts and SRIVC (srivc.cpp), the
// Levenberg-Marquardt refinement (output_error.cpp), the multi-start candidates
// (starts.cpp) and the orchestration (estimator.cpp). Not part of the public API.
#include "ident/estimator.h"

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <vector>

namespace piezo::ident::detail {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Poly = std::vector<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Samples per block of the streaming passes: the block buffers stay in cache and are
// allocated once per pass, where whole-record matrices cost a page fault per 4 KiB.
constexpr Eigen::Index kBlock = 1024;

inline std::size_t sz(int i) {
    return static_cast<std::size_t>(i);
}

void checkCancel(const EstimationOptions& o);

// The time unit in which A's roots have unit geometric-mean magnitude: there the
// coefficients of A, A^2 and the companion states are all of order one.
double timeUnitOf(const Poly& a);
// Coefficients for time measured in units of T seconds (s = s'/T); T -> 1/T undoes it.
// b holds the coefficient of s^(m - idx) at idx, A has degree n.
void scaleTime(const Poly& a, const Poly& b, double t, Poly* as, Poly* bs);
// Mirrors right-half-plane roots into the left half plane, so that a linear estimate can
// serve as a prefilter and as a starting point of the output-error search.
Poly stabilized(const Poly& a);
bool allRootsStable(const Poly& a);
// Solves R x = r after scaling columns and rows to unit diagonal (regressors of very
// different magnitude); rank-revealing so a redundant regressor cannot blow up.
Vec solveScaled(const Mat& r, const Vec& rhs);
// The companion matrix of monic a in the state order x = (s^{n-1} w, ..., s w, w).
Mat companionMatrix(const Poly& a);
// Maps the 2n states Z_j = s^j/A^2 u_d to x_j = s^j/A u_d (j = 0..n-1) and x_n (SRIVC's
// instruments and the output-error gradient share it).
Mat statesOfA(const Poly& a);
// Sum_j b_j M^j for b highest power first (b_j the coefficient of s^j).
Mat polyOfMatrix(const Poly& b, const Mat& m);
// Roots of a as a sorted list (by magnitude, then imaginary part), for comparisons.
bool sameRoots(const Poly& a, const Poly& b, double relTol);

// xn = phi x + g1 v1 + g2 v2 for a q x q row-major phi.
using RecurseFn = void (*)(int, const double*, const double*, const double*, double, const double*,
                           double, double*);
RecurseFn recurseFor(int q);

// Runs the ZOH companion of 1/D driven by v (zero before k = 0) one sample at a time.
class ZohRunner {
public:
    ZohRunner(const CompanionZoh& z, const Vec& v);
    int order() const { return q_; }
    // Starts from state x (companion order: s^{q-1} w first) instead of rest.
    void setState(const Vec& x);
    // The state at the current sample in power order: out[j] = s^j w.
    void state(double* out) const {
        for (int j = 0; j < q_; ++j)
            out[j] = x_[sz(q_ - 1 - j)];
    }
    // u(k ts - delay); at a whole-sample delay the delayed input jumps exactly at the sample
    // and its two one-sided values are averaged.
    double delayedInput() const { return split_ ? uOld_ : 0.5 * (uOld_ + uNew_); }
    void advance() {
        fn_(q_, phi_.data(), x_.data(), gNew_.data(), uNew_, gOld_.data(), split_ ? uOld_ : 0.0,
            xn_.data());
        x_.swap(xn_);
        ++k_;
        load();
    }

private:
    void load() {
        uNew_ = k_ - d_ >= 0 && k_ - d_ < v_.size() ? v_(k_ - d_) : 0.0;
        uOld_ = k_ - d_ - 1 >= 0 && k_ - d_ - 1 < v_.size() ? v_(k_ - d_ - 1) : 0.0;
    }
    int q_;
    const Vec& v_;
    RowMat phi_;
    Vec gNew_, gOld_;
    std::vector<double> x_, xn_;
    Eigen::Index k_ = 0;
    Eigen::Index d_;
    bool split_;
    RecurseFn fn_;
    double uNew_ = 0.0, uOld_ = 0.0;
};

// Filters a sampled continuous signal (y, not held) through s^i / D(s), i = 0..q, assuming
// it is linear between samples (first-order hold).
class FohRunner {
public:
    // Filters v - offset (a shifted copy of a whole record would cost a page fault per 4 KiB).
    FohRunner(const Poly& den, double ts, const Vec& v, double offset = 0.0);
    // out[i] = s^i/D v at the current sample, i = 0..q.
    void state(double* out) const {
        double top = v_(k_) - offset_;
        for (int j = 0; j < q_; ++j) {
            out[j] = x_[sz(q_ - 1 - j)];
            top -= den_[sz(q_ - j)] * out[j];
        }
        out[q_] = top;
    }
    void advance() {
        if (k_ + 1 >= v_.size()) {
            ++k_;
            return;
        }
        fn_(q_, phi_.data(), x_.data(), g0_.data(), v_(k_) - offset_, g1_.data(),
            v_(k_ + 1) - v_(k_), xn_.data());
        x_.swap(xn_);
        ++k_;
    }

private:
    int q_;
    Poly den_;
    const Vec& v_;
    double offset_;
    RowMat phi_;
    Vec g0_, g1_;
    std::vector<double> x_, xn_;
    RecurseFn fn_;
    Eigen::Index k_ = 0;
};

// Amplitude-normalized record shared by every stage: u and y relative to their rest levels
// and divided by their largest excursion, so counts in the tens of thousands and unit
// inputs condition the same. `initial` says what the model assumes before the record:
// Steady (u held at u[0] for ever, uRest = u[0]), Zero (at rest with u = 0, uRest = 0), or
// Estimate (uRest = u[0] and a free initial state).
struct Prepared {
    Vec u, y;
    double ts = 0.0;
    double uRest = 0.0, yRest = 0.0, su = 1.0, sy = 1.0;
    double yCentered2 = 0.0;  // |y - mean(y)|^2 in normalized units
    double y2 = 0.0;          // |y|^2 in normalized units
    bool estimateOffset = true;
    InitialCondition initial = InitialCondition::Steady;
    double maxDelay = 0.0;  // seconds
    bool freeState() const { return initial == InitialCondition::Estimate; }
};

// A model in normalized amplitude, time in seconds: y = c + B/A e^{-s tau} u (+ the free
// response of the state x0 of w = u/A, given at t = tau in power order, when estimated).
struct Model {
    Poly a;  // monic, degree n
    Poly b;  // degree m
    double tau = 0.0;
    double c = 0.0;
    Poly x0;             // empty: no free response
    double cost = kInf;  // |y - yhat|^2
};

// Validates data and structure (std::invalid_argument) and normalizes the record.
Prepared prepare(const IdentData& data, const Structure& s, const EstimationOptions& opt,
                 InitialCondition initial);
// A coarser copy for the starting-value searches: u averaged over each block of `stride`
// samples, y sampled at the block's start, so the copy keeps the ZOH convention.
Prepared decimated(const Prepared& p, int stride);

// Given A and the delay, B, the offset (and the free response) enter linearly: their
// least-squares values are the exact output-error optimum for that denominator.
Model projectNumerator(const Prepared& p, const Structure& s, const Poly& aSec, double tau);
// State-variable-filter least squares with the filter 1/(s + lambda)^n. `raw` receives the
// denominator before right-half-plane roots are mirrored.
std::optional<Poly> svfDenominator(const Prepared& p, const Structure& s, double lambda,
                                   Poly* raw = nullptr);
// Simplified refined instrumental variables (Young): the iterate of lowest output error.
Model srivc(const Prepared& p, const Structure& s, Model start, int maxIter,
            const EstimationOptions& opt, int* iterations);

// What the output-error refinement returns: the model, its iterations and deviations.
struct LmOutcome {
    Model model;
    int iterations = 0;
    bool converged = false;     // stopped by its convergence tests, not the iteration limit
    std::vector<double> stdev;  // physical time, normalized amplitude: num, den[1..], delay
    double offsetStd = 0.0;     // normalized amplitude
};
LmOutcome levenbergMarquardt(const Prepared& p, const Structure& s, const Model& start,
                             const EstimationOptions& opt, int maxIterations);

// One candidate of the multi-start search, before refinement.
struct Start {
    Model model;
    const char* kind = "";  // "srivc", "bandwidth", "reduced", "spectral"
};
// Starting models besides the primary SRIVC one, at most `count`, on the record `coarse`
// (from the SVF scan's other bandwidths, reduced-order fits and spectral placements).
struct SvfCandidate {
    double lambda = 0.0;
    Poly a, raw;
    double score = kInf;
};
std::vector<Start> extraStarts(const Prepared& coarse, const Structure& s, const Model& primary,
                               const std::vector<SvfCandidate>& scan, int count,
                               const EstimationOptions& opt);

}  // namespace piezo::ident::detail

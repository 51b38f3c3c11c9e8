// The estimator's orchestration: the SVF scan and the SRIVC start, the delay search, the
// multi-start output-error search, the choice of the initial condition, and the figures.
#include "ident/estimator.h"

#include "ident/estimation_detail.h"
#include "ident/lti.h"
#include "ident/model_table.h"
#include "math/enum_names.h"
#include "math/polynomial.h"

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace piezo::ident {

std::string Structure::label() const {
    return std::to_string(poles) + "p" + std::to_string(zeros) + "z" + (delay ? "+d" : "");
}

std::string Structure::spec() const {
    return std::to_string(poles) + ":" + std::to_string(zeros) + (delay ? ":d" : "");
}

constexpr math::EnumName<InitialCondition> kInitialConditionNames[] = {
    {InitialCondition::Zero, "zero"},
    {InitialCondition::Steady, "steady"},
    {InitialCondition::Estimate, "estimate"},
    {InitialCondition::Auto, "auto"},
};

const char* initialConditionName(InitialCondition c) {
    return math::nameOf(kInitialConditionNames, c);
}

std::optional<InitialCondition> parseInitialCondition(const std::string& text) {
    return math::valueOf(kInitialConditionNames, text);
}

namespace {

using namespace detail;

// Parameters d of a fit in convention p: coefficients, delay, offset, initial state.
int parameterCount(const Prepared& p, const Structure& s) {
    return s.parameterCount() + (p.estimateOffset ? 1 : 0) + (p.freeState() ? s.poles : 0);
}

// The criterion of a normalized cost on the full record (y's units restored).
double criterionOf(const Prepared& p, const Structure& s, double cost, Criterion c) {
    FitFigures f;
    f.samples = static_cast<int>(p.y.size());
    f.parameters = parameterCount(p, s);
    f.mse = cost * p.sy * p.sy / double(p.y.size());
    setInformationCriteria(&f);
    return criterionValue(f, c);
}

// Coarser copies of one record, made on first use.
class Copies {
public:
    explicit Copies(const Prepared& p)
        : p_(p), maxStride_(std::max<int>(1, static_cast<int>(p.y.size() / 2000))) {}
    int maxStride() const { return maxStride_; }
    const Prepared& full() const { return p_; }
    const Prepared& get(int stride) {
        stride = std::clamp(stride, 1, maxStride_);
        if (stride == 1)
            return p_;
        auto it = copies_.find(stride);
        if (it == copies_.end())
            it = copies_.emplace(stride, decimated(p_, stride)).first;
        return it->second;
    }
    int strideFor(double seconds) const {
        return static_cast<int>(std::min<double>(maxStride_, std::floor(seconds / p_.ts)));
    }

private:
    const Prepared& p_;
    int maxStride_;
    std::map<int, Prepared> copies_;
};

// 1. Equation-error starts over a grid of filter bandwidths, judged by the output error
// on copies fine enough for each filter (scores are fractions of each copy's own output
// variation, which all estimate the same continuous-time misfit). From the slowest filter
// up; once two in a row are far worse than the best, faster ones only weight the noise.
std::vector<SvfCandidate> svfScan(Copies& copies, const Structure& s,
                                  const EstimationOptions& opt) {
    const Prepared& p = copies.full();
    std::vector<SvfCandidate> scan;
    const double span = double(p.y.size()) * p.ts;
    double bestScore = kInf;
    int worse = 0;
    for (double lambda = 1.0 / span; lambda < 0.5 / p.ts && worse < 2; lambda *= 2.5) {
        checkCancel(opt);
        const Prepared& rec = copies.get(copies.strideFor(0.05 / lambda));
        SvfCandidate c;
        c.lambda = lambda;
        const auto a = svfDenominator(rec, s, lambda, &c.raw);
        if (!a)
            continue;
        c.a = *a;
        const Model m = projectNumerator(rec, s, *a, 0.0);
        c.score = m.cost / std::max(rec.yCentered2, 1e-300);
        if (!std::isfinite(c.score))
            continue;
        scan.push_back(c);
        bestScore = std::min(bestScore, c.score);
        worse = c.score > 3.0 * bestScore ? worse + 1 : 0;
    }
    return scan;
}

double bestScore(const std::vector<SvfCandidate>& scan) {
    double b = kInf;
    for (const auto& c : scan)
        b = std::min(b, c.score);
    return b;
}

// The primary start: the scan's best -> SRIVC on the full record -> the delay search.
struct Primary {
    Model model, noDelay;
    int srivcIterations = 0;
};

Primary primaryStart(Copies& copies, const Structure& s, const std::vector<SvfCandidate>& scan,
                     const EstimationOptions& opt) {
    const Prepared& p = copies.full();
    Primary out;
    Poly a;
    double score = kInf;
    for (const auto& c : scan)
        if (c.score < score) {
            score = c.score;
            a = c.a;
        }
    if (a.empty()) {
        const double span = double(p.y.size()) * p.ts;
        a = {1.0};
        for (int i = 0; i < s.poles; ++i)
            a = math::poly::multiply(a, Poly{1.0, 10.0 / span});
    }
    // 2. SRIVC from the best start, on the full record.
    Model best = projectNumerator(p, s, a, 0.0);
    best = srivc(p, s, best, opt.srivcIterations, opt, &out.srivcIterations);
    // 3. The delay: a 1-D search over a doubling grid with the denominator held, each delay
    // scored against no delay on a copy fine enough to resolve it; then SRIVC there.
    out.noDelay = best;
    if (s.delay) {
        double bestRatio = 1.0, bestDelay = 0.0;
        std::map<int, double> noDelayCost;
        const double maxSamples = p.maxDelay / p.ts;
        for (double samples = 0.25; samples <= maxSamples; samples *= 2.0) {
            checkCancel(opt);
            const int stride =
                std::clamp(copies.strideFor(0.5 * samples * p.ts), 1, copies.maxStride());
            const Prepared& rec = copies.get(stride);
            auto base = noDelayCost.find(stride);
            if (base == noDelayCost.end())
                base =
                    noDelayCost.emplace(stride, projectNumerator(rec, s, best.a, 0.0).cost).first;
            const Model m = projectNumerator(rec, s, best.a, samples * p.ts);
            const double ratio = m.cost / std::max(base->second, 1e-300);
            if (ratio < bestRatio) {
                bestRatio = ratio;
                bestDelay = samples * p.ts;
            }
        }
        if (bestDelay > 0.0) {
            const Model atDelay = projectNumerator(p, s, best.a, bestDelay);
            if (atDelay.cost < best.cost)
                best = srivc(p, s, atDelay, opt.srivcIterations, opt, &out.srivcIterations);
        }
    }
    out.model = best;
    return out;
}

// Output-error refinement that honours allowUnstable: an unstable optimum is replaced by
// the constrained search from the (stabilized) start.
LmOutcome refineOnce(const Prepared& p, const Structure& s, const Model& start,
                     const EstimationOptions& opt, int maxIterations) {
    LmOutcome lm = levenbergMarquardt(p, s, start, opt, maxIterations);
    if (opt.allowUnstable || opt.enforceStability || allRootsStable(lm.model.a))
        return lm;
    EstimationOptions constrained = opt;
    constrained.enforceStability = true;
    Model st = start;
    if (!allRootsStable(st.a))
        st = projectNumerator(p, s, stabilized(st.a), st.tau);
    LmOutcome c = levenbergMarquardt(p, s, st, constrained, maxIterations);
    c.iterations += lm.iterations;
    return c;
}

// The full refinement of the primary start, with the undelayed fallback.
LmOutcome refinePrimary(const Prepared& p, const Structure& s, const Primary& primary,
                        const EstimationOptions& opt) {
    LmOutcome lm = refineOnce(p, s, primary.model, opt, opt.maxIterations);
    if (s.delay && primary.model.tau > 0.0 && lm.model.cost > primary.noDelay.cost) {
        // The delay grid led into a basin worse than the undelayed start; the structure
        // contains that model (tau = 0), so its optimum must be at least as good.
        LmOutcome fromZero = refineOnce(p, s, primary.noDelay, opt, opt.maxIterations);
        fromZero.iterations += lm.iterations;
        if (fromZero.model.cost < lm.model.cost)
            lm = std::move(fromZero);
        else
            lm.iterations = fromZero.iterations;
    }
    return lm;
}

bool better(const LmOutcome& a, const LmOutcome& b, bool allowUnstable) {
    if (!std::isfinite(b.model.cost))
        return std::isfinite(a.model.cost);
    if (!allowUnstable) {
        const bool sa = allRootsStable(a.model.a), sb = allRootsStable(b.model.a);
        if (sa != sb)
            return sa;
    }
    return a.model.cost < b.model.cost;
}

// What the search in one convention found, with the start statistics.
struct Searched {
    LmOutcome lm;
    int srivcIterations = 0;
    int starts = 1, converged = 0, atBest = 0;
};

// Runs fn(i) for i = 0..count-1 on up to `threads` threads; rethrows the first failure.
template <class Fn>
void parallelFor(int count, int threads, Fn fn) {
    threads = std::clamp(threads, 1, std::max(1, count));
    if (threads == 1) {
        for (int i = 0; i < count; ++i)
            fn(i);
        return;
    }
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::mutex m;
    auto worker = [&] {
        for (int i = next++; i < count; i = next++) {
            try {
                fn(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(m);
                if (!failure)
                    failure = std::current_exception();
                next = count;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(worker);
    worker();
    for (auto& t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

// The multi-start search in one convention (never Estimate): every start refined by LM
// on a copy fine enough for its dynamics, the best one (stable unless allowed otherwise)
// refined on the full record.
Searched search(Copies& copies, const Structure& s, const std::vector<SvfCandidate>& scan,
                const EstimationOptions& opt) {
    const Prepared& p = copies.full();
    const Primary primary = primaryStart(copies, s, scan, opt);
    Searched out;
    out.srivcIterations = primary.srivcIterations;
    if (opt.starts <= 1) {
        out.lm = refinePrimary(p, s, primary, opt);
        out.converged = out.lm.converged ? 1 : 0;
        out.atBest = 1;
        return out;
    }
    // The copy for the starts only has to rank their basins: about three samples per
    // radian of the fastest pole found so far, and at least 400 samples.
    double fastest = 0.0;
    for (const auto& r : math::polynomialRoots(primary.model.a))
        fastest = std::max(fastest, std::abs(r));
    const int maxStride = std::max<int>(1, static_cast<int>(p.y.size() / 400));
    const int stride =
        fastest > 0.0
            ? std::clamp(static_cast<int>(std::floor(0.3 / (fastest * p.ts))), 1, maxStride)
            : maxStride;
    std::optional<Prepared> own;
    if (stride > copies.maxStride())
        own.emplace(decimated(p, stride));
    const Prepared& coarse = own ? *own : copies.get(stride);
    std::vector<Start> starts{{primary.model, "srivc"}};
    for (auto& st : extraStarts(coarse, s, primary.model, scan, opt.starts - 1, opt))
        starts.push_back(std::move(st));
    const int count = static_cast<int>(starts.size());
    std::vector<LmOutcome> refined(static_cast<std::size_t>(count));
    const int coarseIterations = stride == 1 ? opt.maxIterations : 20;
    parallelFor(count, opt.threads, [&](int i) {
        refined[sz(i)] = refineOnce(coarse, s, starts[sz(i)].model, opt, coarseIterations);
    });
    int best = 0;
    for (int i = 1; i < count; ++i)
        if (better(refined[sz(i)], refined[sz(best)], opt.allowUnstable))
            best = i;
    out.starts = count;
    const double bestCost = refined[sz(best)].model.cost;
    for (const auto& r : refined) {
        out.converged += r.converged ? 1 : 0;
        out.atBest += r.model.cost <= bestCost * (1.0 + 1e-3) + 1e-300 ? 1 : 0;
    }
    if (stride == 1) {
        // The starts were refined on the full record already.
        out.lm = refined[sz(best)];
        if (best == 0 && s.delay && primary.model.tau > 0.0 &&
            out.lm.model.cost > primary.noDelay.cost) {
            LmOutcome z = refinePrimary(p, s, primary, opt);
            if (better(z, out.lm, opt.allowUnstable))
                out.lm = z;
        }
        return out;
    }
    out.lm = refinePrimary(p, s, primary, opt);
    // Another basin that wins on the coarse copy by more than noise-level progress there
    // (a relative 1/N of the copy) is refined on the full record too.
    const double margin = 1.0 - 1.0 / double(coarse.y.size());
    const bool primaryEligible = opt.allowUnstable || allRootsStable(refined[0].model.a) ||
                                 !allRootsStable(refined[sz(best)].model.a);
    if (best != 0 &&
        (!primaryEligible || refined[sz(best)].model.cost < refined[0].model.cost * margin)) {
        // Another basin won on the coarse copy: refine it on the full record too.
        const Model& m = refined[sz(best)].model;
        const Model st = projectNumerator(p, s, m.a, m.tau);
        LmOutcome other = refineOnce(p, s, st, opt, opt.maxIterations);
        other.iterations += out.lm.iterations;
        if (better(other, out.lm, opt.allowUnstable))
            out.lm = other;
        else
            out.lm.iterations = other.iterations;
    }
    return out;
}

// The initial state of a free-state convention, in physical units of w = (u - uRest)/A.
std::vector<double> physicalState(const Prepared& p, const Model& m) {
    std::vector<double> x = m.x0;
    for (double& v : x)
        v *= p.su;
    return x;
}

// An estimated initial state describes how the record starts when its free response stays
// within twice the span the record's output covers. On a slow mode a free
// state can otherwise trade the model's level against a huge decaying start, which fits
// creep better and says nothing true about the plant. Seen on a step 0 -> 60 V that
// opened in creep after a sweep: a 2p1z with offset 9.8e6 counts, a start of -9.8e6
// counts and a DC gain of -374 counts/code, on a record spanning 3.4e3..3.3e4 counts whose
// measured static gain is +1.11 (the `steady` 2p1z: +1.09).
bool freeResponseWithinRecord(const IdentData& data, const IdentifiedModel& m) {
    if (m.initialState.empty() || data.y.size() == 0)
        return true;
    const double span = data.y.maxCoeff() - data.y.minCoeff();
    const Eigen::VectorXd free =
        initialResponse(m.model, m.initialState, data.ts, static_cast<int>(data.y.size()));
    return free.allFinite() && free.cwiseAbs().maxCoeff() <= 2.0 * span;
}

IdentifiedModel assemble(const IdentData& data, const Structure& s, const Prepared& p,
                         const LmOutcome& lm, const Model& fallback) {
    IdentifiedModel result;
    result.structure = s;
    // LM only accepts steps that lower the exactly simulated cost of its start.
    const Model m = std::isfinite(lm.model.cost) ? lm.model : fallback;
    TransferFunction g;
    g.den = m.a;
    g.num = m.b;
    for (double& b : g.num)
        b *= p.sy / p.su;
    g.delay = m.tau;
    result.model = g;
    result.offset = p.yRest + p.sy * m.c;
    result.inputRest = p.uRest;
    result.initial = p.initial;
    if (p.freeState())
        result.initialState = physicalState(p, m);
    result.paramStd = lm.stdev;
    for (int idx = 0; idx <= s.zeros && idx < int(result.paramStd.size()); ++idx)
        result.paramStd[sz(idx)] *= p.sy / p.su;
    result.offsetStd = lm.offsetStd * p.sy;
    result.iterations = lm.iterations;
    result.stable = g.isStable();
    result.minimumPhase = g.isMinimumPhase();
    const Vec yhat = result.simulate(data.u, data.ts);
    result.figures = computeFigures(data.y, yhat, parameterCount(p, s));
    result.startBeyondRecord = p.freeState() && !freeResponseWithinRecord(data, result);
    result.residuals = analyzeResiduals(data.y - yhat, data.u);
    return result;
}

bool inputConstant(const IdentData& data) {
    return data.u.size() > 0 && preStepSamples(data.u) >= data.u.size();
}

// A record that opens with the input held for at least 10 samples while the output shows
// no trend there (slope t-statistic below 3) shows the system at rest in steady state:
// `auto` then reads it as `steady` and does not spend parameters on an initial state
// (which would otherwise absorb creep or drift into meaningless slow modes).
bool opensAtRest(const IdentData& data) {
    const int w = preStepSamples(data.u);
    if (w < 10 || w >= data.u.size())
        return false;
    const Eigen::VectorXd y = data.y.head(w);
    const double tm = 0.5 * (w - 1);
    double sxx = 0.0, sxy = 0.0;
    const double ym = y.mean();
    for (int k = 0; k < w; ++k) {
        sxx += (k - tm) * (k - tm);
        sxy += (k - tm) * (y(k) - ym);
    }
    const double b = sxy / sxx;
    double sse = 0.0;
    for (int k = 0; k < w; ++k) {
        const double r = y(k) - ym - b * (k - tm);
        sse += r * r;
    }
    const double se = std::sqrt(sse / std::max(1, w - 2) / sxx);
    return se > 0.0 ? std::fabs(b) < 3.0 * se : b == 0.0;
}

// The choice among conventions after the search in `w`: the estimated initial state is
// tried when asked for, or under Auto when its projection already beats w's criterion; Auto
// keeps it when the refined fit still does and its free response stays within the record.
struct Choice {
    const Prepared* p = nullptr;
    LmOutcome lm;
    std::optional<IdentifiedModel> model;  // assembled already (Auto's check of the state)
};

Choice withEstimatedState(const IdentData& data, const Structure& s, const EstimationOptions& opt,
                          const Prepared& w, const LmOutcome& lm, InitialCondition want,
                          std::optional<Prepared>* storage) {
    Choice c{&w, lm, std::nullopt};
    if (want != InitialCondition::Estimate && want != InitialCondition::Auto)
        return c;
    if (inputConstant(data) || (want == InitialCondition::Auto && opensAtRest(data)))
        return c;
    if (want == InitialCondition::Auto &&
        data.y.size() < parameterCount(w, s) + (w.freeState() ? 0 : s.poles) + 2)
        return c;  // too short for the extra parameters
    storage->emplace(prepare(data, s, opt, InitialCondition::Estimate));
    const Prepared& pe = **storage;
    const Model proj = projectNumerator(pe, s, lm.model.a, lm.model.tau);
    const double kw = criterionOf(w, s, lm.model.cost, opt.criterion);
    // An exact fit (at the simulation's rounding floor) is never improved on.
    const bool exact = lm.model.cost <= 1e-20 * w.yCentered2;
    if (want == InitialCondition::Auto &&
        (exact || !(criterionOf(pe, s, proj.cost, opt.criterion) < kw)))
        return c;
    LmOutcome le = refineOnce(pe, s, proj, opt, opt.maxIterations);
    le.iterations += lm.iterations;
    if (want == InitialCondition::Estimate)
        return {&pe, le, std::nullopt};
    if (!(criterionOf(pe, s, le.model.cost, opt.criterion) < kw))
        return c;
    IdentifiedModel m = assemble(data, s, pe, le, proj);
    if (m.startBeyondRecord)
        return c;
    return {&pe, le, std::move(m)};
}

// The conventions a search may use for `want`, and the one to search in.
std::vector<InitialCondition> searchConventions(const IdentData& data, InitialCondition want) {
    switch (want) {
        case InitialCondition::Zero:
            return {InitialCondition::Zero};
        case InitialCondition::Steady:
        case InitialCondition::Estimate:
            return {InitialCondition::Steady};
        case InitialCondition::Auto:
            break;
    }
    if (inputConstant(data))  // a step at sample 0 from rest is the only reading
        return {InitialCondition::Zero};
    if (opensAtRest(data))
        return {InitialCondition::Steady};
    return {InitialCondition::Steady, InitialCondition::Zero};
}

void checkInput(const IdentData& data, InitialCondition want) {
    if (inputConstant(data) && want != InitialCondition::Zero && want != InitialCondition::Auto)
        throw std::invalid_argument(
            std::string("the input never changes: with the initial condition '") +
            initialConditionName(want) +
            "' there is nothing to identify (a step at sample 0 from rest needs 'zero')");
}

}  // namespace

void setInformationCriteria(FitFigures* f) {
    const double nn = double(f->samples), d = double(f->parameters);
    if (!(nn > 0.0)) {
        f->fpe = f->aic = f->aicc = f->bic = kInf;
        return;
    }
    f->fpe = d < nn ? f->mse * (1.0 + d / nn) / (1.0 - d / nn) : kInf;
    const double logMse = std::log(std::max(f->mse, std::numeric_limits<double>::min()));
    const double gauss = nn * (std::log(2.0 * M_PI) + 1.0);
    f->aic = nn * logMse + 2.0 * d + gauss;
    f->aicc = nn - d - 1.0 > 0.0 ? f->aic + 2.0 * d * (d + 1.0) / (nn - d - 1.0) : kInf;
    f->bic = nn * logMse + d * std::log(nn) + gauss;
}

int preStepSamples(const Eigen::VectorXd& u) {
    if (u.size() == 0)
        return 1;
    const double range = u.maxCoeff() - u.minCoeff();
    const double tol = 1e-9 * (range > 0.0 ? range : 1.0);
    Eigen::Index k = 1;
    while (k < u.size() && std::fabs(u(k) - u(0)) <= tol)
        ++k;
    return static_cast<int>(k);
}

double r2PercentFromFit(double fitPercent) {
    const double miss = 1.0 - fitPercent / 100.0;
    return 100.0 * (1.0 - miss * miss);
}

int percentDecimals(double percent) {
    for (int decimals = 2; decimals <= 6 && percent < 100.0; ++decimals) {
        const double scale = std::pow(10.0, decimals);
        if (std::round(percent * scale) < 100.0 * scale)
            return decimals;
    }
    return 2;  // 100, or within half a millionth of it: "100.00"
}

FitFigures computeFigures(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat, int parameters) {
    FitFigures f;
    const Eigen::Index n = y.size();
    f.samples = static_cast<int>(n);
    f.parameters = parameters;
    if (n == 0 || yhat.size() != n)
        return f;
    const double sse = (y - yhat).squaredNorm();
    const double sst = (y.array() - y.mean()).matrix().squaredNorm();
    // A constant record (sst = 0) scores 100 when matched exactly and 0 otherwise, in both
    // measures (which keeps 1 - R^2 = (1 - fit)^2 there too).
    f.fitPercent = sst > 0.0 ? 100.0 * (1.0 - std::sqrt(sse / sst)) : (sse == 0.0 ? 100.0 : 0.0);
    f.r2Percent = sst > 0.0 ? 100.0 * (1.0 - sse / sst) : (sse == 0.0 ? 100.0 : 0.0);
    f.mse = sse / double(n);
    setInformationCriteria(&f);
    return f;
}

double IdentifiedModel::staticIntercept() const {
    const double k = model.dcGain();
    if (!std::isfinite(k))
        return std::numeric_limits<double>::quiet_NaN();
    return offset - k * inputRest;
}

Eigen::VectorXd IdentifiedModel::simulate(const Eigen::VectorXd& u, double ts) const {
    if (u.size() == 0)
        return {};
    const double rest = initial == InitialCondition::Zero ? inputRest : u(0);
    const Eigen::VectorXd du = u.array() - rest;
    Eigen::VectorXd y = ident::simulate(model, du, ts, 0.0).array() + offset;
    if (initial == InitialCondition::Estimate && !initialState.empty())
        y += initialResponse(model, initialState, ts, static_cast<int>(u.size()));
    return y;
}

IdentifiedModel estimate(const IdentData& data, const Structure& structure,
                         const EstimationOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    if (options.starts < 1)
        throw std::invalid_argument("the number of starts must be at least 1, not " +
                                    std::to_string(options.starts));
    checkInput(data, options.initial);
    const auto conventions = searchConventions(data, options.initial);
    // Scan the filter bandwidths in every candidate convention (on coarse copies, cheap),
    // and search in the one whose best linear start explains the record better.
    std::vector<Prepared> preps;
    preps.reserve(conventions.size());
    for (auto c : conventions)
        preps.push_back(prepare(data, structure, options, c));
    std::vector<std::unique_ptr<Copies>> copies;
    std::vector<std::vector<SvfCandidate>> scans;
    int w = 0;
    for (std::size_t i = 0; i < preps.size(); ++i) {
        copies.push_back(std::make_unique<Copies>(preps[i]));
        scans.push_back(svfScan(*copies.back(), structure, options));
        if (bestScore(scans.back()) < bestScore(scans[sz(w)]))
            w = static_cast<int>(i);
    }
    const Searched found = search(*copies[sz(w)], structure, scans[sz(w)], options);
    std::optional<Prepared> estimated;
    Choice choice = withEstimatedState(data, structure, options, preps[sz(w)], found.lm,
                                       options.initial, &estimated);
    // (The fallback start only matters for a non-finite cost, which Auto never keeps.)
    IdentifiedModel result = choice.model
                                 ? std::move(*choice.model)
                                 : assemble(data, structure, *choice.p, choice.lm, found.lm.model);
    result.srivcIterations = found.srivcIterations;
    result.starts = found.starts;
    result.startsConverged = found.converged;
    result.startsAtBest = found.atBest;
    result.wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

IdentifiedModel refine(const IdentData& data, const Structure& structure,
                       const TransferFunction& start, const EstimationOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    checkInput(data, options.initial);
    if (start.poles() != structure.poles || start.den.empty())
        throw std::invalid_argument("the start has " + std::to_string(start.poles()) +
                                    " poles, the structure " + std::to_string(structure.poles));
    Poly a = start.den;
    for (double& c : a)
        c /= start.den[0];
    const double tau = structure.delay ? start.delay : 0.0;
    const auto conventions = searchConventions(data, options.initial);
    std::vector<Prepared> preps;
    for (auto c : conventions)
        preps.push_back(prepare(data, structure, options, c));
    int w = 0;
    std::vector<Model> projected;
    for (std::size_t i = 0; i < preps.size(); ++i) {
        projected.push_back(projectNumerator(preps[i], structure, a, tau));
        if (criterionOf(preps[i], structure, projected[i].cost, options.criterion) <
            criterionOf(preps[sz(w)], structure, projected[sz(w)].cost, options.criterion))
            w = static_cast<int>(i);
    }
    const LmOutcome lm =
        refineOnce(preps[sz(w)], structure, projected[sz(w)], options, options.maxIterations);
    std::optional<Prepared> estimated;
    Choice choice =
        withEstimatedState(data, structure, options, preps[sz(w)], lm, options.initial, &estimated);
    IdentifiedModel result =
        choice.model ? std::move(*choice.model)
                     : assemble(data, structure, *choice.p, choice.lm, projected[sz(w)]);
    result.startsConverged = lm.converged ? 1 : 0;
    result.startsAtBest = 1;
    result.wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

FitFigures validate(const IdentifiedModel& model, const IdentData& data, ValidationOffset mode,
                    Eigen::VectorXd* yhatOut) {
    if (data.u.size() != data.y.size() || data.u.size() == 0)
        throw std::invalid_argument("validation data: u and y must have the same, non-zero length");
    if (!(data.ts > 0.0))
        throw std::invalid_argument("validation data: the sample time must be positive");
    const bool zero = model.initial == InitialCondition::Zero;
    const double rest = zero ? model.inputRest : data.u(0);
    const Vec du = data.u.array() - rest;
    Vec yhat = ident::simulate(model.model, du, data.ts, 0.0);
    const Eigen::Index n = data.y.size();
    const int order = model.model.poles();
    // The level: refit, or the model's static map at the rest input.
    double level = 0.0;
    const bool refit = mode == ValidationOffset::Refit;
    if (!refit) {
        level = model.model.dcGain() * rest + model.staticIntercept();
        if (!std::isfinite(level))
            level = model.offset;
    }
    if (model.initial == InitialCondition::Estimate && order > 0 && n > order + 1) {
        // The initial state belongs to its record: estimate this record's by least squares
        // (with the level, when it is refit), as the model's own fit did.
        const int k = order + (refit ? 1 : 0);
        Mat x(n, k);
        for (int j = 0; j < order; ++j) {
            std::vector<double> e(sz(order), 0.0);
            e[sz(j)] = 1.0;
            x.col(j) = initialResponse(model.model, e, data.ts, static_cast<int>(n));
        }
        if (refit)
            x.col(order).setOnes();
        const Vec target = data.y - yhat - Vec::Constant(n, level);
        const Vec theta = solveScaled(x.transpose() * x, x.transpose() * target);
        if (theta.allFinite())
            yhat += x * theta;
    } else if (refit) {
        level = (data.y - yhat).mean();
    }
    yhat.array() += level;
    const int d =
        model.figures.parameters > 0 ? model.figures.parameters : model.structure.parameterCount();
    if (yhatOut)
        *yhatOut = yhat;
    return computeFigures(data.y, yhat, d);
}

}  // namespace piezo::ident

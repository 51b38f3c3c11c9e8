// The multi-start candidates of the output-error search: SRIVC from the SVF scan's other
// filter bandwidths, reduced-order starts from a higher-order equation-error fit, and
// pole placements around the dominant frequencies of the record's spectrum. All are
// deterministic (a fixed-seed generator per structure) and stable.
#include "ident/estimation_detail.h"
#include "math/polynomial.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

namespace piezo::ident::detail {

namespace {

using Cplx = std::complex<double>;

// Peaks of the empirical frequency response |DFT(dy)| / |DFT(du)| on a logarithmic grid:
// differences make a step an impulse, so a record that ends at rest gives G(j omega).
struct Spectrum {
    double lo = 0.0, hi = 0.0;  // rad/s, the band of the grid
    std::vector<double> peaks;  // rad/s, strongest first
};

// |DFT(dy)(w)| / |DFT(du)(w)| of the record.
double responseAt(const Prepared& p, double w) {
    Cplx yu(0.0, 0.0), uu(0.0, 0.0);
    const Cplx step = std::polar(1.0, -w * p.ts);
    Cplx rot(1.0, 0.0);
    for (Eigen::Index k = 1; k < p.y.size(); ++k) {
        rot *= step;
        yu += (p.y(k) - p.y(k - 1)) * rot;
        uu += (p.u(k) - p.u(k - 1)) * rot;
    }
    return std::abs(uu) > 0.0 ? std::abs(yu) / std::abs(uu) : 0.0;
}

Spectrum spectrumOf(const Prepared& p) {
    Spectrum sp;
    const Eigen::Index n = p.y.size();
    const double span = double(n) * p.ts;
    sp.lo = 4.0 * M_PI / span;
    sp.hi = 0.8 * M_PI / p.ts;
    if (n < 16 || !(sp.hi > sp.lo))
        return sp;
    const int grid = 48;
    std::vector<double> w(grid), mag(grid);
    for (int i = 0; i < grid; ++i) {
        w[sz(i)] = sp.lo * std::pow(sp.hi / sp.lo, double(i) / (grid - 1));
        mag[sz(i)] = responseAt(p, w[sz(i)]);
    }
    std::vector<std::pair<double, double>> peaks;
    for (int i = 1; i + 1 < grid; ++i)
        if (mag[sz(i)] > mag[sz(i - 1)] && mag[sz(i)] >= mag[sz(i + 1)]) {
            // A resonance is narrower than the grid: two finer scans locate its peak.
            double lo = w[sz(i - 1)], hi = w[sz(i + 1)], best = w[sz(i)], top = mag[sz(i)];
            for (int pass = 0; pass < 2; ++pass) {
                for (int j = 0; j <= 16; ++j) {
                    const double x = lo * std::pow(hi / lo, j / 16.0);
                    const double v = responseAt(p, x);
                    if (v > top) {
                        top = v;
                        best = x;
                    }
                }
                const double r = std::pow(hi / lo, 1.0 / 16.0);
                lo = best / r;
                hi = best * r;
            }
            peaks.push_back({top, best});
        }
    std::sort(peaks.begin(), peaks.end(), [](auto a, auto b) { return a.first > b.first; });
    for (std::size_t i = 0; i < peaks.size() && i < 3; ++i)
        sp.peaks.push_back(peaks[i].second);
    return sp;
}

// Groups roots into real ones and conjugate pairs and lists every choice of n of them.
void subsets(const std::vector<std::vector<Cplx>>& units, std::size_t from, int left,
             std::vector<Cplx>* current, std::vector<std::vector<Cplx>>* out) {
    if (left == 0) {
        out->push_back(*current);
        return;
    }
    for (std::size_t i = from; i < units.size(); ++i) {
        const int size = static_cast<int>(units[i].size());
        if (size > left)
            continue;
        current->insert(current->end(), units[i].begin(), units[i].end());
        subsets(units, i + 1, left - size, current, out);
        current->resize(current->size() - units[i].size());
    }
}

bool isNew(const std::vector<Start>& have, const Model& primary, const Poly& a) {
    if (sameRoots(primary.a, a, 1e-2))
        return false;
    for (const auto& s : have)
        if (sameRoots(s.model.a, a, 1e-2))
            return false;
    return true;
}

}  // namespace

std::vector<Start> extraStarts(const Prepared& coarse, const Structure& s, const Model& primary,
                               const std::vector<SvfCandidate>& scan, int count,
                               const EstimationOptions& opt) {
    std::vector<Start> out;
    if (count <= 0)
        return out;
    const int n = s.poles, m = s.zeros;
    auto add = [&](const Poly& a, const char* kind) {
        if (static_cast<int>(out.size()) >= count || a.size() != sz(n + 1) ||
            !isNew(out, primary, a))
            return;
        for (double c : a)
            if (!std::isfinite(c))
                return;
        Model md = projectNumerator(coarse, s, a, primary.tau);
        if (std::isfinite(md.cost))
            out.push_back({md, kind});
    };

    // 1. SRIVC from the next-best filter bandwidths of the SVF scan (coarse record).
    std::vector<SvfCandidate> byScore = scan;
    std::sort(byScore.begin(), byScore.end(),
              [](const auto& a, const auto& b) { return a.score < b.score; });
    std::vector<Poly> bandwidthStarts;
    for (std::size_t i = 1; i < byScore.size() && bandwidthStarts.size() < 2; ++i) {
        checkCancel(opt);
        Model st = projectNumerator(coarse, s, byScore[i].a, primary.tau);
        int it = 0;
        st = srivc(coarse, s, st, 6, opt, &it);
        bandwidthStarts.push_back(st.a);
    }
    // An unstable plant (closed-loop data) needs an unstable start when unstable models
    // may be kept: the scan's best denominator before its roots were mirrored.
    if (!opt.enforceStability && opt.allowUnstable && !byScore.empty() &&
        !allRootsStable(byScore[0].raw))
        add(byScore[0].raw, "unmirrored");

    // 2. Reduced-order starts: every choice of n poles of an (n+2)-pole SVF fit.
    std::vector<Model> reduced;
    if (n + 2 <= 8 && !byScore.empty()) {
        const Structure big{n + 2, std::min(m + 2, n + 1), false};
        if (const auto a = svfDenominator(coarse, big, byScore[0].lambda)) {
            const auto roots = math::polynomialRoots(*a);
            std::vector<std::vector<Cplx>> units;
            for (std::size_t i = 0; i < roots.size(); ++i) {
                if (std::fabs(roots[i].imag()) <= 1e-12 * std::abs(roots[i])) {
                    units.push_back({Cplx(roots[i].real(), 0.0)});
                } else if (roots[i].imag() > 0.0) {
                    units.push_back({roots[i], std::conj(roots[i])});
                }
            }
            std::vector<Cplx> cur;
            std::vector<std::vector<Cplx>> choices;
            subsets(units, 0, n, &cur, &choices);
            for (const auto& c : choices) {
                checkCancel(opt);
                reduced.push_back(
                    projectNumerator(coarse, s, math::polynomialFromRoots(c), primary.tau));
            }
            std::sort(reduced.begin(), reduced.end(),
                      [](const Model& a, const Model& b) { return a.cost < b.cost; });
        }
    }
    // Interleave the kinds so that a small start budget still sees each of them.
    if (!bandwidthStarts.empty())
        add(bandwidthStarts[0], "bandwidth");
    if (!reduced.empty())
        add(reduced[0].a, "reduced");
    if (bandwidthStarts.size() > 1)
        add(bandwidthStarts[1], "bandwidth");
    if (reduced.size() > 1)
        add(reduced[1].a, "reduced");

    // 3. Pole placements around the spectrum's peaks (resonances), damping log-uniform.
    const Spectrum sp = spectrumOf(coarse);
    if (!(sp.hi > sp.lo))
        return out;
    // First a lightly damped pair at each peak (the other poles real, spread over the
    // band), then random placements.
    for (double zeta : {0.01, 0.1})
        for (double wp : sp.peaks) {
            if (n < 2)
                break;
            std::vector<Cplx> roots{Cplx(-zeta * wp, wp * std::sqrt(1.0 - zeta * zeta))};
            roots.push_back(std::conj(roots[0]));
            for (int i = 2; i < n; ++i)
                roots.push_back(Cplx(-sp.lo * std::pow(sp.hi / sp.lo, (i - 1.0) / (n - 1.0)), 0.0));
            add(math::polynomialFromRoots(roots), "peak");
        }
    std::mt19937_64 rng(0x5eed0000u + static_cast<unsigned>(100 * n + 10 * m + (s.delay ? 1 : 0)));
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> jitter(0.0, 0.15);
    auto logUniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, uni(rng)); };
    for (int attempt = 0; attempt < 4 * count && static_cast<int>(out.size()) < count; ++attempt) {
        checkCancel(opt);
        std::vector<Cplx> roots;
        while (static_cast<int>(roots.size()) < n) {
            const bool atPeak = !sp.peaks.empty() && uni(rng) < 0.7;
            const double w = atPeak ? sp.peaks[std::min<std::size_t>(
                                          sp.peaks.size() - 1,
                                          static_cast<std::size_t>(uni(rng) * sp.peaks.size()))] *
                                          std::exp(jitter(rng))
                                    : logUniform(sp.lo, sp.hi);
            if (n - static_cast<int>(roots.size()) >= 2 && (atPeak || uni(rng) < 0.5)) {
                const double zeta = logUniform(0.01, 0.7);
                const Cplx r(-zeta * w, w * std::sqrt(1.0 - zeta * zeta));
                roots.push_back(r);
                roots.push_back(std::conj(r));
            } else {
                roots.push_back(Cplx(-w, 0.0));
            }
        }
        add(math::polynomialFromRoots(roots), "spectral");
    }
    return out;
}

}  // namespace piezo::ident::detail

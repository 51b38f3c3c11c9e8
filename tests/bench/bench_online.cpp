// Cost and accuracy of one online-model fit (core/session/online_model.h): a 60 s window at
// 100 Hz (6000 samples) of a staircase, opening mid-motion, through the same window check
// and options as OnlineModel (without its worker thread).
//   build/tests/bench/bench_online --benchmark_counters_tabular=true
#include "ident/transfer_function.h"
#include "protocol/contract.h"
#include "session/online_model.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace piezo;

namespace {

// The plant of tests/session: DC gain 1.3 counts per code, poles -0.5 and -1, zero -2.
const ident::TransferFunction kPlant{{0.325, 0.65}, {1, 1.5, 0.5}, 0.0};

// 300 s of the online model's staircase (20 .. 100 V up and down, 5 s per level) after
// 5 s at 0 V, sampled at 100 Hz, counts rounded as the sensor does, with Gaussian noise.
std::vector<data::Sample> record(double noiseCounts) {
    const double ts = 0.01;
    const Eigen::Index n = 30000;
    const double levels[] = {20, 40, 60, 80, 100, 80, 60, 40, 20};
    Eigen::VectorXd u(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        const double t = k * ts;
        u[k] = t < 5 ? 0 : protocol::voltsToCode(levels[static_cast<int>((t - 5) / 5) % 9]);
    }
    const Eigen::VectorXd y = ident::simulate(kPlant, u, ts, 0.0);
    std::mt19937_64 rng(1);
    std::normal_distribution<double> noise(0.0, noiseCounts > 0 ? noiseCounts : 1.0);
    std::vector<data::Sample> out(static_cast<std::size_t>(n));
    for (Eigen::Index k = 0; k < n; ++k) {
        auto& s = out[static_cast<std::size_t>(k)];
        s.t = k * ts;
        s.volts = protocol::codeToVolts(static_cast<std::int32_t>(u[k]));
        s.counts = std::round(y[k] + (noiseCounts > 0 ? noise(rng) : 0.0));
    }
    return out;
}

}  // namespace

// Args: initial condition (0 estimate, 1 auto, 2 steady), starts, sensor noise (counts RMS), and
// whether the window opens where windowRecord opens it (1: at the end of a held level) or
// at its first sample (0). Each iteration fits the next of eight windows of 60 s ending
// at 75.3, 88.6, ... s (every phase of the 5 s levels); the counters are the worst over
// the windows fitted.
static void BM_OnlineFit60s(benchmark::State& state) {
    const auto rec = record(static_cast<double>(state.range(2)));
    ident::EstimationOptions o = session::onlineEstimationOptions();
    const ident::InitialCondition initial[] = {ident::InitialCondition::Estimate,
                                               ident::InitialCondition::Auto,
                                               ident::InitialCondition::Steady};
    o.initial = initial[state.range(0)];
    o.starts = static_cast<int>(state.range(1));
    const bool aligned = state.range(3) != 0;
    std::vector<ident::IdentData> windows;
    for (int j = 0; j < 8; ++j) {
        const auto end = static_cast<std::size_t>(7530 + 1330 * j);
        const std::vector<data::Sample> w(rec.begin() + static_cast<long>(end - 6000),
                                          rec.begin() + static_cast<long>(end + 1));
        QString why;
        auto d = session::windowRecord(w, &why);
        if (!d) {
            state.SkipWithError(why.toStdString().c_str());
            return;
        }
        if (!aligned) {
            d->u.resize(static_cast<Eigen::Index>(w.size()));
            d->y.resize(static_cast<Eigen::Index>(w.size()));
            for (std::size_t k = 0; k < w.size(); ++k) {
                d->u[static_cast<Eigen::Index>(k)] = protocol::voltsToCode(w[k].volts);
                d->y[static_cast<Eigen::Index>(k)] = w[k].counts;
            }
        }
        windows.push_back(*d);
    }
    double minFit = 100, maxGainErr = 0, maxPoleErr = 0;
    std::size_t j = 0;
    for (auto _ : state) {
        const ident::IdentifiedModel m = ident::estimate(windows[j], {2, 1, false}, o);
        j = (j + 1) % windows.size();
        minFit = std::min(minFit, m.figures.fitPercent);
        maxGainErr = std::max(maxGainErr, std::abs(m.model.dcGain() / 1.3 - 1) * 100);
        maxPoleErr =
            std::max(maxPoleErr, std::abs(session::dominantPole(m.model).real() / -0.5 - 1) * 100);
    }
    state.counters["min_fit_pct"] = minFit;
    state.counters["dc_err_pct"] = maxGainErr;
    state.counters["pole_err_pct"] = maxPoleErr;
    state.SetLabel(std::string(ident::initialConditionName(o.initial)) + ", " +
                   std::to_string(o.starts) + " starts, noise " + std::to_string(state.range(2)) +
                   (aligned ? ", aligned" : ", first sample"));
}
BENCHMARK(BM_OnlineFit60s)
    ->Args({0, 3, 0, 1})  // what OnlineModel runs
    ->Args({1, 3, 0, 1})
    ->Args({2, 3, 0, 1})
    ->Args({0, 8, 0, 1})
    ->Args({0, 3, 0, 0})
    ->Args({1, 3, 0, 0})
    ->Args({0, 3, 12, 1})
    ->Args({1, 3, 12, 1})
    ->Iterations(16)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

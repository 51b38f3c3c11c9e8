// Speed of the identification engine: the ZOH simulator's step() and the model table.
//   build-ident/tests/bench/bench_ident --benchmark_counters_tabular=true
#include "ident/model_table.h"
#include "ident/transfer_function.h"
#include "support/paper_models.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace piezo::ident;

namespace {

// The paper's dynamic test (DAC step 15322 -> 44927 after 1 s, eq. (1) plant, 30 dB white
// noise) lasting 300 s with N samples: N = 30,000 is the paper's 10 ms sampling.
IdentData paperRecord(int samples) {
    const TransferFunction g = piezo::test::eq1();
    IdentData d;
    d.ts = 300.0 / samples;
    d.u = Eigen::VectorXd::Constant(samples, 44927.0);
    const int pre = std::max(1, static_cast<int>(std::lround(1.0 / d.ts)));
    d.u.head(pre).setConstant(15322.0);
    d.y = simulate(g, d.u, d.ts, 15322.0).array() - 2634.6;
    const double sigma = std::sqrt((d.y.array() - d.y.mean()).square().mean() / 1000.0);
    std::mt19937_64 rng(1);
    std::normal_distribution<double> n(0.0, sigma);
    for (Eigen::Index k = 0; k < d.y.size(); ++k)
        d.y(k) += n(rng);
    return d;
}

}  // namespace

// 10,000 steps of a third-order model with a fractional delay: the virtual controller's
// plant and the closed-loop simulations run exactly this loop.
static void BM_ZohStep10k(benchmark::State& state) {
    const TransferFunction g{{-0.0175, 0.0021}, {1, 0.1602, 0.0286, 0.0016}, 0.0137};
    ZohSimulator sim(g, 0.01);
    for (auto _ : state) {
        sim.reset(0.0);
        double acc = 0.0;
        for (int k = 0; k < 10000; ++k)
            acc += sim.step(k < 100 ? 0.0 : 1.0);
        benchmark::DoNotOptimize(acc);
    }
    state.SetItemsProcessed(state.iterations() * 10000);
}
BENCHMARK(BM_ZohStep10k)->Unit(benchmark::kMicrosecond);

// One structure (the paper's choice, 2p1z) on the 30,000-sample record, one thread, with
// the default options (initial condition auto, 8 starts).
static void BM_Estimate2p1z(benchmark::State& state) {
    const IdentData d = paperRecord(30000);
    for (auto _ : state)
        benchmark::DoNotOptimize(estimate(d, Structure{2, 1, false}));
}
BENCHMARK(BM_Estimate2p1z)->Unit(benchmark::kMillisecond);

// What the options cost: starts (1 or 8) x initial condition (0 steady, 1 auto, 2 estimate).
static void BM_Estimate2p1zOptions(benchmark::State& state) {
    const IdentData d = paperRecord(30000);
    EstimationOptions o;
    o.starts = static_cast<int>(state.range(0));
    const InitialCondition ic[] = {InitialCondition::Steady, InitialCondition::Auto,
                                   InitialCondition::Estimate};
    o.initial = ic[state.range(1)];
    for (auto _ : state)
        benchmark::DoNotOptimize(estimate(d, Structure{2, 1, false}, o));
    state.SetLabel(std::string(initialConditionName(o.initial)) + ", " + std::to_string(o.starts) +
                   " starts");
}
BENCHMARK(BM_Estimate2p1zOptions)
    ->Args({1, 0})
    ->Args({8, 0})
    ->Args({1, 1})
    ->Args({8, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond);

// The nine-structure `paper` table, parallel across structures, wall time.
static void BM_PaperTable(benchmark::State& state) {
    const IdentData d = paperRecord(static_cast<int>(state.range(0)));
    const auto structures = paperStructures();
    double wallMs = 0.0;
    for (auto _ : state) {
        const ModelTable t = identifyTable(d, structures);
        wallMs += t.wallMs;
        benchmark::DoNotOptimize(t.recommended);
    }
    state.SetComplexityN(state.range(0));
    // Linear cost shows as a constant here across N.
    state.counters["ms_per_1k_samples"] =
        wallMs / double(state.iterations()) / (double(state.range(0)) / 1000.0);
}
BENCHMARK(BM_PaperTable)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(30000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Complexity(benchmark::oN);

BENCHMARK_MAIN();

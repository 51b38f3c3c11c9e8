// Speed of the identification engine: the ZOH simulator's step() and, below, the model table.
#include "ident/transfer_function.h"

#include <benchmark/benchmark.h>

using namespace piezo::ident;

// 10,000 steps of the paper's 2p1z model with a fractional delay: the virtual controller's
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

BENCHMARK_MAIN();

// Cost of the control engine's hot paths: a closed-loop simulation (the GUI re-simulates
// on every slider move: 10,000 steps must take under 5 ms), one PID update and one
// Prandtl-Ishlinskii update (both run per servo tick in the virtual controller).
#include "control/closed_loop.h"
#include "control/loop_analysis.h"
#include "control/pid.h"
#include "control/prandtl_ishlinskii.h"
#include "control/reference_shaper.h"
#include "control/tuning.h"
#include "support/paper_models.h"

#include <benchmark/benchmark.h>

using namespace piezo;
using namespace piezo::control;

namespace {

const ident::TransferFunction kEq1 = piezo::test::eq1();

// A fresh response per run (its buffers allocated each time) and a response reused across
// runs, as the GUI keeps it.
void BM_ClosedLoopSimulation(benchmark::State& state) {
    LoopOptions o;
    o.ts = 0.1;
    o.duration = o.ts * static_cast<double>(state.range(0) - 1);
    const PidGains k = paperGains();
    for (auto _ : state) {
        LoopResponse r = simulateClosedLoop(kEq1, k, o);
        benchmark::DoNotOptimize(r.y.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ClosedLoopSimulation)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_ClosedLoopSimulationReused(benchmark::State& state) {
    LoopOptions o;
    o.ts = 0.1;
    o.duration = o.ts * static_cast<double>(state.range(0) - 1);
    const PidGains k = paperGains();
    LoopResponse r;
    for (auto _ : state) {
        simulateClosedLoop(kEq1, k, o, &r);
        benchmark::DoNotOptimize(r.y.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ClosedLoopSimulationReused)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// What a slider move costs in the GUI: the simulation, its metrics and the margins.
void BM_SimulationMetricsAndMargins(benchmark::State& state) {
    LoopOptions o;
    o.ts = 0.1;
    o.duration = 999.9;  // 10,000 samples
    const PidGains k = paperGains();
    LoopResponse r;
    for (auto _ : state) {
        simulateClosedLoop(kEq1, k, o, &r);
        const StepMetrics m = stepMetrics(r);
        const LoopMargins g = loopMargins(kEq1, k);
        benchmark::DoNotOptimize(m.settlingTime + g.ms);
    }
}
BENCHMARK(BM_SimulationMetricsAndMargins)->Unit(benchmark::kMillisecond);

void BM_PidUpdate(benchmark::State& state) {
    Pid pid(paperGains(), PidLimits{0, 150, 1000}, 0.001);
    double y = 0;
    for (auto _ : state) {
        const double u = pid.update(1.0, y);
        y += 1e-3 * (u - y);
        benchmark::DoNotOptimize(y);
    }
}
BENCHMARK(BM_PidUpdate);

// One servo sample of the 2dof design on eq. (1) at 1 kHz: the reference path (35
// impulses over 140 s of history, Fr of order 2, Fu constant) and the Pid.
void BM_TwoDofServoUpdate(benchmark::State& state) {
    const ident::TransferFunction eq1 = piezo::test::eq1();
    static const TuningResult design = tunePid(eq1, TuningMethod::TwoDof);
    Pid pid(design.gains, PidLimits{0, 65535, 0}, 0.001);
    ReferenceShaper shaper(design.reference, 0.001);
    shaper.reset(0);
    double y = 0, r = 0;
    long k = 0;
    for (auto _ : state) {
        if (++k % 100000 == 0)
            r = r == 0 ? 1000 : 0;
        const double u = servoUpdate(pid, shaper, r, y);
        y += 1e-4 * (u - y);
        benchmark::DoNotOptimize(y);
    }
}
BENCHMARK(BM_TwoDofServoUpdate);

void BM_PrandtlIshlinskiiUpdate(benchmark::State& state) {
    PrandtlIshlinskii pi = PrandtlIshlinskii::withLoopWidth(10, 150, 0.12);
    double x = 0, dx = 0.37;
    for (auto _ : state) {
        x += dx;
        if (x > 150 || x < 0)
            dx = -dx;
        benchmark::DoNotOptimize(pi.update(x));
    }
}
BENCHMARK(BM_PrandtlIshlinskiiUpdate);

}  // namespace

BENCHMARK_MAIN();

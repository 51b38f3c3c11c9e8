// Cost of the virtual PC/104's servo tick and jitter of its real-time loop.
#include "firmware/firmware.h"
#include "firmware/servo_loop.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>

using piezo::firmware::Firmware;
using piezo::firmware::FirmwareConfig;

// One servo tick of all 12 channels of the paper profile (plant + sensor noise).
// Real time at 1 kHz allows 1 ms per tick; the counter shows how many times faster.
static void BM_ServoTick12Channels(benchmark::State& state) {
    FirmwareConfig c;
    c.profile = state.range(0) ? "paper" : "linear:-0.024,5.7117e-4/1,0.0277,4.3183e-4";
    c.noiseRmsCounts = state.range(1) ? 12.0 : 0.0;
    Firmware fw(c);
    const int session = fw.openSession();
    for (int ch = 1; ch <= 12; ++ch)
        fw.execute(session, "SOUR" + std::to_string(ch) + ":VOLT 75");
    for (auto _ : state)
        fw.tick();
    state.counters["x_realtime_1kHz"] = benchmark::Counter(
        1e-3 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
// Args: nonlinear paper profile (1) or its linear part alone (0); sensor noise on/off.
BENCHMARK(BM_ServoTick12Channels)
    ->ArgNames({"paper", "noise"})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({0, 0});

// The real-time loop at speed 1 for two seconds, both ways: as an ordinary thread
// (realtime 0) and with SCHED_FIFO + mlockall asked for (realtime 1). Wake-up lateness
// against the absolute deadlines is reported as counters (microseconds); the label says
// what the system granted, so a refused request never passes for a real-time figure.
static void BM_ServoLoopJitter(benchmark::State& state) {
    const double rate = static_cast<double>(state.range(0));
    const bool realtime = state.range(1) != 0;
    for (auto _ : state) {
        FirmwareConfig c;
        c.servoRateHz = rate;
        Firmware fw(c);
        piezo::firmware::ServoLoop loop(fw, 1.0);
        loop.setRealtime(realtime);
        loop.start();
        std::this_thread::sleep_for(std::chrono::seconds(2));
        loop.stop();
        const auto j = loop.jitter();
        state.counters["late_mean_us"] = j.meanUs;
        state.counters["late_p99_us"] = j.p99Us;
        state.counters["late_max_us"] = j.maxUs;
        state.counters["ticks_per_s"] = static_cast<double>(fw.ticks()) / 2.0;
        state.counters["fifo"] = loop.realtimeGranted() ? 1 : 0;
        state.SetLabel(realtime ? loop.realtimeStatus() : "ordinary thread (SCHED_OTHER)");
    }
}
BENCHMARK(BM_ServoLoopJitter)
    ->ArgNames({"hz", "realtime"})
    ->Args({1000, 0})
    ->Args({1000, 1})
    ->Args({10000, 0})
    ->Args({10000, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

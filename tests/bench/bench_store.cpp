// Bulk storage of samples into a session database, against the 12 channels x 1 kHz that
// a full recorder stream delivers: samples_per_s is the rate sustained, margin_x_12kSps
// how many times 12,000 samples/s that is.
//   build-store/tests/bench/bench_store --benchmark_counters_tabular=true
#include "store/session_store.h"
#include "store/session_writer.h"

#include <QCoreApplication>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

namespace {

using namespace piezo::store;

constexpr double kRequiredSamplesPerS = 12.0 * 1000.0;

// One 12-channel sample group of the recorder at tick k (1 kHz).
std::vector<SampleRecord> group(long k) {
    std::vector<SampleRecord> g(12);
    for (int c = 0; c < 12; ++c) {
        SampleRecord& s = g[static_cast<std::size_t>(c)];
        s.channel = c + 1;
        s.t = static_cast<double>(k) / 1000.0;
        s.volts = 75.0 + 0.001 * static_cast<double>(k % 1000);
        s.dacCode = static_cast<std::int32_t>(32768 + k % 1000);
        s.counts = static_cast<std::int32_t>(300000 + k % 977);
        s.positionNm = 0.25 * *s.counts;
    }
    return g;
}

// A fresh session with one running run, in a temporary folder.
struct Session {
    QTemporaryDir dir;
    SessionStore store;
    qint64 run = 0;
    Session() {
        if (!store.open(dir.filePath(QStringLiteral("bench.sqlite"))))
            return;
        run = store.beginRun({QStringLiteral("bench"), {}, {}}).value_or(0);
    }
};

// The margin is a plain ratio (not a benchmark "rate", which would print as "/s"): the
// samples stored per second of wall-clock time over the 12,000 required.
void counters(benchmark::State& state, double samples, std::chrono::steady_clock::duration wall) {
    const double seconds = std::chrono::duration<double>(wall).count();
    state.SetItemsProcessed(static_cast<std::int64_t>(samples));
    state.counters["samples_per_s"] = samples / seconds;
    state.counters["margin_x_12kSps"] = samples / seconds / kRequiredSamplesPerS;
}

// The writer as an experiment uses it: 12-sample groups appended, committed by its thread
// (and checkpointed by its second thread); each iteration streams 6 s of recorder data (72,000
// samples) as fast as possible and waits until it is all committed.
void BM_WriterStream12Channels(benchmark::State& state) {
    Session s;
    if (s.run == 0) {
        state.SkipWithError("cannot open the session");
        return;
    }
    auto writer = s.store.createWriter();
    if (!writer) {
        state.SkipWithError("cannot start the writer");
        return;
    }
    std::vector<std::vector<SampleRecord>> groups;
    for (long k = 0; k < 6000; ++k)
        groups.push_back(group(k));
    double samples = 0;
    const auto began = std::chrono::steady_clock::now();
    for (auto _ : state) {
        for (const auto& g : groups)
            writer->append(s.run, g);
        if (!writer->flush(std::chrono::seconds(60))) {
            state.SkipWithError("flush failed");
            return;
        }
        samples += 72000;
    }
    counters(state, samples, std::chrono::steady_clock::now() - began);
    state.counters["dropped"] = static_cast<double>(writer->stats().dropped);
}
BENCHMARK(BM_WriterStream12Channels)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

// One commit's worth at the real rate: 0.1 s of 12 x 1 kHz (1,200 samples, the writer's
// default interval) in one synchronous transaction, the writer thread's unit of work. Its
// time is the commit duration that adds to the interval in the crash-loss bound.
void BM_CommitOneInterval(benchmark::State& state) {
    Session s;
    if (s.run == 0) {
        state.SkipWithError("cannot open the session");
        return;
    }
    std::vector<SampleRecord> batch;
    for (long k = 0; k < 100; ++k)
        for (const SampleRecord& r : group(k))
            batch.push_back(r);
    double samples = 0;
    const auto began = std::chrono::steady_clock::now();
    for (auto _ : state) {
        if (!s.store.appendSamples(s.run, batch)) {
            state.SkipWithError("append failed");
            return;
        }
        samples += static_cast<double>(batch.size());
    }
    counters(state, samples, std::chrono::steady_clock::now() - began);
}
BENCHMARK(BM_CommitOneInterval)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

// QtSql loads its SQLite driver as a plugin, which needs a QCoreApplication.
int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

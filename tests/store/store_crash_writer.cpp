// Test helper for test_store_crash: opens a session, starts a run and streams samples of
// CHANNELS channels at RATE per second, by the wall clock, until it is killed (or 60 s).
// Sample k of every channel has t = k / RATE. Its one stdout line, "ready RUN START_MS",
// gives the run id and the wall-clock time (ms since the epoch) of sample 0, so the test
// knows how many samples existed at the moment it sent SIGKILL.
#include "store/session_store.h"

#include <QCoreApplication>
#include <QDateTime>

#include <cstdio>
#include <thread>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    if (argc != 4) {
        std::fprintf(stderr, "usage: store_crash_writer DB RATE_HZ CHANNELS\n");
        return 2;
    }
    const QString path = QString::fromLocal8Bit(argv[1]);
    const double rate = std::atof(argv[2]);
    const int channels = std::atoi(argv[3]);
    piezo::store::SessionStore store;
    if (!store.open(path)) {
        std::fprintf(stderr, "%s\n", qPrintable(store.lastError()));
        return 1;
    }
    const auto run =
        store.beginRun({QStringLiteral("sweep"), QJsonObject{{QStringLiteral("rate_hz"), rate}},
                        QStringLiteral("PIEZODESK,CRASH-TEST,0,0")});
    auto writer = store.createWriter();
    if (!run || !writer) {
        std::fprintf(stderr, "%s\n", qPrintable(store.lastError()));
        return 1;
    }
    const qint64 start = QDateTime::currentMSecsSinceEpoch();
    std::printf("ready %lld %lld\n", static_cast<long long>(*run), static_cast<long long>(start));
    std::fflush(stdout);
    std::vector<piezo::store::SampleRecord> group(static_cast<std::size_t>(channels));
    long long k = 0;
    for (;;) {
        const qint64 now = QDateTime::currentMSecsSinceEpoch();
        if (now - start > 60000)
            return 3;  // never killed: the test failed to, do not linger
        // Every sample whose time has come, so a late wake-up never lowers the rate.
        const long long due = static_cast<long long>((now - start) * rate / 1000.0) + 1;
        for (; k < due; ++k) {
            for (int c = 0; c < channels; ++c) {
                auto& s = group[static_cast<std::size_t>(c)];
                s.channel = c + 1;
                s.t = static_cast<double>(k) / rate;
                s.volts = 150.0 * s.t / 60.0;
                s.dacCode = static_cast<std::int32_t>(k % 65536);
                s.counts = static_cast<std::int32_t>(k);
                s.positionNm = 0.25 * static_cast<double>(k);
            }
            writer->append(*run, group);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

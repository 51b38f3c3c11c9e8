// Flow control and fairness of the real piezosim binary (docs/protocol.md, "Flow control
// and fairness"): a client that floods without reading neither grows the controller's
// memory nor delays the controlling host, and many clients at once all get every answer.
#include "integration/flow_support.h"
#include "support/piezosim_process.h"

#include <QTemporaryDir>
#include <QThread>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <thread>

using piezo::test::PiezosimProcess;
using Clock = std::chrono::steady_clock;

namespace {

// Sends "*IDN?" lines as fast as the socket takes them and never reads an answer.
class Flooder {
public:
    explicit Flooder(quint16 port) : fd_(piezo::test::connectLoopback(port, true)) {
        if (fd_ >= 0)
            thread_ = std::thread([this] { run(); });
    }
    ~Flooder() { stop(); }
    bool ok() const { return fd_ >= 0; }
    std::uint64_t linesSent() const { return sent_ / 6; }
    void stop() {
        stop_ = true;
        if (thread_.joinable())
            thread_.join();
        if (fd_ >= 0)
            ::close(fd_);
        fd_ = -1;
    }

private:
    void run() {
        std::string chunk;
        for (int i = 0; i < 2048; ++i)
            chunk += "*IDN?\n";
        std::size_t offset = 0;
        while (!stop_) {
            const ssize_t n = ::send(fd_, chunk.data() + offset, chunk.size() - offset,
                                     MSG_NOSIGNAL | MSG_DONTWAIT);
            if (n > 0) {
                sent_ += static_cast<std::uint64_t>(n);
                // Continue exactly where the send stopped, so every line stays whole.
                offset = (offset + static_cast<std::size_t>(n)) % chunk.size();
                continue;
            }
            if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)
                break;
            pollfd p{fd_, POLLOUT, 0};
            ::poll(&p, 1, 20);
        }
    }
    int fd_;
    std::thread thread_;
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> sent_{0};
};

}  // namespace

TEST(PiezosimFlow, NonReadingFlooderNeitherGrowsMemoryNorDelaysTheControllingHost) {
    constexpr int kFloodS = 30;
    PiezosimProcess sim({QStringLiteral("--watchdog"), QStringLiteral("1")});
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();

    const int host = piezo::test::connectLoopback(sim.port());
    ASSERT_GE(host, 0);
    std::string buf, line;
    ASSERT_TRUE(piezo::test::sendAll(host, "SYST:LOCK ON;:SOUR1:VOLT 50;:SYST:LOCK?\n"));
    ASSERT_TRUE(piezo::test::readLine(host, buf, line, 2000));
    ASSERT_EQ(line, "1") << "the host did not get control";

    Flooder flooder(sim.port());
    ASSERT_TRUE(flooder.ok());

    // The controlling host: one query every 10 ms, each round trip timed. 10 ms is well
    // inside the 1 s watchdog, which only its lines feed.
    std::vector<double> rttMs;
    std::atomic<bool> hostFailed{false};
    std::thread hostThread([&] {
        const auto end = Clock::now() + std::chrono::seconds(kFloodS);
        std::string b, l;
        while (Clock::now() < end) {
            const auto t0 = Clock::now();
            if (!piezo::test::sendAll(host, "MEAS1:VOLT?\n") ||
                !piezo::test::readLine(host, b, l, 2000)) {
                hostFailed = true;
                return;
            }
            rttMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    });
    double maxRss = 0;
    for (int s = 0; s < kFloodS * 4; ++s) {
        QThread::msleep(250);
        maxRss = std::max(maxRss, piezo::test::residentMiB(sim.pid()));
    }
    hostThread.join();
    const std::uint64_t flooded = flooder.linesSent();

    ASSERT_FALSE(hostFailed) << "a controlling host's query got no answer within 2 s";
    ASSERT_TRUE(piezo::test::sendAll(host, "SYST:WDOG:STAT?;:MEAS1:VOLT?;:SYST:ERR:ALL?\n"));
    ASSERT_TRUE(piezo::test::readLine(host, buf, line, 2000));
    const double p50 = piezo::test::percentile(rttMs, 0.50);
    const double p99 = piezo::test::percentile(rttMs, 0.99);
    const double worst = piezo::test::percentile(rttMs, 1.0);
    std::printf(
        "[ figure ] flooder %d s (%llu lines sent, never read): piezosim RSS max %.1f MiB; "
        "controlling host %zu round trips: p50 %.2f ms, p99 %.2f ms, max %.2f ms; "
        "after: %s\n",
        kFloodS, static_cast<unsigned long long>(flooded), maxRss, rttMs.size(), p50, p99, worst,
        line.c_str());
    EXPECT_GT(flooded, 100000u) << "the flooder did not flood";
    EXPECT_LT(maxRss, 100.0) << "piezosim's resident memory grew under a non-reading client";
    EXPECT_LT(p99, 20.0) << "the controlling host waited behind the flooder";
    EXPECT_GT(rttMs.size(), static_cast<std::size_t>(kFloodS * 20));
    // ARMED, still at 50 V, and no watchdog event in the queue.
    EXPECT_EQ(line.rfind("ARMED;", 0), 0u) << line;
    EXPECT_NEAR(std::atof(line.c_str() + 6), 50.0, 0.003) << line;  // one DAC code
    EXPECT_EQ(line.find("201,"), std::string::npos) << line;
    ::close(host);
}

TEST(PiezosimFlow, FiftyClientsQueryingAtOnceForTenSecondsAllGetEveryAnswer) {
    constexpr int kClients = 50;
    constexpr int kSeconds = 10;
    constexpr int kInFlight = 4;  // lines each client keeps outstanding
    PiezosimProcess sim;
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();
    struct Client {
        int fd = -1;
        std::string in;
        std::uint64_t sent = 0, answered = 0, wrong = 0;
        std::deque<Clock::time_point> sentAt;
    };
    std::vector<Client> clients(kClients);
    for (auto& c : clients) {
        c.fd = piezo::test::connectLoopback(sim.port(), true);
        ASSERT_GE(c.fd, 0);
    }
    // Each line is two queries whose answers are known: "0;1".
    const std::string query = "SYST:ERR:COUN?;*OPC?\n";
    std::vector<double> latencyMs;
    const auto sendUntil = Clock::now() + std::chrono::seconds(kSeconds);
    const auto drainUntil = sendUntil + std::chrono::seconds(5);
    for (;;) {
        const auto now = Clock::now();
        bool outstanding = false;
        for (auto& c : clients) {
            while (now < sendUntil && c.sent - c.answered < kInFlight) {
                if (::send(c.fd, query.data(), query.size(), MSG_NOSIGNAL) !=
                    static_cast<ssize_t>(query.size()))
                    break;
                ++c.sent;
                c.sentAt.push_back(Clock::now());
            }
            outstanding = outstanding || c.answered < c.sent;
        }
        if ((now >= sendUntil && !outstanding) || now > drainUntil)
            break;
        std::vector<pollfd> fds;
        for (auto& c : clients)
            fds.push_back({c.fd, POLLIN, 0});
        if (::poll(fds.data(), fds.size(), 50) <= 0)
            continue;
        for (std::size_t i = 0; i < clients.size(); ++i) {
            if (!(fds[i].revents & POLLIN))
                continue;
            Client& c = clients[i];
            char b[8192];
            const ssize_t n = ::recv(c.fd, b, sizeof b, 0);
            if (n <= 0)
                continue;
            c.in.append(b, static_cast<std::size_t>(n));
            std::size_t lf;
            while ((lf = c.in.find('\n')) != std::string::npos) {
                if (c.in.compare(0, lf, "0;1") != 0)
                    ++c.wrong;
                c.in.erase(0, lf + 1);
                ++c.answered;
                if (!c.sentAt.empty()) {
                    latencyMs.push_back(
                        std::chrono::duration<double, std::milli>(Clock::now() - c.sentAt.front())
                            .count());
                    c.sentAt.pop_front();
                }
            }
        }
    }
    std::uint64_t sent = 0, answered = 0, minAnswered = ~0ull;
    for (auto& c : clients) {
        EXPECT_EQ(c.answered, c.sent) << "a client lost answers";
        EXPECT_EQ(c.wrong, 0u);
        sent += c.sent;
        answered += c.answered;
        minAnswered = std::min(minAnswered, c.answered);
        ::close(c.fd);
    }
    std::printf(
        "[ figure ] %d clients x %d s, %d lines in flight each: %llu/%llu lines answered "
        "(fewest for one client %llu), latency p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
        kClients, kSeconds, kInFlight, static_cast<unsigned long long>(answered),
        static_cast<unsigned long long>(sent), static_cast<unsigned long long>(minAnswered),
        piezo::test::percentile(latencyMs, 0.5), piezo::test::percentile(latencyMs, 0.99),
        piezo::test::percentile(latencyMs, 1.0));
    EXPECT_GT(minAnswered, 100u) << "a client was starved";
}

TEST(PiezosimFlow, HostThatStopsReadingThePtyLeavesMemoryBoundedAndThenGetsItsAnswers) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString link = dir.filePath(QStringLiteral("ttyPIEZOflood"));
    PiezosimProcess sim({QStringLiteral("--pty"), link});
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();
    const int fd = ::open(link.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    ASSERT_GE(fd, 0);
    std::string chunk;
    for (int i = 0; i < 1024; ++i)
        chunk += "*IDN?\n";
    std::uint64_t written = 0;
    std::size_t offset = 0;
    double maxRss = 0;
    const auto end = Clock::now() + std::chrono::seconds(3);
    while (Clock::now() < end) {
        const ssize_t n = ::write(fd, chunk.data() + offset, chunk.size() - offset);
        if (n > 0) {
            written += static_cast<std::uint64_t>(n);
            offset = (offset + static_cast<std::size_t>(n)) % chunk.size();
        } else {
            QThread::msleep(5);
        }
        maxRss = std::max(maxRss, piezo::test::residentMiB(sim.pid()));
    }
    // Drain what the controller answered, then one more query must come back.
    char b[65536];
    std::uint64_t drained = 0;
    for (auto quiet = Clock::now(); Clock::now() - quiet < std::chrono::milliseconds(300);) {
        if (offset % 6 != 0) {  // finish the line the flood stopped in
            const ssize_t w = ::write(fd, chunk.data() + offset, 6 - offset % 6);
            if (w > 0)
                offset += static_cast<std::size_t>(w);
            quiet = Clock::now();
        }
        const ssize_t n = ::read(fd, b, sizeof b);
        if (n > 0) {
            drained += static_cast<std::uint64_t>(n);
            quiet = Clock::now();
        } else {
            QThread::msleep(5);
        }
    }
    std::printf(
        "[ figure ] pty host wrote %llu bytes of *IDN? without reading: piezosim RSS max "
        "%.1f MiB; then drained %llu bytes of answers\n",
        static_cast<unsigned long long>(written), maxRss, static_cast<unsigned long long>(drained));
    EXPECT_LT(maxRss, 100.0);
    EXPECT_GT(drained, 0u);
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    EXPECT_EQ(offset % 6, 0u) << "the flood ended inside a line";
    ASSERT_EQ(::write(fd, "SYST:ERR:COUN?\n", 15), 15);
    std::string buf, line;
    ASSERT_TRUE(piezo::test::readLine(fd, buf, line, 3000));
    EXPECT_EQ(line, "0") << "the flood's lines were not all executed cleanly";
    ::close(fd);
}

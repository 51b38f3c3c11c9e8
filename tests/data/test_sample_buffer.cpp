#include "data/sample_buffer.h"

#include <gtest/gtest.h>

#include <thread>

using piezo::data::Sample;
using piezo::data::SampleBuffer;

TEST(SampleBuffer, ConsumersReadOnlyWhatIsNew) {
    SampleBuffer b(100);
    for (int i = 0; i < 10; ++i)
        b.append({double(i), 0, 0});
    std::vector<Sample> out;
    std::uint64_t next = b.copySince(0, out);
    EXPECT_EQ(out.size(), 10u);
    b.append({10, 0, 0});
    out.clear();
    next = b.copySince(next, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].t, 10);
    EXPECT_EQ(next, 11u);
}

TEST(SampleBuffer, OverwrittenSamplesAreCountedNotSilentlyLost) {
    SampleBuffer b(8);
    for (int i = 0; i < 20; ++i)
        b.append({double(i), 0, 0});
    std::vector<Sample> out;
    std::uint64_t lost = 0;
    b.copySince(0, out, &lost);
    EXPECT_EQ(lost, 12u);
    ASSERT_EQ(out.size(), 8u);
    EXPECT_EQ(out.front().t, 12);
    EXPECT_EQ(out.back().t, 19);
}

TEST(SampleBuffer, ConcurrentProducerAndConsumerSeeEverySampleInOrder) {
    SampleBuffer b(1 << 16);
    constexpr int n = 50000;
    std::thread producer([&] {
        for (int i = 0; i < n; ++i)
            b.append({double(i), 0, 0});
    });
    std::vector<Sample> seen;
    std::uint64_t next = 0, lost = 0, totalLost = 0;
    while (next < n) {
        next = b.copySince(next, seen, &lost);
        totalLost += lost;
    }
    producer.join();
    EXPECT_EQ(totalLost, 0u);
    ASSERT_EQ(seen.size(), std::size_t(n));
    for (int i = 0; i < n; ++i)
        ASSERT_EQ(seen[i].t, i);
}

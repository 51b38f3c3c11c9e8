#pragma once
// Deterministic white Gaussian noise for the simulated sensor: xoshiro256** seeded by
// splitmix64, Marsaglia's polar method, both values of each pair used. About 3x faster
// than std::normal_distribution over std::mt19937_64 (see bench_firmware), which
// matters at 12 channels x 10 kHz; the same seed gives the same sequence everywhere.
#include <cmath>
#include <cstdint>

namespace piezo::plant {

class GaussianNoise {
public:
    explicit GaussianNoise(std::uint64_t seed) {
        for (auto& word : s_) {
            seed += 0x9e3779b97f4a7c15ULL;  // splitmix64
            std::uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
            word = z ^ (z >> 31);
        }
    }

    /// A standard normal sample (mean 0, variance 1).
    double next() {
        if (haveSpare_) {
            haveSpare_ = false;
            return spare_;
        }
        double u, v, s;
        do {
            u = 2.0 * uniform() - 1.0;
            v = 2.0 * uniform() - 1.0;
            s = u * u + v * v;
        } while (s >= 1.0 || s == 0.0);
        const double f = std::sqrt(-2.0 * std::log(s) / s);
        spare_ = v * f;
        haveSpare_ = true;
        return u * f;
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    double uniform() {  // [0, 1) with 53 random bits
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return static_cast<double>(result >> 11) * 0x1.0p-53;
    }

    std::uint64_t s_[4];
    double spare_ = 0.0;
    bool haveSpare_ = false;
};

}  // namespace piezo::plant

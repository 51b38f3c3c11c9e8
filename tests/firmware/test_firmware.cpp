#include "firmware/dac.h"
#include "firmware/firmware.h"

#include <gtest/gtest.h>

#include <cmath>

using piezo::firmware::Firmware;
using piezo::firmware::FirmwareConfig;

namespace {

struct Device {
    explicit Device(FirmwareConfig c = {}) : fw(c), session(fw.openSession()) {}
    std::string ask(const std::string& line) {
        std::string r = fw.execute(session, line);
        if (!r.empty() && r.back() == '\n')
            r.pop_back();
        return r;
    }
    Firmware fw;
    int session;
};

FirmwareConfig noiseless() {
    FirmwareConfig c;
    c.noiseRmsCounts = 0.0;
    c.watchdogS = 0.0;  // these tests tick faster than wall time; the watchdog has its own
    return c;
}

}  // namespace

TEST(Firmware, IdentifiesWithFourFields) {
    Device d;
    const std::string idn = d.ask("*IDN?");
    EXPECT_EQ(std::count(idn.begin(), idn.end(), ','), 3) << idn;
    EXPECT_EQ(d.ask("CHAN:COUN?"), "12");
    EXPECT_EQ(d.ask("SYST:ERR?"), "0,\"No error\"");
}

TEST(Firmware, VoltageIsQuantizedToTheSixteenBitDac) {
    Device d;
    EXPECT_EQ(d.ask("SOUR2:VOLT 10"), "");
    EXPECT_EQ(d.ask("SOUR2:DAC?"), std::to_string(piezo::firmware::voltsToCode(10.0)));
    const double readBack = std::stod(d.ask("SOUR2:VOLT?"));
    EXPECT_NEAR(readBack, 10.0, piezo::firmware::kVoltsPerCode / 2);
    EXPECT_NE(readBack, 10.0);  // 10 V is not a whole number of 2.29 mV codes
    EXPECT_EQ(d.ask("SOUR2:DAC 65535;:SOUR2:VOLT?"), "149.997711");
}

TEST(Firmware, OutOfRangeRequestsAreRefusedAndChangeNothing) {
    Device d;
    d.ask("SOUR1:VOLT 20");
    const std::string before = d.ask("SOUR1:DAC?");
    for (const char* bad : {"SOUR1:VOLT 150.01", "SOUR1:VOLT -0.5", "SOUR1:DAC 65536",
                            "SOUR1:DAC -1", "SOUR1:DAC 12.5"}) {
        d.ask(bad);
        EXPECT_EQ(d.ask("SOUR1:DAC?"), before) << bad;
        EXPECT_EQ(d.ask("SYST:ERR?").substr(0, 5), "-222,") << bad;
    }
}

TEST(Firmware, ErrorsNameTheProblem) {
    Device d;
    d.ask("SOUR1:VOLT");
    EXPECT_EQ(d.ask("SYST:ERR?").substr(0, 5), "-109,");
    d.ask("SOUR1:VOLT ten");
    EXPECT_EQ(d.ask("SYST:ERR?").substr(0, 5), "-104,");
    d.ask("FOO:BAR 1");
    EXPECT_EQ(d.ask("SYST:ERR?").substr(0, 5), "-113,");
    EXPECT_EQ(d.ask("SOUR13:VOLT?"), "");  // an empty field keeps answers aligned
    EXPECT_EQ(d.ask("SYST:ERR?").substr(0, 5), "-114,");
    EXPECT_EQ(d.ask("SYST:ERR?"), "0,\"No error\"");
}

TEST(Firmware, ErrorQueueOverflowIsReportedNotSilent) {
    Device d;
    for (int i = 0; i < 100; ++i)
        d.ask("NOPE");
    EXPECT_EQ(d.ask("SYST:ERR:COUN?"), "32");
    std::string last;
    for (int i = 0; i < 32; ++i)
        last = d.ask("SYST:ERR?");
    EXPECT_EQ(last.substr(0, 5), "-350,");
}

TEST(Firmware, SessionsHaveTheirOwnErrorQueues) {
    Device d;
    const int other = d.fw.openSession();
    d.ask("NOPE");
    EXPECT_EQ(d.fw.execute(other, "SYST:ERR?"), "0,\"No error\"\n");
    EXPECT_EQ(d.ask("SYST:ERR?").substr(0, 5), "-113,");
}

TEST(Firmware, PaperProfileSweepFollowsEquationTwoWithATwelvePercentLoop) {
    // Paper eq. (2): steady state y = 1.3 u - 2634.6 counts for DAC code u. A stepped
    // 0 -> 65535 -> 0 sweep, 600 s per point (eq. (1) settles in ~322 s), on channel 1.
    FirmwareConfig c = noiseless();
    c.channels = 1;
    Device d(c);
    d.ask("SOUR1:SLEW 1e6");
    std::vector<double> u, y;
    const int points = 11;
    for (int k = 0; k < 2 * points - 1; ++k) {
        const int i = k < points ? k : 2 * points - 2 - k;
        const int code = i * 65535 / (points - 1);
        d.ask("SOUR1:DAC " + std::to_string(code));
        d.fw.tick(600 * 1000);
        u.push_back(code);
        y.push_back(std::stod(d.ask("MEAS1:COUN?")));
    }
    // Least-squares line through both branches.
    double su = 0, sy = 0, suu = 0, suy = 0;
    const double n = static_cast<double>(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
        su += u[i];
        sy += y[i];
        suu += u[i] * u[i];
        suy += u[i] * y[i];
    }
    const double slope = (n * suy - su * sy) / (n * suu - su * su);
    EXPECT_NEAR(slope, 1.3, 0.013) << "eq. (2) slope within 1%";
    // Hysteresis: at each code the descending branch lies above the ascending one.
    double widest = 0;
    for (int i = 1; i < points - 1; ++i)
        widest = std::max(widest, y[2 * points - 2 - i] - y[i]);
    const double range = y[points - 1] - y[0];
    EXPECT_GT(widest / range, 0.10);
    EXPECT_LT(widest / range, 0.15);
    EXPECT_NEAR(y[0], -2634.6, 0.01 * range) << "the sweep starts at eq. (2)'s offset";
}

TEST(Firmware, PaperProfileCreepsAfterAStep) {
    // After a step the displacement keeps rising slowly: ~1.5% of the step per decade.
    FirmwareConfig c = noiseless();
    c.channels = 1;
    c.profile = "stack";  // millisecond dynamics: what is left after 0.1 s is creep
    Device d(c);
    d.ask("SOUR1:SLEW 1e6");
    d.ask("SOUR1:VOLT 100");
    d.fw.tick(100);  // 0.1 s
    const double y01 = std::stod(d.ask("MEAS1:COUN?"));
    d.fw.tick(900);  // 1 s
    const double y1 = std::stod(d.ask("MEAS1:COUN?"));
    d.fw.tick(9000);  // 10 s
    const double y10 = std::stod(d.ask("MEAS1:COUN?"));
    d.fw.tick(290000);  // 300 s: settled
    const double yEnd = std::stod(d.ask("MEAS1:COUN?"));
    const double step = yEnd - (-2634.6);
    EXPECT_GT(y1 - y01, 0.008 * step);
    EXPECT_LT(y1 - y01, 0.025 * step);
    EXPECT_GT(y10 - y1, 0.008 * step);
    EXPECT_LT(y10 - y1, 0.025 * step);
}

TEST(Firmware, PaperProfileStepFirstDipsThroughTheRightHalfPlaneZero) {
    Device d(noiseless());
    const double y0 = std::stod(d.ask("MEAS1:COUN?"));
    d.ask("SOUR1:DAC 40000");
    d.fw.tick(5000);  // 5 s
    const double y5 = std::stod(d.ask("MEAS1:COUN?"));
    EXPECT_LT(y5, y0 - 100.0)
        << "eq. (1) has a zero at +0.0238 rad/s: the step starts the wrong way";
}

TEST(Firmware, BadConfigurationIsRefusedWithAReason) {
    FirmwareConfig c;
    c.profile = "warp";
    try {
        Firmware fw(c);
        FAIL() << "accepted an unknown profile";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("warp"), std::string::npos);
    }
    c.profile = "linear:1/0,1";
    EXPECT_THROW(Firmware{c}, std::invalid_argument);
}

TEST(Firmware, LinearProfileIsExactlyTheGivenTransferFunction) {
    FirmwareConfig c = noiseless();
    c.profile = "linear:2/1,1";  // 2/(s+1), time constant 1 s, gain 2 counts per code
    Device d(c);
    d.ask("SOUR1:SLEW 1e6");
    d.ask("SOUR1:DAC 1000");
    d.fw.tick(1000);  // 1 s = one time constant
    const double expected = 2000.0 * (1.0 - std::exp(-1.0));
    // The amplifier is ideal in linear profiles; the sensor rounds to whole counts.
    EXPECT_NEAR(std::stod(d.ask("MEAS1:COUN?")), expected, 1.0);
}

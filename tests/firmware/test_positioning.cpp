// Positioning on the virtual controller (issue 20): the trajectory generator, closed-loop
// moves on the `paper` stack under a design identified and tuned on the device itself,
// on-target, soft limits, a manipulator's straight-line move, and the bad inputs. The
// figures printed here are the ones docs/control.md quotes.
#include "control/motion_profile.h"
#include "control/tuning.h"
#include "firmware/dac.h"
#include "firmware/firmware.h"
#include "firmware/firmware_format.h"
#include "ident/model_table.h"
#include "protocol/response_assembler.h"
#include "support/in_process_device.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <numeric>
#include <string>
#include <vector>

using piezo::control::MotionLimits;
using piezo::control::MotionProfile;
using piezo::firmware::Firmware;
using piezo::firmware::FirmwareConfig;

namespace {

const std::string kNoError = "0,\"No error\"\n";

std::string num(double v) {
    return piezo::ident::formatNumber(v, 17);
}

// --- the trajectory -------------------------------------------------------------------

TEST(MotionProfile, TrapezoidKeepsItsLimitsAndTakesTheDurationItPredicts) {
    const MotionLimits limits{40.0, 4.0};
    const double dt = 1e-3;
    for (double distance : {1000.0, 100.0, 10.0}) {  // cruising, and triangles
        MotionProfile p;
        p.reset(0);
        p.moveTo(distance);
        double v = 0, peakV = 0, peakA = 0;
        int ticks = 0;
        while (p.moving() && ticks < 10'000'000) {
            p.advance(dt, limits);
            ++ticks;
            if (p.moving())
                peakA = std::max(peakA, std::abs(p.velocity() - v) / dt);
            peakV = std::max(peakV, std::abs(p.velocity()));
            v = p.velocity();
            ASSERT_LE(p.position(), distance + 1e-9) << "never beyond the target";
        }
        EXPECT_EQ(p.position(), distance);
        EXPECT_LE(peakV, limits.velocity * (1 + 1e-12));
        EXPECT_LE(peakA, limits.acceleration * (1 + 1e-9));
        EXPECT_NEAR(ticks * dt, MotionProfile::moveDuration(distance, limits),
                    0.01 + 1e-3 * ticks * dt)
            << distance;
    }
}

TEST(MotionProfile, NewTargetMidMoveIsJoinedWithoutAJump) {
    const MotionLimits limits{100.0, 50.0};
    MotionProfile p;
    p.reset(0);
    p.moveTo(1000);
    for (int i = 0; i < 3000; ++i)
        p.advance(1e-3, limits);
    const double x = p.position(), v = p.velocity();
    ASSERT_GT(v, 50.0);
    p.moveTo(0);  // reverse: decelerate first
    p.advance(1e-3, limits);
    EXPECT_NEAR(p.position(), x + v * 1e-3, 0.1);
    EXPECT_NEAR(p.velocity(), v - 50.0 * 1e-3, 1e-9);
    int ticks = 0;
    while (p.moving() && ++ticks < 100000)
        p.advance(1e-3, limits);
    EXPECT_EQ(p.position(), 0.0);
}

TEST(MotionProfile, StepWithoutVelocityLimitAndStraightLineShares) {
    MotionProfile p;
    p.reset(5);
    p.moveTo(50);
    EXPECT_EQ(p.advance(1e-3, MotionLimits{0, 0}), 50.0);
    EXPECT_FALSE(p.moving());
    // (3, -2, 1) um with 40 nm/s on X and Z and 10 nm/s on Y: Y limits the path.
    const auto l = piezo::control::straightLineLimits(
        {3000, -2000, 1000}, {MotionLimits{40, 4}, MotionLimits{10, 4}, MotionLimits{40, 0}});
    const double length = std::sqrt(14e6);
    EXPECT_NEAR(l.velocity, 10 * length / 2000, 1e-9);
    EXPECT_NEAR(l.acceleration, 4 * length / 3000, 1e-9);
}

// --- the paper stack, identified and tuned on the device ----------------------------

// One step test 15322 -> 44927 codes on a noisy `paper` channel recorded every 10 ms, the
// nine structures of TABLE I, the recommended model, and the ITAE design on it: what an
// operator applies before positioning.
piezo::control::TuningResult identifiedItaeDesign() {
    static const piezo::control::TuningResult design = [] {
        FirmwareConfig c;
        c.channels = 1;
        c.watchdogS = 0;
        Firmware fw(c);
        const int s = fw.openSession();
        fw.execute(s, "SOUR1:DAC 15322");
        fw.tick(2000 * 1000);
        fw.execute(s, "REC:DEC 10;:REC:STAT ON");
        fw.execute(s, "SEQ1:STEP " + num(piezo::firmware::codeToVolts(15322)) + "," +
                          num(piezo::firmware::codeToVolts(44927)) + ",5,1000");
        std::vector<double> u, y;
        for (int block = 0; block < 6; ++block) {
            fw.tick(100000);
            std::vector<piezo::protocol::ResponseAssembler::Response> out;
            piezo::protocol::ResponseAssembler().feed(fw.execute(s, "REC1:DATA?"), out);
            const std::string& p = out.at(0).data;
            std::uint32_t count = 0;
            std::memcpy(&count, p.data() + 8, 4);
            for (std::uint32_t i = 0; i < count; ++i) {
                const auto r = piezo::protocol::decodeRecord(p.data() + 16 + i * 24);
                u.push_back(r.dacCode);
                y.push_back(r.counts);
            }
        }
        piezo::ident::IdentData d;
        d.ts = 0.01;
        d.u = Eigen::Map<Eigen::VectorXd>(u.data(), static_cast<Eigen::Index>(u.size()));
        d.y = Eigen::Map<Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
        const auto table = piezo::ident::identifyTable(d, piezo::ident::paperStructures(), {});
        if (table.recommended < 0)
            return piezo::control::TuningResult{};
        const auto& m = table.models[static_cast<std::size_t>(table.recommended)];
        std::printf("[ figure ] identified on the device: %s, fit %.2f %%\n",
                    m.structure.label().c_str(), m.figures.fitPercent);
        return piezo::control::tunePid(m.model, piezo::control::TuningMethod::Itae);
    }();
    return design;
}

// A `paper` device with `channels` channels (noise as piezosim's default, 3 nm RMS), the
// design applied to each, every loop closed at rest at `restVolts`.
struct PaperDevice {
    explicit PaperDevice(int channels, double restVolts)
        : fw(config(channels)), s(fw.openSession()) {
        const auto design = identifiedItaeDesign();
        for (int ch = 1; ch <= channels; ++ch) {
            std::string line = piezo::test::designCommands(design);
            const std::string servo = "SERV" + std::to_string(ch) + ":";
            for (std::size_t at = 0; (at = line.find("SERV1:", at)) != std::string::npos;
                 at += servo.size())
                line.replace(at, 6, servo);
            ask(line + ";:SOUR" + std::to_string(ch) + ":VOLT " + num(restVolts));
        }
        fw.tick(1500 * 1000);  // at rest: dynamics and creep settled
        for (int ch = 1; ch <= channels; ++ch)
            ask("SERV" + std::to_string(ch) + ":STAT ON");
        fw.tick(20 * 1000);
    }
    static FirmwareConfig config(int channels) {
        FirmwareConfig c;
        c.channels = channels;
        c.watchdogS = 0;
        return c;
    }
    std::string ask(const std::string& line) { return fw.execute(s, line); }
    std::string error() { return ask("SYST:ERR:ALL?"); }
    double positionNm(int ch) { return std::stod(ask("MEAS" + std::to_string(ch) + ":POS?")); }
    Firmware fw;
    int s;
};

struct MoveFigures {
    double trajectoryS = 0, onTargetS = -1;
    int minCode = 65535, maxCode = 0;
    double overshootPercent = 0;  ///< beyond the target, of the move, on a 100 ms mean
    double lastZeroS = -1;        ///< the last tick at code 0 (a move from 0 V starts there)
};

// Runs a move of channel 1 to `target` and watches every tick until it is on target
// (at most `limitS` device seconds), then `settleS` more for the overshoot.
MoveFigures watchMove(PaperDevice& d, double target, double limitS = 3000, double settleS = 60) {
    MoveFigures f;
    const double start = std::stod(d.ask("SERV1:POS?"));
    d.error();  // the events of earlier moves
    EXPECT_EQ(d.ask("SERV1:POS " + num(target) + ";:SYST:ERR?"), kNoError);
    const double rate = d.fw.servoRateHz();
    std::deque<double> window;
    double sum = 0, worst = 0;
    const double direction = target > start ? 1.0 : -1.0;
    const long total = std::lround((limitS + settleS) * rate);
    long onTargetTick = -1;
    for (long k = 1; k <= total; ++k) {
        d.fw.tick(1);
        const auto st = d.fw.channelStatus(0);
        f.minCode = std::min(f.minCode, static_cast<int>(st.dacCode));
        f.maxCode = std::max(f.maxCode, static_cast<int>(st.dacCode));
        if (st.dacCode == 0)
            f.lastZeroS = k / rate;
        if (st.moving)
            f.trajectoryS = k / rate;
        const double nm = (st.counts + 2634.6) * 0.25;  // the paper channel's calibration
        window.push_back(nm);
        sum += nm;
        if (window.size() > 100) {
            sum -= window.front();
            window.pop_front();
        }
        if (window.size() == 100)
            worst = std::max(worst, direction * (sum / 100 - target));
        if (onTargetTick < 0 && st.onTarget)
            onTargetTick = k;
        if (onTargetTick >= 0 && k - onTargetTick > settleS * rate)
            break;
    }
    f.trajectoryS += 1 / rate;
    f.onTargetS = onTargetTick < 0 ? -1 : onTargetTick / rate;
    f.overshootPercent = 100 * std::max(0.0, worst) / std::abs(target - start);
    return f;
}

void printMove(const char* what, const MoveFigures& f) {
    std::printf(
        "[ figure ] %s: trajectory %.1f s, on target (5 nm) after %.1f s, DAC %d..%d (last "
        "at 0 after %.2f s), overshoot %.3f %% of the move\n",
        what, f.trajectoryS, f.onTargetS, f.minCode, f.maxCode, f.lastZeroS, f.overshootPercent);
}

TEST(Positioning, DISABLED_VelocityTradeOff) {
    for (double v : {10.0, 20.0, 40.0, 80.0, 160.0, 320.0}) {
        PaperDevice d(1, 0.0);
        d.ask("SERV1:VEL " + num(v) + ";ACC " + num(v / 10));
        const double rest = std::stod(d.ask("SERV1:POS?"));
        for (double t : {rest + 10000, rest + 18000, 500.0}) {
            const MoveFigures f = watchMove(d, t);
            char what[64];
            std::snprintf(what, sizeof what, "v %g to %.0f", v, t);
            printMove(what, f);
        }
    }
}

TEST(Positioning, MovesOnThePaperStackFromRestAtZeroStayInsideTheDacAndArriveOnTarget) {
    ASSERT_TRUE(identifiedItaeDesign().ok);
    PaperDevice d(1, 0.0);
    // The documented defaults.
    ASSERT_EQ(d.ask("SERV1:VEL?;ACC?;ONT:WIND?;TIME?"), "40.000000;4.000000;5.000000;0.100000\n");
    const double rest = std::stod(d.ask("SERV1:POS?"));
    for (double target : {rest + 1000, rest + 10000}) {
        const MoveFigures f = watchMove(d, target);
        printMove(target == rest + 1000 ? "up 1 um from rest at 0 V" : "on up to 10 um", f);
        EXPECT_GT(f.onTargetS, 0) << target << ": never on target";
        EXPECT_LT(f.maxCode, 65535);
        // The loop at rest at 0 V dithers at code 0 in the sensor noise; once the setpoint
        // has risen out of it (200 nm after 10 s at 4 nm/s^2), the output never comes back.
        EXPECT_LT(f.lastZeroS, 10.0);
        EXPECT_LT(f.overshootPercent, 1.0);
        EXPECT_NEAR(d.positionNm(1), target, 15.0);  // one noisy sample, 3 nm RMS
    }
    EXPECT_EQ(d.ask("SERV1:STAT?"), "1\n") << "the loop stays on after a move";
    // Back down: after 10 um the stack's remanent strain and creep hold it above 800 nm at
    // 0 V, so 500 nm is out of reach from above; the controller says so instead of sitting
    // at 0 V in silence, and 1.5 um is reached inside the range.
    d.error();
    const MoveFigures low = watchMove(d, rest + 500, 600);
    printMove("back down to 500 nm", low);
    EXPECT_LT(low.onTargetS, 0);
    const std::string events = d.error();
    EXPECT_NE(events.find("205,\"Target out of reach; channel 1 (M1 X) not on target: the output "
                          "has been at 0 V for 1.0 s"),
              std::string::npos)
        << events;
    std::printf("[ figure ] at 0 V after 10 um the stack rests at %.0f nm\n", d.positionNm(1));
    const MoveFigures up = watchMove(d, rest + 1500);
    printMove("then to 1.5 um", up);
    EXPECT_GT(up.onTargetS, 0);
    EXPECT_LT(up.lastZeroS, 10.0);  // from 0 V again
    EXPECT_LT(up.overshootPercent, 1.0);
}

TEST(Positioning, FromRestAtTwentyVoltsTheMovesNeverTouchEitherEndAndHoldWithoutDrift) {
    ASSERT_TRUE(identifiedItaeDesign().ok);
    PaperDevice d(1, 20.0);
    const double rest = std::stod(d.ask("SERV1:POS?"));
    for (double target : {rest + 1000, rest + 10000, rest + 500}) {
        const MoveFigures f = watchMove(d, target);
        printMove(target == rest + 1000    ? "from 20 V, up 1 um"
                  : target == rest + 10000 ? "from 20 V, up to 10 um"
                                           : "from 20 V, down to +500 nm",
                  f);
        EXPECT_GT(f.onTargetS, 0);
        EXPECT_GT(f.minCode, 0);
        EXPECT_LT(f.maxCode, 65535);
        EXPECT_LT(f.overshootPercent, 1.0);
    }
    // Held: RMS of the error over 60 s, and drift over 10 min, against open loop at the
    // voltage the loop holds.
    auto meanOver = [&](double seconds, double* rms, double target) {
        double sum = 0, sq = 0;
        const long n = std::lround(seconds * 1000);
        for (long k = 0; k < n; ++k) {
            d.fw.tick(1);
            const double nm = (d.fw.channelStatus(0).counts + 2634.6) * 0.25;
            sum += nm;
            sq += (nm - target) * (nm - target);
        }
        if (rms)
            *rms = std::sqrt(sq / n);
        return sum / n;
    };
    const double target = rest + 500;
    d.fw.tick(300 * 1000);  // the loop's slow tail after on-target
    double rms = 0;
    meanOver(60, &rms, target);
    const double heldStart = meanOver(10, nullptr, target);
    d.fw.tick(580 * 1000);
    const double heldDrift = (meanOver(10, nullptr, target) - heldStart) / 10.0;  // nm/min
    d.ask("SERV1:STAT OFF");  // open loop holds the last output
    const double openStart = meanOver(10, nullptr, target);
    d.fw.tick(580 * 1000);
    const double openDrift = (meanOver(10, nullptr, target) - openStart) / 10.0;
    std::printf(
        "[ figure ] held at %.0f nm: error RMS %.2f nm over 60 s (sensor noise 3 nm RMS); "
        "drift %.3f nm/min held against %.2f nm/min open loop at the same voltage\n",
        target, rms, heldDrift, openDrift);
    EXPECT_LT(rms, 4.0);
    EXPECT_LT(std::abs(heldDrift), 0.5);
    EXPECT_GT(std::abs(openDrift), 5 * std::abs(heldDrift));
}

TEST(Positioning, ManipulatorMoveArrivesOnAllThreeAxesTogetherAlongAStraightLine) {
    ASSERT_TRUE(identifiedItaeDesign().ok);
    PaperDevice d(3, 20.0);
    std::array<double, 3> start{};
    for (int i = 0; i < 3; ++i)
        start[static_cast<std::size_t>(i)] =
            std::stod(d.ask("SERV" + std::to_string(i + 1) + ":POS?"));
    const std::array<double, 3> delta{3000, -2000, 1000};
    std::string move = "MAN1:MOVE ";
    for (int i = 0; i < 3; ++i)
        move += (i ? "," : "") +
                num(start[static_cast<std::size_t>(i)] + delta[static_cast<std::size_t>(i)]);
    d.error();
    ASSERT_EQ(d.ask(move + ";:SYST:ERR?"), kNoError);
    long lastMoving[3] = {0, 0, 0};
    double straightness = 0;
    const double length = std::sqrt(14e6);
    long onTarget = -1;
    for (long k = 1; k < 3000 * 1000 && onTarget < 0; ++k) {
        d.fw.tick(1);
        std::array<double, 3> p{};
        for (int i = 0; i < 3; ++i) {
            const auto st = d.fw.channelStatus(i);
            if (st.moving)
                lastMoving[i] = k;
            p[static_cast<std::size_t>(i)] =
                (st.counts + 2634.6) * 0.25 - start[static_cast<std::size_t>(i)];
        }
        if (k % 100 == 0) {  // distance of the measured tip from the line (noise included)
            const double along = (p[0] * delta[0] + p[1] * delta[1] + p[2] * delta[2]) / length;
            double off = 0;
            for (std::size_t i = 0; i < 3; ++i)
                off += std::pow(p[i] - along * delta[i] / length, 2);
            straightness = std::max(straightness, std::sqrt(off));
        }
        if (d.ask("MAN1:ONT?") == "1\n")
            onTarget = k;
    }
    std::printf(
        "[ figure ] manipulator (3, -2, 1) um: trajectories end at ticks %ld, %ld, %ld; on "
        "target after %.1f s; largest distance of the measured tip from the line %.1f nm (%.1f %% "
        "of the path)\n",
        lastMoving[0], lastMoving[1], lastMoving[2], onTarget / 1000.0, straightness,
        100 * straightness / length);
    EXPECT_GT(onTarget, 0);
    EXPECT_LE(std::abs(lastMoving[0] - lastMoving[1]), 1);
    EXPECT_LE(std::abs(lastMoving[0] - lastMoving[2]), 1);
    EXPECT_LT(straightness, 0.05 * length);
    const std::string events = d.error();
    EXPECT_NE(events.find("203,\"On target; manipulator 1 on target at"), std::string::npos)
        << events;
}

// --- limits and bad input -------------------------------------------------------------

struct Quiet {  // one noiseless paper channel in closed loop at rest at 10 V
    Quiet() {
        d.ask("SOUR1:VOLT 10");
        d.run(400);
        d.ask("SERV1:PID 0.25,0.005,1;:SERV1:STAT ON");
        d.run(1);
    }
    std::string outputs() { return d.ask("MEAS1:DAC?;:SERV1:POS?;:SERV1:MOV?"); }
    piezo::test::InProcessDevice d{1000};
};

TEST(Positioning, TargetBeyondALimitIsRefusedAndNothingMoves) {
    Quiet q;
    ASSERT_EQ(q.d.ask("SERV1:LIM 0,5000;:SYST:ERR?"), kNoError);
    EXPECT_EQ(q.d.ask("SERV1:LIM?"), "0.000,5000.000\n");
    const std::string before = q.outputs();
    const std::string error = q.d.ask("SERV1:POS 5000.1;:SYST:ERR?");
    EXPECT_EQ(error,
              "-222,\"Data out of range; target 5000.1 nm of channel 1 (M1 X) beyond its upper "
              "limit 5000.0 nm (SERV1:LIM)\"\n");
    q.d.run(1);
    EXPECT_EQ(q.outputs(), before);
    EXPECT_EQ(q.d.ask("SERV1:POS -1;:SYST:ERR?").rfind("-222,", 0), 0u);
    // Open loop through the PI inverse and a voltage the model puts beyond the limit.
    q.d.ask("SERV1:STAT OFF");
    q.d.ask(piezo::test::modelCommand(piezo::test::paperSteadyStateModel()));
    EXPECT_EQ(q.d.ask("HYST1:STAT ON;:SOUR1:POS 6000;:SYST:ERR?").rfind("-222,", 0), 0u);
    const std::string volts = q.d.ask("SOUR1:VOLT 40;:SYST:ERR?");
    EXPECT_NE(volts.find("by its PI model, beyond its upper limit 5000.0 nm"), std::string::npos)
        << volts;
    EXPECT_EQ(q.d.ask("SOUR1:VOLT 5;:SYST:ERR?"), kNoError) << "inside the limits";
    // A sequence the model puts beyond them at one of its turning points, as a voltage
    // would be (it had played to the end).
    const std::string seq = q.d.ask("SEQ1:STEP 5,40,0.1,0.5;:SYST:ERR?");
    EXPECT_EQ(seq.rfind("-222,\"Data out of range; the sequence's 39.999 V puts channel 1 (M1 X) "
                        "at ",
                        0),
              0u)
        << seq;
    EXPECT_EQ(q.d.ask("SEQ1:STAT?"), "IDLE\n");
    EXPECT_EQ(q.d.ask("SEQ1:STEP 5,6,0.1,0.5;:SYST:ERR?"), kNoError) << "inside the limits";
}

TEST(Positioning, LimitsDoNotChangeUnderAMove) {
    Quiet q;
    q.d.ask("SERV1:VEL 2000;:SERV1:ACC 0");
    const double start = std::stod(q.d.ask("SERV1:POS?"));
    ASSERT_EQ(q.d.ask("SERV1:POS " + num(start + 5000) + ";:SYST:ERR?"), kNoError);
    q.d.run(0.5);
    ASSERT_EQ(q.d.ask("SERV1:MOV?"), "1\n");
    // Tightened mid-move, they had let the move run on to its target outside them.
    EXPECT_EQ(q.d.ask("SERV1:LIM 0,3000;:SYST:ERR?"),
              "-221,\"Settings conflict; limits 0,3000 nm: channel 1 (M1 X) is moving "
              "(SERV1:STOP first)\"\n");
    EXPECT_EQ(q.d.ask("SERV1:LIM?"), "-1000000.000,1000000.000\n") << "unchanged";
    q.d.run(5);
    ASSERT_EQ(q.d.ask("SERV1:MOV?"), "0\n");
    // At rest they apply, to the next target: nothing moves when they are set.
    const std::string before = q.outputs();
    const double held = std::stod(q.d.ask("SERV1:TARG?"));
    EXPECT_EQ(q.d.ask("SERV1:LIM 0," + num(held - 100) + ";:SYST:ERR?"), kNoError);
    EXPECT_EQ(q.outputs(), before);
    EXPECT_EQ(q.d.ask("SERV1:POS " + num(held) + ";:SYST:ERR?").rfind("-222,", 0), 0u);
    // A sequence, like a move.
    ASSERT_EQ(q.d.ask("SEQ1:STEP " + num(held - 200) + "," + num(held - 300) + ",1,5;:SYST:ERR?"),
              kNoError);
    EXPECT_EQ(q.d.ask("SERV1:LIM -1e6,1e6;:SYST:ERR?"),
              "-221,\"Settings conflict; limits -1e6,1e6 nm: channel 1 (M1 X) is running a "
              "sequence (SEQ1:ABOR first)\"\n");
}

TEST(Positioning, InOpenLoopTheTargetIsWhereClosingTheLoopWouldHoldTheChannel) {
    piezo::test::InProcessDevice d{1000};  // noiseless
    auto near = [&](const std::string& query) {
        return std::abs(std::stod(d.ask(query)) - std::stod(d.ask("MEAS1:POS?"))) < 0.01;
    };
    d.ask("SOUR1:VOLT 10");
    d.run(400);
    // At power-on they had answered 658.650 nm, the position of count 0.
    EXPECT_TRUE(near("SERV1:POS?")) << d.ask("SERV1:POS?;:MEAS1:POS?");
    EXPECT_TRUE(near("SERV1:TARG?")) << d.ask("SERV1:TARG?;:MEAS1:POS?");
    d.ask("SERV1:PID 0.25,0.005,1;:SERV1:STAT ON;:SERV1:VEL 1000");
    const double held = std::stod(d.ask("SERV1:TARG?"));
    ASSERT_EQ(d.ask("SERV1:POS " + num(held + 3000) + ";:SYST:ERR?"), kNoError);
    d.run(30);
    EXPECT_NEAR(std::stod(d.ask("SERV1:TARG?")), held + 3000, 1e-6) << "closed: the move's";
    // After an emergency stop the stack is at 0 V; they had answered the old setpoint.
    d.ask("SYST:EST");
    d.run(30);
    EXPECT_TRUE(near("SERV1:POS?")) << d.ask("SERV1:POS?;:MEAS1:POS?");
    EXPECT_TRUE(near("SERV1:TARG?")) << d.ask("SERV1:TARG?;:MEAS1:POS?");
}

TEST(Positioning, WithThePapersGainsATargetBelowWhatZeroVoltsHoldsIsSaidToBeOutOfReach) {
    // The paper's PID has derivative action: in the sensor noise its output at the bottom
    // of the range is not code 0 but 0..1300, and the event never came.
    Firmware fw(PaperDevice::config(1));
    const int s = fw.openSession();
    fw.execute(s, "SOUR1:VOLT 0;:SERV1:PID 0.25,0.005,1,100;:SERV1:PID:WEIG 1,0");
    fw.tick(200 * 1000);
    fw.execute(s, "SERV1:STAT ON");
    fw.tick(20 * 1000);
    const double rest = std::stod(fw.execute(s, "SERV1:POS?"));
    fw.execute(s, "SYST:ERR:ALL?");
    // Up inside the range: on target (the paper's loop settles in ~480 s), and no word of
    // the rail on the way from 0 V.
    ASSERT_EQ(fw.execute(s, "SERV1:POS " + num(rest + 2000) + ";:SYST:ERR?"), kNoError);
    fw.tick(900 * 1000);
    std::string events = fw.execute(s, "SYST:ERR:ALL?");
    EXPECT_NE(events.find("203,\"On target; channel 1 (M1 X)"), std::string::npos) << events;
    EXPECT_EQ(events.find("205,"), std::string::npos) << events;
    // Below where it rested at 0 V: out of reach, said as soon as the trajectory ends.
    ASSERT_EQ(fw.execute(s, "SERV1:POS " + num(rest - 2000) + ";:SYST:ERR?"), kNoError);
    // ... after the 110 s trajectory (4 um at 40 nm/s and 4 nm/s^2) and a second at 0 V.
    fw.tick(130 * 1000);
    events = fw.execute(s, "SYST:ERR:ALL?");
    EXPECT_NE(events.find("205,\"Target out of reach; channel 1 (M1 X) not on target: the "
                          "output has been at 0 V for 1.0 s"),
              std::string::npos)
        << events;
    EXPECT_EQ(events.find("203,"), std::string::npos) << events;
}

TEST(Positioning, BadInputGetsTheErrorNamingWhatIsWrongAndOutputsDoNotChange) {
    piezo::test::InProcessDevice d(1000);
    FirmwareConfig c3 = piezo::test::InProcessDevice::config(1000);
    c3.channels = 12;
    Firmware fw(c3);
    const int s = fw.openSession();
    fw.execute(s, "SOUR1:VOLT 10;:SOUR2:VOLT 10;:SOUR3:VOLT 10");
    fw.tick(1000);
    fw.execute(s, "SERV1:STAT ON;:SERV3:STAT ON");  // channel 2's loop stays off
    const std::string before = fw.execute(s, "MEAS1:DAC?;:MEAS2:DAC?;:MEAS3:DAC?");
    struct Case {
        const char* line;
        const char* error;
    };
    for (const Case& k : {
             Case{"SERV1:VEL fast", "-104,\"Data type error; 'fast' is not a number\""},
             Case{"SERV1:VEL -1",
                  "-222,\"Data out of range; velocity -1 nm/s outside 0 (step) .. "
                  "1e7 nm/s\""},
             Case{"SERV1:ACC 1e12",
                  "-222,\"Data out of range; acceleration 1e12 nm/s^2 outside "
                  "0 (unlimited) .. 1e9 nm/s^2\""},
             Case{"SERV1:ONT:WIND 0",
                  "-222,\"Data out of range; on-target window 0 nm outside "
                  "(0, 1e5] nm\""},
             Case{"SERV1:LIM 10,5",
                  "-222,\"Data out of range; limits 10,5 nm: need MIN < MAX "
                  "within +-1e6 nm\""},
             Case{"MAN5:MOVE 0,0,0", "-114,\"Header suffix out of range; manipulator 5 (1..4)\""},
             Case{"MAN1:MOVE 100,100,100",
                  "-221,\"Settings conflict; manipulator 1: the loop of "
                  "channel 2 (M1 Y) is off (SERV2:STAT ON first)\""},
             Case{"MAN1:MOVE 1,2", "-109,\"Missing parameter; expected X,Y,Z in nm\""},
             Case{"SERV2:POS 100",
                  "-221,\"Settings conflict; a move needs the loop: channel 2 "
                  "(M1 Y) is in open loop (SERV2:STAT ON first)\""},
         }) {
        EXPECT_EQ(fw.execute(s, std::string(k.line) + ";:SYST:ERR?"), std::string(k.error) + "\n")
            << k.line;
        fw.tick(10);
        EXPECT_EQ(fw.execute(s, "MEAS1:DAC?;:MEAS2:DAC?;:MEAS3:DAC?"), before) << k.line;
    }
    EXPECT_EQ(fw.execute(s, "SERV1:VEL?;ACC?"), "40.000000;4.000000\n")
        << "refusals change no setting";
}

TEST(Positioning, TheRecorderCarriesTheOnTargetFlagAndTheArrivalIsAnEvent) {
    Quiet q;
    q.d.ask("SERV1:VEL 200;ACC 0;:SERV1:ONT:TIME 0.05;:REC:STAT ON");
    q.d.error();
    const double start = std::stod(q.d.ask("SERV1:POS?"));
    q.d.ask("SERV1:POS " + num(start + 200));
    long ticks = 0;
    while (q.d.ask("SERV1:ONT?") != "1\n" && ticks < 2000 * 1000) {
        q.d.fw.tick(100);
        ticks += 100;
    }
    ASSERT_EQ(q.d.ask("SERV1:ONT?"), "1\n");
    // Every record since the move began, in blocks of at most 20000.
    std::vector<piezo::protocol::WireRecord> records;
    for (std::uint32_t count = 1; count > 0;) {
        std::vector<piezo::protocol::ResponseAssembler::Response> out;
        piezo::protocol::ResponseAssembler().feed(q.d.ask("REC1:DATA?"), out);
        const std::string& p = out.at(0).data;
        std::memcpy(&count, p.data() + 8, 4);
        for (std::uint32_t i = 0; i < count; ++i)
            records.push_back(piezo::protocol::decodeRecord(p.data() + 16 + i * 24));
    }
    ASSERT_GT(records.size(), 100u);
    const auto& first = records.front();
    const auto& last = records.back();
    EXPECT_EQ(first.flags & piezo::protocol::kRecordOnTarget, 0) << "moving: not on target";
    EXPECT_EQ(last.flags & piezo::protocol::kRecordOnTarget, piezo::protocol::kRecordOnTarget);
    const std::string events = q.d.error();
    EXPECT_NE(events.find("203,\"On target; channel 1 (M1 X) on target at"), std::string::npos)
        << events;
}

TEST(Positioning, EmergencyStopEndsAMoveAndStopDeceleratesIt) {
    Quiet q;
    q.d.ask("SERV1:VEL 100;ACC 50");
    const double start = std::stod(q.d.ask("SERV1:POS?"));
    q.d.ask("SERV1:POS " + num(start + 5000));
    q.d.run(5);
    EXPECT_EQ(q.d.ask("SERV1:MOV?"), "1\n");
    q.d.ask("SERV1:STOP");
    const double stoppedAt = std::stod(q.d.ask("SERV1:TARG?"));
    q.d.run(5);
    EXPECT_EQ(q.d.ask("SERV1:MOV?"), "0\n");
    EXPECT_NEAR(std::stod(q.d.ask("SERV1:POS?")), stoppedAt, 1e-6);
    q.d.ask("SERV1:POS " + num(start + 5000));
    q.d.run(1);
    q.d.ask("SYST:EST");
    EXPECT_EQ(q.d.ask("SERV1:STAT?;MOV?"), "0;0\n");
    q.d.run(2);
    EXPECT_EQ(q.d.fw.channelStatus(0).dacCode, 0);
}

}  // namespace

// Control lock, access token, watchdog, emergency stop, sequences, servo and recorder of
// the virtual PC/104, driven through its command engine as a host would.
#include "firmware/dac.h"
#include "firmware/firmware.h"
#include "firmware/recorder.h"
#include "protocol/response_assembler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <thread>
#include <utility>

using piezo::firmware::Firmware;
using piezo::firmware::FirmwareConfig;

namespace {

FirmwareConfig quiet(const std::string& profile = "linear:2/1,1") {
    FirmwareConfig c;
    c.profile = profile;
    c.noiseRmsCounts = 0.0;
    c.watchdogS = 0.0;
    c.channels = 3;
    return c;
}

std::string ask(Firmware& fw, int s, const std::string& line) {
    std::string r = fw.execute(s, line);
    if (!r.empty() && r.back() == '\n')
        r.pop_back();
    return r;
}

std::string errorCode(Firmware& fw, int s) {
    const std::string e = ask(fw, s, "SYST:ERR?");
    return e.substr(0, e.find(','));
}

}  // namespace

TEST(FirmwareLock, SecondConnectionIsRefusedMotionWhileTheFirstHoldsControl) {
    Firmware fw(quiet());
    const int a = fw.openSession(), b = fw.openSession();
    ask(fw, a, "SYST:LOCK ON");
    EXPECT_EQ(ask(fw, a, "SYST:LOCK?"), "1");
    EXPECT_EQ(ask(fw, b, "SYST:LOCK:OWN?"), "OTHER");
    ask(fw, b, "SOUR1:VOLT 10");
    EXPECT_EQ(errorCode(fw, b), "-203");
    EXPECT_EQ(ask(fw, b, "SOUR1:VOLT?"), "0.000000");  // nothing changed
    ask(fw, b, "SYST:LOCK ON");
    EXPECT_EQ(errorCode(fw, b), "-203");
    EXPECT_NE(ask(fw, b, "MEAS1:POS?"), "");  // reading is always allowed
    ask(fw, b, "SYST:LOCK OFF");              // not b's to release
    EXPECT_EQ(errorCode(fw, b), "-203");
    EXPECT_EQ(ask(fw, b, "SYST:LOCK:OWN?"), "OTHER");
    ask(fw, a, "SOUR1:VOLT 10");
    EXPECT_EQ(errorCode(fw, a), "0");
    ask(fw, a, "SYST:LOCK OFF");
    ask(fw, b, "SOUR1:VOLT 20");
    EXPECT_EQ(errorCode(fw, b), "0");
}

TEST(FirmwareLock, LosingTheControllingConnectionRampsEverythingToZero) {
    Firmware fw(quiet());
    const int a = fw.openSession(), observer = fw.openSession();
    ask(fw, a, "SYST:LOCK ON;:SOUR1:VOLT 100;:SOUR2:VOLT 50");
    fw.tick(200);
    EXPECT_GT(fw.channelStatus(0).dacCode, 40000);
    fw.closeSession(a);  // no SYST:LOCK OFF: the host died
    EXPECT_EQ(fw.channelStatus(0).targetCode, 0);
    fw.tick(200);  // 100 V at 1000 V/s needs 100 ms
    EXPECT_EQ(fw.channelStatus(0).dacCode, 0);
    EXPECT_EQ(fw.channelStatus(1).dacCode, 0);
    EXPECT_EQ(errorCode(fw, observer), "201");
}

TEST(FirmwareToken, WithoutTheTokenOnlyIdnAnswers) {
    FirmwareConfig c = quiet();
    c.token = "s3cret";
    Firmware fw(c);
    const int s = fw.openSession();
    EXPECT_FALSE(ask(fw, s, "*IDN?").empty());
    EXPECT_EQ(ask(fw, s, "MEAS1:POS?"), "");
    EXPECT_EQ(ask(fw, s, "SYST:ERR?"), "");
    ask(fw, s, "SOUR1:VOLT 10");
    ask(fw, s, "SYST:AUTH \"wrong\"");
    EXPECT_EQ(ask(fw, s, "SOUR1:VOLT?"), "");
    ask(fw, s, "SYST:AUTH \"s3cret\"");
    EXPECT_EQ(ask(fw, s, "SOUR1:VOLT?"), "0.000000")
        << "the unauthenticated write must not have happened";
    // The queue holds what was refused before authentication.
    EXPECT_EQ(errorCode(fw, s), "-203");
}

TEST(FirmwareWatchdog, SilentControllerIsRampedToZeroAndTheEventQueued) {
    FirmwareConfig c = quiet();
    c.watchdogS = 0.2;
    Firmware fw(c);
    const int s = fw.openSession();
    ask(fw, s, "SOUR1:VOLT 75");
    fw.tick(100);
    EXPECT_EQ(ask(fw, s, "SYST:WDOG:STAT?"), "ARMED");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    fw.tick(100);  // 75 V at 1000 V/s: 75 ms
    EXPECT_TRUE(fw.watchdogTripped());
    EXPECT_EQ(fw.channelStatus(0).dacCode, 0);
    EXPECT_EQ(ask(fw, s, "SYST:WDOG:STAT?"), "ARMED") << "the query itself re-arms";
    EXPECT_EQ(errorCode(fw, s), "201");
}

TEST(FirmwareEstop, RampsEveryChannelAndAbortsSequences) {
    Firmware fw(quiet());
    const int s = fw.openSession();
    ask(fw, s, "SOUR1:VOLT 100;:SEQ2:SINE 50,20,1,10");
    fw.tick(300);
    ask(fw, s, "SYST:EST");
    fw.tick(200);
    EXPECT_EQ(fw.channelStatus(0).dacCode, 0);
    EXPECT_EQ(fw.channelStatus(1).dacCode, 0);
    EXPECT_EQ(ask(fw, s, "SEQ2:STAT?"), "ABORTED");
    EXPECT_EQ(errorCode(fw, s), "202");
}

TEST(FirmwareSequence, UpDownStaircaseVisitsEveryLevelOnTheDevicesClock) {
    Firmware fw(quiet());
    const int s = fw.openSession();
    ask(fw, s, "SOUR1:SLEW 1e6");
    ask(fw, s, "SEQ1:STAIR 0,1,0.25,0.01,UPDOWN");  // 0, .25, .5, .75, 1, .75, ... 0; 10 ms each
    EXPECT_EQ(ask(fw, s, "SEQ1:STAT?"), "RUNNING");
    std::vector<std::int32_t> seen;
    for (int level = 0; level < 9; ++level) {
        fw.tick(5);
        seen.push_back(std::stoi(ask(fw, s, "SOUR1:DAC?")));
        fw.tick(5);
    }
    const std::vector<double> volts = {0, .25, .5, .75, 1, .75, .5, .25, 0};
    for (std::size_t i = 0; i < volts.size(); ++i)
        EXPECT_EQ(seen[i], piezo::firmware::voltsToCode(volts[i])) << "level " << i;
    EXPECT_EQ(ask(fw, s, "SEQ1:STAT?"), "DONE");
    EXPECT_EQ(ask(fw, s, "SEQ1:PROG?"), "1.000000");
}

TEST(FirmwareSequence, BadSequencesAreRefusedBeforeAnythingMoves) {
    Firmware fw(quiet());
    const int s = fw.openSession();
    for (const char* bad : {"SEQ1:STAIR 0,150,0,0.01,UP", "SEQ1:STAIR 0,151,1,0.01,UP",
                            "SEQ1:STAIR 0,10,1,-1,UP", "SEQ1:STAIR 0,10,1,0.1,SIDEWAYS",
                            "SEQ1:SINE 100,60,1,1", "SEQ1:STEP 0,200,1,1", "SEQ1:TRI 50,10,0,1"}) {
        ask(fw, s, bad);
        EXPECT_NE(errorCode(fw, s), "0") << bad;
        EXPECT_EQ(ask(fw, s, "SEQ1:STAT?"), "IDLE") << bad;
    }
    fw.tick(10);
    EXPECT_EQ(fw.channelStatus(0).dacCode, 0);
}

TEST(FirmwareSequence, StepChangesAtTheGivenTickAndProgressAdvances) {
    Firmware fw(quiet());
    const int s = fw.openSession();
    ask(fw, s, "SOUR1:SLEW 1e6");
    ask(fw, s, "SEQ1:STEP 10,20,0.5,0.5");
    fw.tick(499);
    EXPECT_EQ(fw.channelStatus(0).targetCode, piezo::firmware::voltsToCode(10));
    fw.tick(2);
    EXPECT_EQ(fw.channelStatus(0).targetCode, piezo::firmware::voltsToCode(20));
    EXPECT_NEAR(std::stod(ask(fw, s, "SEQ1:PROG?")), 0.5, 0.002);
    ask(fw, s, "SOUR1:VOLT 5");
    EXPECT_EQ(errorCode(fw, s), "-221") << "a running sequence owns the output";
    ask(fw, s, "SEQ1:ABOR");
    EXPECT_EQ(ask(fw, s, "SEQ1:STAT?"), "ABORTED");
}

TEST(FirmwareServo, ClosedLoopReachesTheSetpointAndEngagesBumplessly) {
    Firmware fw(quiet());  // 2/(s+1) counts per code
    const int s = fw.openSession();
    ask(fw, s, "SOUR1:SLEW 1e6;:SOUR1:DAC 1000");
    fw.tick(10000);
    const int before = fw.channelStatus(0).dacCode;
    ask(fw, s, "SERV1:PID 0.2,1,0");
    ask(fw, s, "SERV1:STAT ON");
    EXPECT_EQ(errorCode(fw, s), "0");
    fw.tick(1);
    EXPECT_NEAR(fw.channelStatus(0).dacCode, before, 2)
        << "engaging the loop must not kick the output";
    ask(fw, s, "SERV1:COUN 4000");
    fw.tick(20000);  // 20 s
    EXPECT_NEAR(fw.channelStatus(0).counts, 4000, 2);
    EXPECT_NEAR(fw.channelStatus(0).dacCode, 2000, 3);
    EXPECT_EQ(errorCode(fw, s), "203") << "the step's arrival on target is an event";
    ask(fw, s, "SOUR1:VOLT 1");
    EXPECT_EQ(errorCode(fw, s), "-221");
    ask(fw, s, "SERV1:PID -1,0,0");
    EXPECT_EQ(errorCode(fw, s), "-222");
}

TEST(FirmwareServo, SetpointBeyondTheStrokeSaturatesInsideZeroTo150Volts) {
    Firmware fw(quiet());
    const int s = fw.openSession();
    ask(fw, s, "SERV1:PID 5,50,0;:SERV1:STAT ON;:SERV1:COUN 1e6");  // far beyond 2 x 65535
    for (int i = 0; i < 50; ++i) {
        fw.tick(100);
        const auto st = fw.channelStatus(0);
        ASSERT_GE(st.dacCode, 0);
        ASSERT_LE(st.dacCode, piezo::firmware::kDacMax);
    }
    EXPECT_EQ(fw.channelStatus(0).dacCode, piezo::firmware::kDacMax);
}

TEST(FirmwareRecorder, BlockHoldsEveryRecordInOrderWithNoLoss) {
    Firmware fw(quiet());
    const int s = fw.openSession();
    ask(fw, s, "REC:DEC 2;:REC:STAT ON;:SOUR1:VOLT 30");
    fw.tick(1000);
    const std::string response = fw.execute(s, "REC1:DATA?");
    piezo::protocol::ResponseAssembler ra;
    std::vector<piezo::protocol::ResponseAssembler::Response> out;
    ra.feed(response, out);
    ASSERT_EQ(out.size(), 1u);
    ASSERT_TRUE(out[0].block);
    const std::string& p = out[0].data;
    ASSERT_GE(p.size(), piezo::firmware::kBlockHeaderBytes);
    std::uint64_t first;
    std::uint32_t count, lost;
    std::memcpy(&first, p.data(), 8);
    std::memcpy(&count, p.data() + 8, 4);
    std::memcpy(&lost, p.data() + 12, 4);
    EXPECT_EQ(first, 0u);
    EXPECT_EQ(count, 500u);
    EXPECT_EQ(lost, 0u);
    ASSERT_EQ(p.size(), piezo::firmware::kBlockHeaderBytes + count * piezo::firmware::kRecordBytes);
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint64_t tick;
        std::memcpy(&tick, p.data() + 16 + i * 24, 8);
        ASSERT_EQ(tick, 2u * i);
    }
    EXPECT_EQ(ask(fw, s, "REC1:COUN?"), "0") << "a second read starts where the first stopped";
}

TEST(FirmwareRecorder, AHostCapsEachBlockAndTheRestWaitsForTheNextRead) {
    Firmware fw(quiet());
    const int s = fw.openSession();
    ask(fw, s, "REC:STAT ON");
    fw.tick(100);
    auto countOf = [&](const std::string& line) {
        std::vector<piezo::protocol::ResponseAssembler::Response> out;
        piezo::protocol::ResponseAssembler().feed(fw.execute(s, line), out);
        std::uint32_t count = 0;
        if (out.size() == 1 && out[0].block && out[0].data.size() >= 16)
            std::memcpy(&count, out[0].data.data() + 8, 4);
        return count;
    };
    EXPECT_EQ(countOf("REC1:DATA? 30"), 30u);
    EXPECT_EQ(ask(fw, s, "REC1:COUN?"), "70");
    EXPECT_EQ(countOf("REC1:DATA?"), 70u);
    // Out-of-range limits are refused with the value and the range; nothing is read.
    fw.tick(10);
    EXPECT_EQ(ask(fw, s, "REC1:DATA? 0;:SYST:ERR?"),
              ";-222,\"Data out of range; record limit 0 outside 1..20000\"");
    EXPECT_EQ(ask(fw, s, "REC1:DATA? 20001;:SYST:ERR?").substr(0, 6), ";-222,");
    EXPECT_EQ(ask(fw, s, "REC1:DATA? 2.5;:SYST:ERR?").substr(0, 6), ";-222,");
    EXPECT_EQ(ask(fw, s, "REC1:DATA? 1,2;:SYST:ERR?").substr(0, 6), ";-108,");
    EXPECT_EQ(ask(fw, s, "REC1:COUN?"), "10");
    // Other queries still refuse parameters.
    EXPECT_EQ(ask(fw, s, "REC1:COUN? 5;:SYST:ERR?").substr(0, 6), ";-108,");
}

TEST(FirmwareRecorder, OverflowIsCountedNotSilent) {
    FirmwareConfig c = quiet();
    c.recorderCapacity = 100;
    Firmware fw(c);
    const int s = fw.openSession();
    ask(fw, s, "REC:STAT ON");
    fw.tick(250);
    const std::string response = fw.execute(s, "REC1:DATA?");
    std::vector<piezo::protocol::ResponseAssembler::Response> out;
    piezo::protocol::ResponseAssembler().feed(response, out);
    ASSERT_EQ(out.size(), 1u);
    std::uint32_t count, lost;
    std::memcpy(&count, out[0].data.data() + 8, 4);
    std::memcpy(&lost, out[0].data.data() + 12, 4);
    EXPECT_EQ(count, 100u);
    EXPECT_EQ(lost, 150u);
}

TEST(FirmwareErrors, ErrAllDrainsTheQueueSoAWritesVerdictIsItsOwn) {
    Firmware fw(quiet());
    const int s = fw.openSession();
    ask(fw, s, "SYST:EST");  // queues the event 202 to every connection, this one too
    const std::string verdict = ask(fw, s, "SOUR1:VOLT 200;:SYST:ERR:ALL?");
    EXPECT_EQ(verdict.substr(0, 4), "202,") << verdict;
    EXPECT_NE(verdict.find("-222,"), std::string::npos) << verdict;
    EXPECT_EQ(ask(fw, s, "SOUR1:VOLT 10;:SYST:ERR:ALL?"), "0,\"No error\"");
}

TEST(FirmwareErrors, AValueOutOfItsRangeOrNotWholeIsNamedAsWritten) {
    Firmware fw(quiet());
    const int s = fw.openSession();
    for (const auto& [line, error] : std::initializer_list<std::pair<const char*, const char*>>{
             // Was "150.0000 V outside 0..150 V": rounded to where it looked inside.
             {"SOUR1:VOLT 150.0000001",
              "-222,\"Data out of range; 150.0000001 V outside 0..150 V\""},
             {"SOUR1:VOLT -0.0000001", "-222,\"Data out of range; -0.0000001 V outside 0..150 V\""},
             // Was "DAC code 1.5 outside 0..65535".
             {"SOUR1:DAC 1.5",
              "-222,\"Data out of range; DAC code 1.5 is not a whole number (0..65535)\""},
             {"SOUR1:DAC 70000", "-222,\"Data out of range; DAC code 70000 outside 0..65535\""},
             {"*SAV 1.5", "-222,\"Data out of range; register 1.5 is not a whole number (0..9)\""},
         })
        EXPECT_EQ(ask(fw, s, std::string(line) + ";:SYST:ERR?"), error) << line;
    EXPECT_EQ(ask(fw, s, "SOUR1:VOLT?"), "0.000000") << "nothing was set";
}

// *SAV / *RCL on the virtual controller, in-process: what a register holds, that a new
// controller on the same state file recalls register 0, and that a damaged file is said,
// set aside and never half-loaded (issue 20).
#include "control/prandtl_ishlinskii.h"
#include "control/reference_shaper.h"
#include "firmware/firmware.h"
#include "firmware/state_file.h"
#include "ident/transfer_function.h"
#include "protocol/line_assembler.h"
#include "support/in_process_device.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using piezo::firmware::Firmware;
using piezo::firmware::FirmwareConfig;

namespace {

const std::string kNoError = "0,\"No error\"\n";

FirmwareConfig config(const std::string& stateFile) {
    FirmwareConfig c = piezo::test::InProcessDevice::config(1000);
    c.channels = 3;
    c.stateFile = stateFile;
    return c;
}

// A design, a reference path, the paper channel's PI model, positioning settings.
const std::string kSettings =
    "SERV2:PID 0.42031,0.0069472,13.14,0.31966;:SERV2:PID:WEIG 1,1;"
    ":SERV2:REF:FILT \"-0.018145,0.00043183/1,0.0277,0.00043183\",\"0.75604/1\",0,1.5,3.969,-0.5;"
    ":SERV2:REF:STAT ON;:SERV2:VEL 25;:SERV2:ACC 2.5;:SERV2:ONT:WIND 3;:SERV2:ONT:TIME 0.25;"
    ":SERV2:LIM -100,15000;:SOUR2:SLEW 500;:COAR2:FREQ 250;:COAR2:AMPL 80";

TEST(SavedSettings, ANewControllerOnTheSameFileRecallsRegisterZeroDoubleForDouble) {
    QTemporaryDir dir;
    const std::string file = dir.filePath("state/piezosim.txt").toStdString();
    std::string learned;
    {
        Firmware fw(config(file));
        const int s = fw.openSession();
        EXPECT_EQ(fw.execute(s, "SYST:ERR?"), kNoError) << "a clean start says nothing";
        ASSERT_EQ(fw.execute(s, kSettings + ";:SYST:ERR?"), kNoError);
        ASSERT_EQ(fw.execute(s, piezo::test::modelCommand(piezo::test::paperSteadyStateModel(), 2) +
                                    ";:HYST2:STAT ON;:SYST:ERR?"),
                  kNoError);
        EXPECT_EQ(fw.execute(s, "SYST:REG:CAT?"), "NONE\n");
        ASSERT_EQ(fw.execute(s, "*SAV 0;:SYST:ERR?"), kNoError);
        EXPECT_EQ(fw.execute(s, "SYST:REG:CAT?"), "0\n");
        learned = fw.execute(s, "*LRN?");
        EXPECT_EQ(fw.execute(s, "SYST:REG? 0"), learned);
    }
    Firmware again(config(file));
    const int s = again.openSession();
    const std::string notice = again.execute(s, "SYST:ERR?");
    EXPECT_EQ(notice.rfind("204,\"Saved state; recalled register 0 of " + file, 0), 0u) << notice;
    EXPECT_EQ(again.execute(s, "*LRN?"), learned);
    EXPECT_EQ(again.execute(s, "SERV2:LIM?;VEL?"), "-100.000,15000.000;25.000000\n");
    EXPECT_NE(learned.find("COAR2:FREQ 250;:COAR2:AMPL 80"), std::string::npos) << learned;
    EXPECT_EQ(again.execute(s, "HYST2:MOD?"),
              piezo::test::modelCommand(piezo::test::paperSteadyStateModel(), 2).substr(10) + "\n");
    EXPECT_EQ(again.execute(s, "SERV2:STAT?"), "0\n") << "a recall never closes a loop";
    EXPECT_EQ(again.channelStatus(1).dacCode, 0) << "nor moves an output";
}

TEST(SavedSettings, RecallRestoresARegisterAndRefusesAnEmptyOneOrOneOutOfRange) {
    Firmware fw(config(""));  // registers in memory only
    const int s = fw.openSession();
    ASSERT_EQ(fw.execute(s, kSettings + ";*SAV 3;:SYST:ERR?"), kNoError);
    const std::string saved = fw.execute(s, "*LRN?");
    fw.execute(s, "*RST;:SERV2:PID 1,1,1;:SERV2:LIM 0,10;:SERV2:REF:STAT OFF");
    ASSERT_NE(fw.execute(s, "*LRN?"), saved);
    EXPECT_EQ(fw.execute(s, "*RCL 3;:SYST:ERR?"), kNoError);
    EXPECT_EQ(fw.execute(s, "*LRN?"), saved);
    EXPECT_EQ(fw.execute(s, "*RCL 4;:SYST:ERR?"),
              "-221,\"Settings conflict; register 4 is empty (*SAV 4 first)\"\n");
    EXPECT_EQ(fw.execute(s, "*SAV 10;:SYST:ERR?"),
              "-222,\"Data out of range; register 10 outside 0..9\"\n");
    EXPECT_EQ(fw.execute(s, "*SAV one;:SYST:ERR?"),
              "-104,\"Data type error; 'one' is not a number\"\n");
}

TEST(SavedSettings, ATruncatedOrDamagedFileIsReportedSetAsideAndTheControllerStartsClean) {
    QTemporaryDir dir;
    const std::string file = dir.filePath("piezosim.txt").toStdString();
    {
        Firmware fw(config(file));
        const int s = fw.openSession();
        ASSERT_EQ(fw.execute(s, kSettings + ";*SAV 0;*SAV 1;:SYST:ERR?"), kNoError);
    }
    const Firmware clean(config(""));
    std::string text;
    {
        std::ifstream in(file);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    struct Damage {
        const char* what;
        std::string text;
        const char* said;
    };
    std::string flipped = text;
    flipped[flipped.find("SERV2:VEL 25") + 10] = '9';
    for (const Damage& d : {Damage{"truncated", text.substr(0, text.size() / 2), "truncated"},
                            Damage{"one digit changed", flipped, "does not match its hash"},
                            Damage{"not a state file", "hello\n", "not a piezosim state file"}}) {
        {
            std::ofstream out(file, std::ios::trunc);
            out << d.text;
        }
        Firmware fw(config(file));
        const int s = fw.openSession();
        const std::string notice = fw.execute(s, "SYST:ERR?");
        EXPECT_NE(notice.find(d.said), std::string::npos) << d.what << ": " << notice;
        EXPECT_NE(notice.find("set aside as " + file + ".corrupt-"), std::string::npos) << notice;
        EXPECT_NE(notice.find("started with default settings"), std::string::npos) << notice;
        EXPECT_EQ(fw.execute(s, "SYST:REG:CAT?"), "NONE\n") << d.what;
        EXPECT_EQ(fw.execute(s, "SERV2:VEL?"), "40.000000\n") << d.what << ": nothing half-loaded";
        EXPECT_FALSE(QFile::exists(QString::fromStdString(file))) << d.what;
        bool exists = true;
        piezo::firmware::StateRegisters none;
        EXPECT_TRUE(piezo::firmware::readStateFile(file, &none, &exists).empty());
        EXPECT_FALSE(exists);
        const QStringList aside = QDir(dir.path()).entryList({"piezosim.txt.corrupt-*"});
        EXPECT_FALSE(aside.isEmpty()) << d.what << ": the bad file is kept for a look";
        for (const QString& f : aside)
            QFile::remove(dir.filePath(f));
    }
}

TEST(SavedSettings, AnUnwritableStateFileFailsTheSaveAndKeepsTheOldRegister) {
    QTemporaryDir dir;
    const std::string file = dir.filePath("blocked/piezosim.txt").toStdString();
    QFile blocker(dir.filePath("blocked"));  // a file where the folder should be
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    Firmware fw(config(file));
    const int s = fw.openSession();
    const std::string error = fw.execute(s, "*SAV 2;:SYST:ERR?");
    EXPECT_EQ(error.rfind(
                  "-200,\"Execution error; register 2 not saved: cannot write " + file + ".tmp", 0),
              0u)
        << error;
    EXPECT_EQ(fw.execute(s, "SYST:REG:CAT?"), "NONE\n");
}

}  // namespace

TEST(SavedSettings, TheLongestSettingsLineTheControllerSaysCanBeSentBack) {
    // Twelve channels, each with the most a channel holds: a 64-operator PI model and a
    // 256-impulse reference path, every number at 17 digits. Before, a 64-operator model on
    // one channel made *LRN? 5933 bytes, and sent back it was refused (-363, over 4096).
    FirmwareConfig c = config("");
    c.channels = 12;
    Firmware fw(c);
    const int s = fw.openSession();
    const auto model = piezo::control::PrandtlIshlinskii(
        piezo::control::PrandtlIshlinskii::uniformThresholds(
            piezo::control::kMaxHysteresisOperators, 65535.0),
        std::vector<double>(piezo::control::kMaxHysteresisOperators, 1.0 / 3.0), 1234.56789);
    ASSERT_EQ(model.operators(), piezo::control::kMaxHysteresisOperators);
    std::string filter = "\"-0.018145,0.00043183/1,0.0277,0.00043183\",\"0.75604/1\"";
    const int impulses = static_cast<int>(piezo::control::kMaxShaperImpulses);
    for (int i = 0; i < impulses; ++i)
        filter +=
            "," + piezo::ident::formatNumber(i / 3.0, 17) + "," +
            piezo::ident::formatNumber(
                i + 1 < impulses ? 1.0 / 3.0 / impulses : 1.0 - (impulses - 1) / 3.0 / impulses,
                17);
    for (int ch = 1; ch <= 12; ++ch) {
        const std::string n = std::to_string(ch);
        ASSERT_EQ(fw.execute(s, piezo::test::modelCommand(model, ch) + ";:SERV" + n + ":REF:FILT " +
                                    filter + ";:SYST:ERR?"),
                  kNoError)
            << ch;
    }
    const std::string learned = fw.execute(s, "*LRN?");
    std::printf("[ figure ] the longest *LRN? answer: %zu bytes\n", learned.size());
    ASSERT_GT(learned.size(), 100'000u);

    // Sent to a controller as a host sends it: through its line assembler, as one line.
    Firmware other(c);
    const int t = other.openSession();
    piezo::protocol::LineAssembler assembler;
    std::vector<piezo::protocol::LineAssembler::Line> lines;
    assembler.feed(learned, lines);
    ASSERT_EQ(lines.size(), 1u);
    ASSERT_FALSE(lines[0].overrun) << learned.size() << " bytes";
    EXPECT_EQ(other.execute(t, lines[0].text + ";:SYST:ERR?"), kNoError);
    EXPECT_EQ(other.execute(t, "*LRN?"), learned);
}

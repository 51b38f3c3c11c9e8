#include "protocol/line_assembler.h"
#include "protocol/response_assembler.h"
#include "protocol/scpi_parser.h"

#include <gtest/gtest.h>

using namespace piezo::protocol;

TEST(ScpiParser, ShortAndLongFormsWithSuffixAndQuery) {
    auto units = parseScpiLine("source3:voltage?");
    ASSERT_EQ(units.size(), 1u);
    ASSERT_FALSE(units[0].error);
    const ScpiCommand& c = units[0].command;
    EXPECT_TRUE(c.query);
    ASSERT_EQ(c.path.size(), 2u);
    EXPECT_EQ(c.path[0].mnemonic, "SOURCE");
    EXPECT_EQ(c.path[0].suffix, 3);
    EXPECT_TRUE(matchesMnemonic(c.path[0].mnemonic, "SOURce"));
    EXPECT_TRUE(matchesMnemonic("SOUR", "SOURce"));
    EXPECT_FALSE(matchesMnemonic("SOU", "SOURce"));
    EXPECT_FALSE(matchesMnemonic("SOURC", "SOURce"));
}

TEST(ScpiParser, CompoundLineKeepsRelativePathAndParameters) {
    auto units = parseScpiLine("SOUR1:VOLT 10.5;DAC?;:SYST:ERR?");
    ASSERT_EQ(units.size(), 3u);
    EXPECT_EQ(units[0].command.params, std::vector<std::string>{"10.5"});
    // "DAC?" after ';' is relative to SOUR1.
    ASSERT_EQ(units[1].command.path.size(), 2u);
    EXPECT_EQ(units[1].command.path[0].mnemonic, "SOUR");
    EXPECT_EQ(units[1].command.path[1].mnemonic, "DAC");
    EXPECT_EQ(units[2].command.path[0].mnemonic, "SYST");
}

TEST(ScpiParser, QuotedParametersMayHoldSeparators) {
    auto units = parseScpiLine("SYST:AUTH \"a;b,c\"");
    ASSERT_EQ(units.size(), 1u);
    ASSERT_EQ(units[0].command.params.size(), 1u);
    EXPECT_EQ(parseScpiString(units[0].command.params[0]).value(), "a;b,c");
}

TEST(ScpiParser, GarbageIsASyntaxErrorNotACrash) {
    for (const char* bad :
         {"\x01\x02\xff", ":", "SOUR1::VOLT 1", "1SOUR", "SOUR1:VOLT 1,", "\"open"}) {
        auto units = parseScpiLine(bad);
        ASSERT_FALSE(units.empty()) << bad;
        EXPECT_TRUE(units[0].error.has_value()) << bad;
    }
}

TEST(ScpiParser, NumbersAreDecimalOnly) {
    EXPECT_DOUBLE_EQ(parseScpiNumber("1.5e2").value(), 150.0);
    EXPECT_FALSE(parseScpiNumber("0x10"));
    EXPECT_FALSE(parseScpiNumber("nan"));
    EXPECT_FALSE(parseScpiNumber("inf"));
    EXPECT_FALSE(parseScpiNumber("12V"));
}

TEST(LineAssembler, SplitsLinesAcceptsCrLfAndCapsLength) {
    LineAssembler a(8);
    std::vector<LineAssembler::Line> lines;
    a.feed("*IDN?\r\nMEAS", lines);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(lines[0].text, "*IDN?");
    a.feed("1:POS?\n0123456789ABCDEF\nOK\n", lines);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[1].text, "MEAS1:PO");  // capped at 8 bytes
    EXPECT_TRUE(lines[1].overrun);
    EXPECT_TRUE(lines[2].overrun);
    EXPECT_EQ(lines[3].text, "OK");
    EXPECT_FALSE(lines[3].overrun);
}

TEST(ResponseAssembler, ReadsLinesAndDefiniteBlocksContainingNewlines) {
    const std::string payload("a\nb\0c", 5);
    const std::string stream = "1.25\n" + makeDefiniteBlock(payload) + "\nlast\n";
    ResponseAssembler r;
    std::vector<ResponseAssembler::Response> out;
    // Byte by byte, as a slow serial line would deliver it.
    for (char c : stream)
        r.feed(std::string_view(&c, 1), out);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[0].data, "1.25");
    EXPECT_TRUE(out[1].block);
    EXPECT_EQ(out[1].data, payload);
    EXPECT_FALSE(out[1].malformed);
    EXPECT_EQ(out[2].data, "last");
}

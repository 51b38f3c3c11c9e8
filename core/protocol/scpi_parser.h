#pragma once
// Parses one SCPI program line into commands: ';'-separated units, ':'-separated
// header nodes with numeric suffixes, short/long mnemonic forms, '?' queries, and
// comma-separated parameters (quoted strings kept intact). Pure text in, structure
// out: it knows nothing of the device, so the same parser serves every transport.
#include "protocol/scpi_error.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace piezo::protocol {

struct ScpiNode {
    std::string mnemonic;  ///< upper-cased, without suffix
    int suffix = 0;        ///< 0 when none was written
};

struct ScpiCommand {
    bool common = false;  ///< IEEE 488.2 common command such as *IDN?
    bool query = false;
    std::vector<ScpiNode> path;
    std::vector<std::string> params;  ///< trimmed; quoted strings keep their quotes
};

/// A unit of a line: either a parsed command or the error that stopped its parsing.
struct ScpiUnit {
    ScpiCommand command;
    std::optional<ScpiErrorEntry> error;
};

std::vector<ScpiUnit> parseScpiLine(std::string_view line);

/// True when a unit of the line is a query ("SYST:REG? 3", "SOUR1:VOLT 2;:SOUR1:VOLT?"):
/// exactly then the controller answers the line (a field per query, empty when it failed).
bool hasQuery(std::string_view line);

/// True when `node` is the short or long form of `pattern` ("VOLTage": VOLT or VOLTAGE).
bool matchesMnemonic(std::string_view mnemonic, std::string_view pattern);

/// Numeric parameter (decimal with optional exponent). Returns nullopt when not a number
/// or not finite.
std::optional<double> parseScpiNumber(std::string_view text);
/// Boolean parameter: ON/OFF/1/0 (case-insensitive).
std::optional<bool> parseScpiBool(std::string_view text);
/// Strips the quotes of a quoted string parameter ("abc" or 'abc'); nullopt if unquoted.
std::optional<std::string> parseScpiString(std::string_view text);

}  // namespace piezo::protocol

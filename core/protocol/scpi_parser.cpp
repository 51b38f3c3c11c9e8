#include "protocol/scpi_parser.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace piezo::protocol {
namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

bool isPrintable(std::string_view s) {
    for (unsigned char c : s)
        if (c < 0x20 && c != '\t')
            return false;
        else if (c >= 0x7f)
            return false;
    return true;
}

// Splits at `sep` outside quoted strings. Returns false on an unterminated quote.
bool splitOutsideQuotes(std::string_view s, char sep, std::vector<std::string_view>& parts) {
    char quote = 0;
    std::size_t start = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        if (quote) {
            if (c == quote)
                quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == sep) {
            parts.push_back(s.substr(start, i - start));
            start = i + 1;
        }
    }
    parts.push_back(s.substr(start));
    return quote == 0;
}

ScpiErrorEntry err(ScpiError code, std::string detail) {
    return {code, std::move(detail)};
}

// Parses "SOUR1:VOLT?" (no leading colon) into nodes; returns an error on bad syntax.
std::optional<ScpiErrorEntry> parseHeader(std::string_view header, ScpiCommand& cmd) {
    if (!header.empty() && header.back() == '?') {
        cmd.query = true;
        header.remove_suffix(1);
    }
    if (header.empty())
        return err(ScpiError::SyntaxError, "empty header");
    std::vector<std::string_view> nodes;
    splitOutsideQuotes(header, ':', nodes);
    for (std::string_view n : nodes) {
        if (n.empty())
            return err(ScpiError::SyntaxError, "empty header node");
        std::size_t i = 0;
        while (i < n.size() && std::isalpha(static_cast<unsigned char>(n[i])))
            ++i;
        if (i == 0)
            return err(ScpiError::SyntaxError, "header node must start with a letter");
        std::size_t digits = i;
        while (digits < n.size() && std::isdigit(static_cast<unsigned char>(n[digits])))
            ++digits;
        if (digits != n.size())
            return err(ScpiError::SyntaxError,
                       "invalid character in header '" + std::string(n) + "'");
        if (digits - i > 4)
            return err(ScpiError::HeaderSuffixOutOfRange, std::string(n));
        ScpiNode node;
        node.mnemonic.reserve(i);
        for (std::size_t k = 0; k < i; ++k)
            node.mnemonic.push_back(
                static_cast<char>(std::toupper(static_cast<unsigned char>(n[k]))));
        if (digits > i) {
            node.suffix = std::atoi(std::string(n.substr(i)).c_str());
            if (node.suffix == 0)
                return err(ScpiError::HeaderSuffixOutOfRange, std::string(n));
        }
        cmd.path.push_back(std::move(node));
    }
    return std::nullopt;
}

}  // namespace

std::vector<ScpiUnit> parseScpiLine(std::string_view line) {
    std::vector<ScpiUnit> units;
    if (!isPrintable(line)) {
        units.push_back({{}, err(ScpiError::SyntaxError, "non-printable character in command")});
        return units;
    }
    std::vector<std::string_view> pieces;
    if (!splitOutsideQuotes(line, ';', pieces)) {
        units.push_back({{}, err(ScpiError::SyntaxError, "unterminated string")});
        return units;
    }
    std::vector<ScpiNode> previousPath;  // for SCPI's relative headers after ';'
    bool first = true;
    for (std::string_view piece : pieces) {
        piece = trim(piece);
        if (piece.empty()) {
            if (pieces.size() == 1)
                return units;  // blank line: nothing to do
            units.push_back({{}, err(ScpiError::SyntaxError, "empty command between ';'")});
            first = false;
            continue;
        }
        ScpiUnit unit;
        std::size_t sp = 0;
        while (sp < piece.size() && piece[sp] != ' ' && piece[sp] != '\t')
            ++sp;
        std::string_view header = piece.substr(0, sp);
        std::string_view rest = trim(piece.substr(sp));
        ScpiCommand& cmd = unit.command;
        if (!header.empty() && header.front() == '*') {
            cmd.common = true;
            header.remove_prefix(1);
            if (auto e = parseHeader(header, cmd))
                unit.error = e;
            else if (cmd.path.size() != 1)
                unit.error = err(ScpiError::SyntaxError, "common command with ':'");
        } else {
            bool absolute = first;
            if (!header.empty() && header.front() == ':') {
                absolute = true;
                header.remove_prefix(1);
            }
            if (auto e = parseHeader(header, cmd)) {
                unit.error = e;
            } else {
                if (!absolute && !previousPath.empty()) {
                    std::vector<ScpiNode> full(previousPath.begin(), previousPath.end() - 1);
                    full.insert(full.end(), cmd.path.begin(), cmd.path.end());
                    cmd.path = std::move(full);
                }
                previousPath = cmd.path;
            }
        }
        if (!unit.error && !rest.empty()) {
            std::vector<std::string_view> params;
            splitOutsideQuotes(rest, ',', params);
            for (std::string_view p : params) {
                p = trim(p);
                if (p.empty()) {
                    unit.error = err(ScpiError::SyntaxError, "empty parameter");
                    break;
                }
                cmd.params.emplace_back(p);
            }
        }
        units.push_back(std::move(unit));
        first = false;
    }
    return units;
}

bool hasQuery(std::string_view line) {
    const std::vector<ScpiUnit> units = parseScpiLine(line);
    return std::any_of(units.begin(), units.end(),
                       [](const ScpiUnit& u) { return u.command.query; });
}

bool matchesMnemonic(std::string_view mnemonic, std::string_view pattern) {
    std::size_t shortLen = 0;
    while (shortLen < pattern.size() && std::isupper(static_cast<unsigned char>(pattern[shortLen])))
        ++shortLen;
    auto equalsUpper = [](std::string_view a, std::string_view b) {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (a[i] != std::toupper(static_cast<unsigned char>(b[i])))
                return false;
        return true;
    };
    return equalsUpper(mnemonic, pattern.substr(0, shortLen)) || equalsUpper(mnemonic, pattern);
}

std::optional<double> parseScpiNumber(std::string_view text) {
    if (text.empty() || text.size() > 64)
        return std::nullopt;
    const std::string s(text);
    const char* begin = s.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin || *end != '\0' || !std::isfinite(v))
        return std::nullopt;
    // strtod accepts hex floats and "inf"/"nan"; SCPI numbers are decimal only.
    for (char c : s)
        if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
              c == 'e' || c == 'E'))
            return std::nullopt;
    return v;
}

std::optional<bool> parseScpiBool(std::string_view text) {
    std::string u;
    for (char c : text)
        u.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
    if (u == "ON" || u == "1")
        return true;
    if (u == "OFF" || u == "0")
        return false;
    return std::nullopt;
}

std::optional<std::string> parseScpiString(std::string_view text) {
    if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') &&
        text.back() == text.front())
        return std::string(text.substr(1, text.size() - 2));
    return std::nullopt;
}

}  // namespace piezo::protocol

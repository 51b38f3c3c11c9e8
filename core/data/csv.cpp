#include "data/csv.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace piezo::data {

namespace {

std::string clean(std::string s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos)
        return {};
    s = s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"')
        s = s.substr(1, s.size() - 2);
    return s;
}

std::string lower(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::vector<std::string> split(const std::string& line, char delim) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
        if (c == '"')
            quoted = !quoted;
        if (c == delim && !quoted) {
            cells.push_back(clean(cell));
            cell.clear();
        } else {
            cell += c;
        }
    }
    cells.push_back(clean(cell));
    return cells;
}

std::string ordinal(std::size_t i) {
    const std::size_t n = i + 1;
    const char* suffix = (n % 100 >= 11 && n % 100 <= 13) ? "th"
                         : n % 10 == 1                    ? "st"
                         : n % 10 == 2                    ? "nd"
                         : n % 10 == 3                    ? "rd"
                                                          : "th";
    return std::to_string(n) + suffix;
}

}  // namespace

std::optional<CsvColumns> parseCsvColumns(const std::string& text, const std::string& source,
                                          const std::vector<ColumnRequest>& columns,
                                          std::string* error) {
    std::string dummy;
    std::string& err = error ? *error : dummy;
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    bool haveHeader = false;
    char delim = ',';
    std::vector<std::size_t> index(columns.size(), std::string::npos);
    CsvColumns out;
    out.found.assign(columns.size(), false);
    out.values.assign(columns.size(), {});
    out.names.assign(columns.size(), {});
    while (std::getline(in, line)) {
        ++lineNo;
        const std::string trimmed = clean(line);
        if (trimmed.empty() || trimmed[0] == '#')
            continue;
        if (!haveHeader) {
            const auto pos = line.find_first_of(",;\t");
            delim = pos == std::string::npos ? ',' : line[pos];
            out.header = split(line, delim);
            for (std::size_t c = 0; c < columns.size(); ++c) {
                std::vector<std::string> names{columns[c].name};
                names.insert(names.end(), columns[c].alternatives.begin(),
                             columns[c].alternatives.end());
                for (std::size_t a = 0; a < names.size() && index[c] == std::string::npos; ++a)
                    for (std::size_t h = 0; h < out.header.size(); ++h)
                        if (lower(out.header[h]) == lower(names[a])) {
                            index[c] = h;
                            out.names[c] = names[a];
                            break;
                        }
                out.found[c] = index[c] != std::string::npos;
                if (!out.found[c] && columns[c].required) {
                    std::string have, nor;
                    for (const auto& h : out.header)
                        have += (have.empty() ? "" : ", ") + h;
                    for (std::size_t a = 1; a < names.size(); ++a)
                        nor += (a == 1 ? " (nor '" : ", '") + names[a] + "'" +
                               (a + 1 == names.size() ? ")" : "");
                    err = source + ":" + std::to_string(lineNo) + ": no column '" +
                          columns[c].name + "'" + nor + " in the header (columns: " + have + ")";
                    return std::nullopt;
                }
            }
            haveHeader = true;
            continue;
        }
        const std::vector<std::string> cells = split(line, delim);
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (!out.found[c])
                continue;
            const std::string where = source + ":" + std::to_string(lineNo) + ": column '" +
                                      out.names[c] + "' (" + ordinal(index[c]) + ")";
            if (index[c] >= cells.size()) {
                err = where + ": the row has only " + std::to_string(cells.size()) + " cells";
                return std::nullopt;
            }
            std::string cell = cells[index[c]];
            if (!cell.empty() && cell[0] == '+')
                cell.erase(0, 1);
            double v = 0.0;
            const char* end = cell.data() + cell.size();
            const auto res = std::from_chars(cell.data(), end, v);
            if (cell.empty()) {
                err = where + ": the cell is empty";
                return std::nullopt;
            }
            if (res.ec == std::errc::result_out_of_range) {
                err = where + ": '" + cells[index[c]] + "' is out of the range of a double";
                return std::nullopt;
            }
            if (res.ec != std::errc() || res.ptr != end) {
                err = where + ": '" + cells[index[c]] + "' is not a number";
                return std::nullopt;
            }
            if (!std::isfinite(v)) {
                err = where + ": '" + cells[index[c]] + "' is not finite (NaN or Inf)";
                return std::nullopt;
            }
            out.values[c].push_back(v);
        }
        out.lines.push_back(lineNo);
    }
    if (!haveHeader) {
        err = source + ": the file is empty (a header row and data rows are needed)";
        return std::nullopt;
    }
    return out;
}

std::optional<CsvColumns> readCsvColumns(const std::string& path,
                                         const std::vector<ColumnRequest>& columns,
                                         std::string* error) {
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        if (error)
            *error = path + ": cannot be read (" + std::strerror(errno) + ")";
        return std::nullopt;
    }
    std::ostringstream ss;
    ss << f.rdbuf();
    return parseCsvColumns(ss.str(), path, columns, error);
}

}  // namespace piezo::data

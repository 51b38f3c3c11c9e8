#include "cli_options.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace piezoctl {

bool parseLongOptions(const std::vector<std::string>& args, const std::vector<std::string>& known,
                      std::map<std::string, std::string>* values, std::string* error) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.size() < 3 || a.compare(0, 2, "--") != 0) {
            *error = "unexpected argument '" + a + "' (options are --name value)";
            return false;
        }
        const std::string name = a.substr(2);
        if (std::find(known.begin(), known.end(), name) == known.end()) {
            *error = "unknown option '" + a + "'";
            return false;
        }
        if (i + 1 >= args.size()) {
            *error = "option '" + a + "' needs a value";
            return false;
        }
        if (!values->emplace(name, args[++i]).second) {
            *error = "option '" + a + "' given twice";
            return false;
        }
    }
    return true;
}

bool numberOption(const std::map<std::string, std::string>& values, const std::string& name,
                  double fallback, double* out, std::string* error) {
    const auto it = values.find(name);
    if (it == values.end()) {
        *out = fallback;
        return true;
    }
    const std::string& t = it->second;
    const char* begin = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
    const char* end = t.data() + t.size();
    double v = 0;
    const auto res = std::from_chars(begin, end, v);
    if (t.empty() || res.ec != std::errc() || res.ptr != end || !std::isfinite(v)) {
        *error = "--" + name + " '" + t + "' is not a number";
        return false;
    }
    *out = v;
    return true;
}

std::optional<int> readCommandOptions(const char* command, const char* usage,
                                      const QStringList& args,
                                      const std::vector<std::string>& known, CommandIo& io,
                                      std::map<std::string, std::string>* values) {
    if (args.contains(QLatin1String("--help"))) {
        io.out << usage;
        return 0;
    }
    std::vector<std::string> plain;
    for (const QString& a : args)
        plain.push_back(a.toStdString());
    std::string error;
    if (!parseLongOptions(plain, known, values, &error))
        return badInput(io, command, error);
    return std::nullopt;
}

int badInput(CommandIo& io, const char* command, const std::string& why) {
    io.err << "piezoctl " << command << ": " << QString::fromStdString(why) << "\n";
    return 2;
}

}  // namespace piezoctl

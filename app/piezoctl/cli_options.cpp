#include "cli_options.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace piezoctl {

namespace {

bool known(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

// "--name", "--name=value" or "-name" (a dash and a letter): an option; anything else
// (also "-", "-5") a word.
bool looksLikeOption(const QString& a) {
    return a.startsWith(QLatin1String("--"))
               ? a.size() > 2
               : a.size() > 1 && a[0] == QLatin1Char('-') && a[1].isLetter();
}

}  // namespace

QString CommandOptions::text(const std::string& name, const QString& fallback) const {
    const auto it = values.find(name);
    return it == values.end() ? fallback : QString::fromStdString(it->second);
}

bool parseOptions(const QStringList& args, const OptionSpec& spec, CommandOptions* out,
                  std::string* error) {
    bool optionsEnded = false;
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (optionsEnded || !looksLikeOption(a)) {
            if (a == QLatin1String("--") && !optionsEnded) {
                optionsEnded = true;
                continue;
            }
            if (!spec.positional) {
                *error = "unexpected argument '" + a.toStdString() + "' (options are --name value)";
                return false;
            }
            out->positional << a;
            continue;
        }
        const QString body = a.mid(a.startsWith(QLatin1String("--")) ? 2 : 1);
        const int eq = body.indexOf(QLatin1Char('='));
        const std::string name = (eq < 0 ? body : body.left(eq)).toStdString();
        const std::string shown = "--" + name;
        if (known(spec.flags, name)) {
            if (eq >= 0) {
                *error = "option '" + shown + "' takes no value";
                return false;
            }
            if (!out->flags.insert(name).second) {
                *error = "option '" + shown + "' given twice";
                return false;
            }
            continue;
        }
        if (!known(spec.valued, name)) {
            *error = "unknown option '" + shown + "'";
            return false;
        }
        std::string value;
        if (eq >= 0) {
            value = body.mid(eq + 1).toStdString();
        } else {
            if (i + 1 >= args.size()) {
                *error = "option '" + shown + "' needs a value";
                return false;
            }
            value = args[++i].toStdString();
        }
        if (!out->values.emplace(name, value).second) {
            *error = "option '" + shown + "' given twice";
            return false;
        }
    }
    return true;
}

int runCommandWith(const CommandInfo& info, const QStringList& args, CommandIo& io) {
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        io.out << info.usage();
        return 0;
    }
    CommandOptions options;
    std::string error;
    if (!parseOptions(args, info.options(), &options, &error))
        return badInput(io, error);
    return info.run(options, io);
}

std::optional<double> finiteNumber(const QString& text) {
    const std::string t = text.toStdString();
    const char* begin = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
    const char* end = t.data() + t.size();
    double v = 0;
    const auto res = std::from_chars(begin, end, v);
    if (t.empty() || res.ec != std::errc() || res.ptr != end || !std::isfinite(v))
        return std::nullopt;
    return v;
}

std::optional<qint64> wholeNumber(const QString& text) {
    bool ok = false;
    const qint64 v = text.toLongLong(&ok);
    return ok ? std::optional<qint64>(v) : std::nullopt;
}

bool numberOption(const std::map<std::string, std::string>& values, const std::string& name,
                  double fallback, double* out, std::string* error, const char* unit) {
    const auto it = values.find(name);
    if (it == values.end()) {
        *out = fallback;
        return true;
    }
    const auto v = finiteNumber(QString::fromStdString(it->second));
    if (!v) {
        *error = "--" + name + " '" + it->second + "' is not a number";
        if (unit)
            *error += std::string(" in ") + unit;
        return false;
    }
    *out = *v;
    return true;
}

int badInput(CommandIo& io, const std::string& why) {
    return io.fail(QString::fromStdString(why), 2);
}

}  // namespace piezoctl

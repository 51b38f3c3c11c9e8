// piezoctl config: the settings the controller keeps (*SAV / *RCL registers 0-9, *LRN?),
// through device::Controller.
#include "cli_device.h"
#include "cli_options.h"
#include "device/controller.h"

#include <cmath>

namespace {

constexpr const char* kUsage =
    "usage: piezoctl config save|recall|show --device ADDR [--register R]\n"
    "  save    *SAV R: every channel's gains, weights, reference path, PI model and its state,\n"
    "          slew, velocity and acceleration, on-target settings, limits and the coarse\n"
    "          axes' frequency and amplitude into register R\n"
    "          (default 0, recalled when the controller starts)\n"
    "  recall  *RCL R: those settings back\n"
    "  show    the registers that hold settings, and the running settings (*LRN?) one\n"
    "          command a line; with --register R the program that register holds\n";
const piezoctl::OptionSpec kOptions{{"device", "register"}, {}, true};

int runConfig(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    if (options.positional.isEmpty())
        return io.fail(QStringLiteral("save, recall or show? (piezoctl config --help)"), 2);
    const QString action = options.positional.first();
    if (action != QLatin1String("save") && action != QLatin1String("recall") &&
        action != QLatin1String("show"))
        return io.fail(QStringLiteral("unknown action '%1' (save, recall or show)").arg(action), 2);
    if (options.positional.size() > 1)
        return io.fail(QStringLiteral("unexpected argument '%1' (see piezoctl config --help)")
                           .arg(options.positional[1]),
                       2);
    std::map<std::string, std::string>& values = options.values;
    std::string error;
    double reg = 0;
    if (!piezoctl::numberOption(values, "register", 0, &reg, &error))
        return io.fail(QString::fromStdString(error), 2);
    if (reg != std::floor(reg) || reg < 0 || reg > 9)
        return io.fail(QStringLiteral("--register %1 outside 0..9").arg(reg), 2);
    const int r = static_cast<int>(reg);
    auto client = piezoctl::connectDevice(options.device(), io);
    if (!client)
        return piezoctl::connectFailure(options.device());
    piezo::device::Controller controller(*client);
    if (action != QLatin1String("show")) {
        const piezoctl::ControlLease lease(controller);
        if (!lease.reply().ok)
            return io.fail(lease.reply().error, 1);
        const auto done = piezoctl::awaitReply([&](auto d) {
            if (action == QLatin1String("save"))
                controller.saveSettings(r, d);
            else
                controller.recallSettings(r, d);
        });
        if (!done.ok)
            return io.fail(done.error, 1);
        io.out << (action == QLatin1String("save") ? "saved the settings to register "
                                                   : "recalled register ")
               << r << "\n";
        return 0;
    }
    QString why;
    const auto saved =
        piezoctl::awaitValue<std::vector<int>>([&](auto d) { controller.savedRegisters(d); }, &why);
    if (!saved)
        return io.fail(why, 1);
    QStringList names;
    for (int s : *saved)
        names << QString::number(s);
    io.out << "registers holding settings: " << (names.isEmpty() ? "none" : names.join(", "))
           << "\n";
    const bool one = values.count("register") > 0;
    const auto program = piezoctl::awaitValue<QString>(
        [&](auto d) {
            if (one)
                controller.registerProgram(r, d);
            else
                controller.learn(d);
        },
        &why);
    if (!program)
        return io.fail(why, 1);
    io.out << (one ? QStringLiteral("register %1:").arg(r) : QStringLiteral("running settings:"))
           << "\n";
    for (const QString& line : program->split(QStringLiteral(";:")))
        io.out << "  " << line << "\n";
    return 0;
}

const piezoctl::CommandRegistrar registrar{"config", "save, recall or show controller settings",
                                           kUsage, kOptions, runConfig};

}  // namespace

#include "device/controller.h"

#include "ident/transfer_function.h"
#include "protocol/coarse_contract.h"
#include "protocol/contract.h"
#include "protocol/scpi_parser.h"

#include <QRegularExpression>
#include <QTimer>

#include <cmath>

namespace piezo::device {

namespace {

QString num(double v) {
    return QString::number(v, 'g', 10);
}

std::optional<double> toDouble(const QString& s) {
    bool ok = false;
    const double v = s.toDouble(&ok);
    return ok && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::optional<int> toInt(const QString& s) {
    bool ok = false;
    const int v = s.toInt(&ok);
    return ok ? std::optional<int>(v) : std::nullopt;
}

// The fields as numbers: `count` of them, each a finite number.
std::optional<std::vector<double>> numbers(const QStringList& fields, int count) {
    if (fields.size() != count)
        return std::nullopt;
    std::vector<double> v;
    for (const QString& s : fields) {
        const auto x = toDouble(s);
        if (!x)
            return std::nullopt;
        v.push_back(*x);
    }
    return v;
}

// `count` numbers separated by ',' or ';'.
std::optional<std::vector<double>> numbers(const QString& text, int count) {
    return numbers(text.split(QRegularExpression(QStringLiteral("[,;]"))), count);
}

// The SERV:REF:FILT parameters (and its query's answer): "FR","FU"[,T1,A1,...], every
// digit a double needs, so the device runs exactly the filter that was designed.
QString referenceFilterParams(const control::ReferenceFilter& f) {
    if (f.empty())
        return QStringLiteral("\"\",\"\"");
    QString s = QStringLiteral("\"%1\",\"%2\"")
                    .arg(QString::fromStdString(control::referenceFilterText(f.setpoint)),
                         QString::fromStdString(control::referenceFilterText(f.feedforward)));
    for (const control::ShaperImpulse& i : f.impulses)
        s += QStringLiteral(",%1,%2").arg(
            QString::fromStdString(ident::formatNumber(i.time, 17)),
            QString::fromStdString(ident::formatNumber(i.amplitude, 17)));
    return s;
}

// The answer of SERV:REF:FILT?, read with the device's own SCPI parameter rules.
std::optional<control::ReferenceFilter> parseReferenceFilter(const QString& text) {
    const auto units = protocol::parseScpiLine("X " + text.toStdString());
    if (units.size() != 1 || units[0].error)
        return std::nullopt;
    const std::vector<std::string>& p = units[0].command.params;
    if (p.size() < 2 || p.size() % 2 != 0)
        return std::nullopt;
    const auto fr = protocol::parseScpiString(p[0]);
    const auto fu = protocol::parseScpiString(p[1]);
    if (!fr || !fu)
        return std::nullopt;
    control::ReferenceFilter f;
    if (fr->empty() && fu->empty())
        return p.size() == 2 ? std::optional<control::ReferenceFilter>(f) : std::nullopt;
    const auto sp = control::parseReferenceFilterPart(*fr, nullptr);
    const auto ff = control::parseReferenceFilterPart(*fu, nullptr);
    if (!sp || !ff)
        return std::nullopt;
    f.setpoint = *sp;
    f.feedforward = *ff;
    for (std::size_t i = 2; i + 1 < p.size(); i += 2) {
        const auto t = protocol::parseScpiNumber(p[i]);
        const auto a = protocol::parseScpiNumber(p[i + 1]);
        if (!t || !a)
            return std::nullopt;
        f.impulses.push_back({*t, *a});
    }
    return f;
}

}  // namespace

void Controller::refuse(const Done& done, const QString& why) {
    Q_EMIT client_.message(why);
    if (!done)
        return;
    Reply r;
    r.error = why;
    r.refused = true;
    QTimer::singleShot(0, &client_, [done, r] { done(r); });
}

template <typename T>
void Controller::refuseValue(const Value<T>& done, const QString& why) {
    Q_EMIT client_.message(why);
    if (!done)
        return;
    QTimer::singleShot(0, &client_, [done, why] { done(std::nullopt, why); });
}

template <typename T>
void Controller::queryValue(const QString& command, Value<T> done,
                            std::function<std::optional<T>(const QString&)> parse) {
    client_.query(command, [command, done = std::move(done),
                            parse = std::move(parse)](const Reply& r) {
        if (!done)
            return;
        if (!r.ok)
            return done(std::nullopt, r.error);
        const auto v = parse(r.text);
        done(v, v ? QString() : QStringLiteral("%1: unexpected answer '%2'").arg(command, r.text));
    });
}

template <typename T>
void Controller::queryFields(const QString& command, int fields, Value<T> done,
                             std::function<std::optional<T>(const QStringList&)> parse) {
    queryValue<T>(command, std::move(done),
                  [fields, parse = std::move(parse)](const QString& text) -> std::optional<T> {
                      const QStringList f = text.split(QLatin1Char(';'));
                      if (f.size() != fields)
                          return std::nullopt;
                      return parse(f);
                  });
}

void Controller::writeAndCheck(const QString& command, Done done, Check check) {
    // The client outlives its commands' callbacks; this Controller (an experiment's) may not.
    DeviceClient* client = &client_;
    client_.write(command,
                  [client, done = std::move(done), check = std::move(check)](const Reply& w) {
                      if (!w.ok) {
                          if (done)
                              done(w);
                          return;
                      }
                      check(*client, w, done);
                  });
}

void Controller::setVoltage(int ch, double volts, Done done) {
    if (!(volts >= protocol::kVoltMin && volts <= protocol::kVoltMax))
        return refuse(done, QObject::tr("channel %1: %2 V is outside 0..150 V").arg(ch).arg(volts));
    client_.write(QStringLiteral("SOUR%1:VOLT %2").arg(ch).arg(volts, 0, 'f', 6), std::move(done));
}

void Controller::setDacCode(int ch, int code, Done done) {
    if (code < 0 || code > protocol::kDacMax)
        return refuse(done,
                      QObject::tr("channel %1: DAC code %2 is outside 0..65535").arg(ch).arg(code));
    client_.write(QStringLiteral("SOUR%1:DAC %2").arg(ch).arg(code), std::move(done));
}

void Controller::setSlew(int ch, double vps, Done done) {
    if (!(vps > 0 && vps <= 1e6))
        return refuse(done,
                      QObject::tr("channel %1: slew %2 V/s is outside (0, 1e6]").arg(ch).arg(vps));
    client_.write(QStringLiteral("SOUR%1:SLEW %2").arg(ch).arg(num(vps)), std::move(done));
}

void Controller::requestedVoltage(int ch, Value<double> done) {
    queryValue<double>(QStringLiteral("SOUR%1:VOLT?").arg(ch), std::move(done), toDouble);
}

void Controller::outputVoltage(int ch, Value<double> done) {
    queryValue<double>(QStringLiteral("MEAS%1:VOLT?").arg(ch), std::move(done), toDouble);
}

void Controller::position(int ch, Value<double> done) {
    queryValue<double>(QStringLiteral("MEAS%1:POS?").arg(ch), std::move(done), toDouble);
}

void Controller::counts(int ch, Value<int> done) {
    queryValue<int>(QStringLiteral("MEAS%1:COUN?").arg(ch), std::move(done), toInt);
}

void Controller::calibration(int ch, Value<Calibration> done) {
    queryValue<Calibration>(QStringLiteral("CAL%1:OFFS?;SCAL?").arg(ch), std::move(done),
                            [](const QString& text) -> std::optional<Calibration> {
                                const auto v = numbers(text.split(QLatin1Char(';')), 2);
                                if (!v || (*v)[1] <= 0)
                                    return std::nullopt;
                                return Calibration{(*v)[0], (*v)[1]};
                            });
}

void Controller::servoRate(Value<double> done) {
    queryValue<double>(QStringLiteral("SYST:RATE?"), std::move(done),
                       [](const QString& text) -> std::optional<double> {
                           const auto v = toDouble(text);
                           return v && *v > 0 ? v : std::nullopt;
                       });
}

void Controller::deviceTick(Value<quint64> done) {
    queryValue<quint64>(QStringLiteral("SYST:TICK?"), std::move(done),
                        [](const QString& text) -> std::optional<quint64> {
                            bool ok = false;
                            const quint64 v = text.toULongLong(&ok);
                            return ok ? std::optional<quint64>(v) : std::nullopt;
                        });
}

void Controller::channelSnapshot(int ch, Value<ChannelSnapshot> done) {
    queryValue<ChannelSnapshot>(
        QStringLiteral("MEAS%1:COUN?;:CAL%1:OFFS?;SCAL?;:SOUR%1:SLEW?;:MEAS%1:DAC?").arg(ch),
        std::move(done), [](const QString& text) -> std::optional<ChannelSnapshot> {
            const auto f = numbers(text.split(QLatin1Char(';')), 5);
            if (!f)
                return std::nullopt;
            const std::vector<double>& v = *f;
            if (!(v[2] > 0) || !(v[3] > 0))
                return std::nullopt;
            return ChannelSnapshot{v[0], {v[1], v[2]}, v[3], v[4]};
        });
}

void Controller::overview(int count, Value<std::vector<ChannelStatus>> done) {
    if (count < 1 || count > protocol::kChannelCount)
        return refuseValue(
            done,
            QObject::tr("overview of %1 channels: 1..%2").arg(count).arg(protocol::kChannelCount));
    QStringList parts;
    for (int ch = 1; ch <= count; ++ch)
        parts << QStringLiteral("MEAS%1:POS?;VOLT?;:SERV%1:STAT?;POS?;MOV?;ONT?;:SEQ%1:STAT?")
                     .arg(ch);
    constexpr int kFields = 7;
    queryFields<std::vector<ChannelStatus>>(
        parts.join(QStringLiteral(";:")), kFields * count, std::move(done),
        [count](const QStringList& f) -> std::optional<std::vector<ChannelStatus>> {
            std::vector<ChannelStatus> out(static_cast<std::size_t>(count));
            for (int i = 0; i < count; ++i) {
                const QString* g = &f[kFields * i];
                const auto pos = toDouble(g[0]);
                const auto volts = toDouble(g[1]);
                const auto setpoint = toDouble(g[3]);
                if (!pos || !volts || !setpoint)
                    return std::nullopt;
                auto& c = out[static_cast<std::size_t>(i)];
                c.positionNm = *pos;
                c.volts = *volts;
                c.closedLoop = g[2] == QLatin1String("1") || g[2] == QLatin1String("ON");
                c.setpointNm = *setpoint;
                c.moving = g[4] == QLatin1String("1");
                c.onTarget = g[5] == QLatin1String("1");
                c.sequenceRunning = g[6] == QLatin1String("RUNNING");
            }
            return out;
        });
}

void Controller::makeSafe(int ch, Done done) {
    client_.write(QStringLiteral("SEQ%1:ABOR;:SERV%1:STAT OFF;:SOUR%1:VOLT 0").arg(ch),
                  std::move(done));
}

void Controller::setPidGains(int ch, const control::PidGains& g, Done done) {
    const std::string why = control::validatePidGains(g);
    if (!why.empty())
        return refuse(done, QObject::tr("channel %1: %2").arg(ch).arg(QString::fromStdString(why)));
    if (!(g.b >= 0 && g.b <= 1 && g.c >= 0 && g.c <= 1))
        return refuse(done, QObject::tr("channel %1: setpoint weights b and c must lie in 0..1, "
                                        "not %2 and %3")
                                .arg(ch)
                                .arg(g.b)
                                .arg(g.c));
    client_.write(QStringLiteral("SERV%1:PID %2,%3,%4,%5;:SERV%1:PID:WEIG %6,%7")
                      .arg(ch)
                      .arg(num(g.kp), num(g.ki), num(g.kd), num(g.n), num(g.b), num(g.c)),
                  std::move(done));
}

void Controller::pidGains(int ch, Value<control::PidGains> done) {
    queryValue<control::PidGains>(QStringLiteral("SERV%1:PID?;:SERV%1:PID:WEIG?").arg(ch),
                                  std::move(done),
                                  [](const QString& text) -> std::optional<control::PidGains> {
                                      const auto f = numbers(text, 6);
                                      if (!f)
                                          return std::nullopt;
                                      const std::vector<double>& v = *f;
                                      control::PidGains g;
                                      g.kp = v[0];
                                      g.ki = v[1];
                                      g.kd = v[2];
                                      g.n = v[3];
                                      g.b = v[4];
                                      g.c = v[5];
                                      return g;
                                  });
}

void Controller::setReferenceFilter(int ch, const control::ReferenceFilter& f, Done done) {
    if (const std::string why = control::validateReferenceFilter(f); !why.empty())
        return refuse(done, QObject::tr("channel %1: reference path refused: %2")
                                .arg(ch)
                                .arg(QString::fromStdString(why)));
    const QString command =
        QStringLiteral("SERV%1:REF:FILT %2").arg(ch).arg(referenceFilterParams(f));
    // One line: the 256 impulses validateReferenceFilter allows take ~13 kB of the
    // controller's 256 KiB (protocol::LineAssembler).
    writeAndCheck(
        command, std::move(done), [ch, f](DeviceClient& client, const Reply& w, Done done) {
            // The device's verdict was "no error"; the read-back says it runs this filter.
            Controller(client).referenceFilter(
                ch, [ch, f, w, done](std::optional<control::ReferenceFilter> back,
                                     const QString& error) {
                    if (!done)
                        return;
                    Reply r = w;
                    if (!back) {
                        r.ok = false;
                        r.error =
                            QObject::tr("channel %1: the reference path could not be read back: %2")
                                .arg(ch)
                                .arg(error);
                    } else if (!control::sameReferenceFilter(*back, f)) {
                        r.ok = false;
                        r.error = QObject::tr(
                                      "channel %1: the device reads back another reference path "
                                      "than was sent")
                                      .arg(ch);
                    }
                    done(r);
                });
        });
}

void Controller::referenceFilter(int ch, Value<control::ReferenceFilter> done) {
    queryValue<control::ReferenceFilter>(QStringLiteral("SERV%1:REF:FILT?").arg(ch),
                                         std::move(done), parseReferenceFilter);
}

void Controller::setReferenceState(int ch, bool on, Done done) {
    client_.write(QStringLiteral("SERV%1:REF:STAT %2")
                      .arg(ch)
                      .arg(on ? QStringLiteral("ON") : QStringLiteral("OFF")),
                  std::move(done));
}

void Controller::referenceState(int ch, Value<bool> done) {
    queryValue<bool>(QStringLiteral("SERV%1:REF:STAT?").arg(ch), std::move(done),
                     [](const QString& text) -> std::optional<bool> {
                         if (text == QLatin1String("1"))
                             return true;
                         if (text == QLatin1String("0"))
                             return false;
                         return std::nullopt;
                     });
}

void Controller::setServo(int ch, bool closed, Done done) {
    client_.write(QStringLiteral("SERV%1:STAT %2")
                      .arg(ch)
                      .arg(closed ? QStringLiteral("ON") : QStringLiteral("OFF")),
                  std::move(done));
}

void Controller::setSetpointNm(int ch, double nm, Done done) {
    if (!std::isfinite(nm))
        return refuse(done, QObject::tr("channel %1: setpoint is not a number").arg(ch));
    client_.write(QStringLiteral("SERV%1:POS %2").arg(ch).arg(num(nm)), std::move(done));
}

namespace {
// 17 significant digits: the device parses back the very double, and formats it the same.
QString exact(double v) {
    return QString::fromStdString(ident::formatNumber(v, 17));
}

constexpr double kPositionBoundNm = 1e6;  // the device's +-1 mm
constexpr int kRegisters = 10;
constexpr int kManipulators = protocol::kChannelCount / 3;
}  // namespace

void Controller::moveTo(int ch, double nm, Done done) {
    if (!(std::abs(nm) <= kPositionBoundNm))
        return refuse(done, QObject::tr("channel %1: target %2 nm is not a position within "
                                        "+-1 mm")
                                .arg(ch)
                                .arg(nm));
    client_.write(QStringLiteral("SERV%1:POS %2").arg(ch).arg(exact(nm)), std::move(done));
}

void Controller::stopMove(int ch, Done done) {
    client_.write(QStringLiteral("SERV%1:STOP").arg(ch), std::move(done));
}

void Controller::moveState(int ch, Value<MoveState> done) {
    queryFields<MoveState>(
        QStringLiteral("SERV%1:TARG?;POS?;:MEAS%1:POS?;:SERV%1:MOV?;ONT?").arg(ch), 5,
        std::move(done), [](const QStringList& f) -> std::optional<MoveState> {
            const auto target = toDouble(f[0]), setpoint = toDouble(f[1]),
                       position = toDouble(f[2]);
            if (!target || !setpoint || !position)
                return std::nullopt;
            return MoveState{*target, *setpoint, *position, f[3] == QLatin1String("1"),
                             f[4] == QLatin1String("1")};
        });
}

void Controller::setPositioning(int ch, const PositioningSettings& s, Done done) {
    if (!(s.velocityNmPerS >= 0 && s.velocityNmPerS <= 1e7))
        return refuse(done, QObject::tr("channel %1: velocity %2 nm/s outside 0..1e7 nm/s")
                                .arg(ch)
                                .arg(s.velocityNmPerS));
    if (!(s.accelerationNmPerS2 >= 0 && s.accelerationNmPerS2 <= 1e9))
        return refuse(done, QObject::tr("channel %1: acceleration %2 nm/s² outside 0..1e9")
                                .arg(ch)
                                .arg(s.accelerationNmPerS2));
    if (!(s.onTargetWindowNm > 0 && s.onTargetWindowNm <= 1e5) ||
        !(s.onTargetTimeS >= 0 && s.onTargetTimeS <= 3600))
        return refuse(done, QObject::tr("channel %1: on-target window must be 0..1e5 nm and its "
                                        "time 0..3600 s")
                                .arg(ch));
    if (!(s.limitMinNm >= -kPositionBoundNm && s.limitMaxNm <= kPositionBoundNm &&
          s.limitMinNm < s.limitMaxNm))
        return refuse(done, QObject::tr("channel %1: limits %2..%3 nm: need min < max within "
                                        "+-1 mm")
                                .arg(ch)
                                .arg(s.limitMinNm)
                                .arg(s.limitMaxNm));
    client_.write(
        QStringLiteral("SERV%1:VEL %2;ACC %3;ONT:WIND %4;:SERV%1:ONT:TIME %5;:SERV%1:LIM %6,%7")
            .arg(ch)
            .arg(exact(s.velocityNmPerS), exact(s.accelerationNmPerS2), exact(s.onTargetWindowNm),
                 exact(s.onTargetTimeS), exact(s.limitMinNm), exact(s.limitMaxNm)),
        std::move(done));
}

void Controller::positioning(int ch, Value<PositioningSettings> done) {
    queryValue<PositioningSettings>(
        QStringLiteral("SERV%1:VEL?;ACC?;ONT:WIND?;:SERV%1:ONT:TIME?;:SERV%1:LIM?").arg(ch),
        std::move(done), [](const QString& text) -> std::optional<PositioningSettings> {
            const auto v = numbers(text, 6);
            if (!v)
                return std::nullopt;
            return PositioningSettings{(*v)[0], (*v)[1], (*v)[2], (*v)[3], (*v)[4], (*v)[5]};
        });
}

void Controller::channelSettings(int ch, Value<ChannelSettings> done) {
    queryFields<ChannelSettings>(
        QStringLiteral(
            "SERV%1:PID?;PID:WEIG?;:SERV%1:REF:STAT?;:HYST%1:MOD?;STAT?;:SERV%1:VEL?;ACC?;"
            "ONT:WIND?;:SERV%1:ONT:TIME?;:SERV%1:LIM?;:SERV%1:HYST:MODE?")
            .arg(ch),
        11, std::move(done), [](const QStringList& f) -> std::optional<ChannelSettings> {
            const auto pid = numbers(f[0], 4), weights = numbers(f[1], 2), vel = numbers(f[5], 1),
                       acc = numbers(f[6], 1), win = numbers(f[7], 1), time = numbers(f[8], 1),
                       lim = numbers(f[9], 2);
            const auto operators = toInt(f[3].section(QLatin1Char(','), 0, 0));
            if (!pid || !weights || !vel || !acc || !win || !time || !lim || !operators)
                return std::nullopt;
            ChannelSettings s;
            s.gains.kp = (*pid)[0];
            s.gains.ki = (*pid)[1];
            s.gains.kd = (*pid)[2];
            s.gains.n = (*pid)[3];
            s.gains.b = (*weights)[0];
            s.gains.c = (*weights)[1];
            s.referenceOn = f[2] == QLatin1String("1");
            s.hysteresisOperators = *operators;
            s.hysteresisOn = f[4] == QLatin1String("1");
            s.hysteresisMode = f[10] == QLatin1String("CASCADE")
                                   ? control::HysteresisMode::Cascade
                                   : control::HysteresisMode::Feedforward;
            s.positioning = {(*vel)[0], (*acc)[0], (*win)[0], (*time)[0], (*lim)[0], (*lim)[1]};
            return s;
        });
}

void Controller::setLimits(int ch, double minNm, double maxNm, Done done) {
    if (!(minNm >= -kPositionBoundNm && maxNm <= kPositionBoundNm && minNm < maxNm))
        return refuse(done, QObject::tr("channel %1: limits %2..%3 nm: need min < max within "
                                        "+-1 mm")
                                .arg(ch)
                                .arg(minNm)
                                .arg(maxNm));
    client_.write(QStringLiteral("SERV%1:LIM %2,%3").arg(ch).arg(exact(minNm), exact(maxNm)),
                  std::move(done));
}

void Controller::moveManipulator(int m, const std::array<double, 3>& nm, Done done) {
    if (m < 1 || m > kManipulators)
        return refuse(done, QObject::tr("manipulator %1: 1..%2").arg(m).arg(kManipulators));
    for (double v : nm)
        if (!(std::abs(v) <= kPositionBoundNm))
            return refuse(done, QObject::tr("manipulator %1: target %2 nm is not a position "
                                            "within +-1 mm")
                                    .arg(m)
                                    .arg(v));
    client_.write(
        QStringLiteral("MAN%1:MOVE %2,%3,%4").arg(m).arg(exact(nm[0]), exact(nm[1]), exact(nm[2])),
        std::move(done));
}

void Controller::stopManipulator(int m, Done done) {
    if (m < 1 || m > kManipulators)
        return refuse(done, QObject::tr("manipulator %1: 1..%2").arg(m).arg(kManipulators));
    client_.write(QStringLiteral("MAN%1:STOP").arg(m), std::move(done));
}

void Controller::manipulatorPosition(int m, Value<std::array<double, 3>> done) {
    if (m < 1 || m > kManipulators)
        return refuseValue(done, QObject::tr("manipulator %1: 1..%2").arg(m).arg(kManipulators));
    queryValue<std::array<double, 3>>(
        QStringLiteral("MAN%1:POS?").arg(m), std::move(done),
        [](const QString& text) -> std::optional<std::array<double, 3>> {
            const auto v = numbers(text, 3);
            if (!v)
                return std::nullopt;
            return std::array<double, 3>{(*v)[0], (*v)[1], (*v)[2]};
        });
}

void Controller::manipulatorOnTarget(int m, Value<bool> done) {
    if (m < 1 || m > kManipulators)
        return refuseValue(done, QObject::tr("manipulator %1: 1..%2").arg(m).arg(kManipulators));
    queryValue<bool>(QStringLiteral("MAN%1:ONT?").arg(m), std::move(done),
                     [](const QString& text) -> std::optional<bool> {
                         if (text == QLatin1String("1") || text == QLatin1String("0"))
                             return text == QLatin1String("1");
                         return std::nullopt;
                     });
}

void Controller::saveSettings(int reg, Done done) {
    if (reg < 0 || reg >= kRegisters)
        return refuse(done, QObject::tr("register %1: 0..%2").arg(reg).arg(kRegisters - 1));
    // Writing the state file may take a disk's while: a longer timeout than a setting's.
    client_.write(QStringLiteral("*SAV %1").arg(reg), std::move(done), 5000);
}

void Controller::recallSettings(int reg, Done done) {
    if (reg < 0 || reg >= kRegisters)
        return refuse(done, QObject::tr("register %1: 0..%2").arg(reg).arg(kRegisters - 1));
    client_.write(QStringLiteral("*RCL %1").arg(reg), std::move(done));
}

void Controller::savedRegisters(Value<std::vector<int>> done) {
    queryValue<std::vector<int>>(QStringLiteral("SYST:REG:CAT?"), std::move(done),
                                 [](const QString& text) -> std::optional<std::vector<int>> {
                                     std::vector<int> out;
                                     if (text == QLatin1String("NONE"))
                                         return out;
                                     for (const QString& s : text.split(QLatin1Char(','))) {
                                         const auto r = toInt(s);
                                         if (!r || *r < 0 || *r >= kRegisters)
                                             return std::nullopt;
                                         out.push_back(*r);
                                     }
                                     return out;
                                 });
}

void Controller::learn(Value<QString> done) {
    queryValue<QString>(QStringLiteral("*LRN?"), std::move(done),
                        [](const QString& text) -> std::optional<QString> { return text; });
}

void Controller::registerProgram(int reg, Value<QString> done) {
    if (reg < 0 || reg >= kRegisters)
        return refuseValue(done, QObject::tr("register %1: 0..%2").arg(reg).arg(kRegisters - 1));
    // Checked: an empty register answers an empty field, and the controller's reason
    // ("register 7 is empty") is in the error queue.
    const QString command = QStringLiteral("SYST:REG? %1").arg(reg);
    client_.queryChecked(command, [command, done = std::move(done)](const Reply& r) {
        if (!done)
            return;
        if (!r.ok)
            return done(std::nullopt, r.error);
        if (r.text.isEmpty())
            return done(std::nullopt, QStringLiteral("%1: unexpected answer ''").arg(command));
        done(r.text, QString());
    });
}

void Controller::setHysteresisModel(int ch, const control::PrandtlIshlinskii& m, Done done) {
    QString values = QString::number(m.operators());
    if (m.operators() > 0) {
        const std::string why = control::validateHysteresisModel(m.thresholds(), m.weights(),
                                                                 m.offset(), protocol::kDacMax);
        if (!why.empty())
            return refuse(done, QObject::tr("channel %1: hysteresis model: %2")
                                    .arg(ch)
                                    .arg(QString::fromStdString(why)));
        values += QLatin1Char(',') + exact(m.offset());
        for (int i = 0; i < m.operators(); ++i)
            values += QLatin1Char(',') + exact(m.thresholds()[static_cast<std::size_t>(i)]) +
                      QLatin1Char(',') + exact(m.weights()[static_cast<std::size_t>(i)]);
    }
    const QString set = QStringLiteral("HYST%1:MOD %2").arg(ch).arg(values);
    writeAndCheck(
        set, std::move(done), [ch, values](DeviceClient& client, const Reply& w, Done done) {
            client.query(QStringLiteral("HYST%1:MOD?").arg(ch), [ch, values, w, done](Reply r) {
                if (r.ok && r.text.trimmed() != values) {
                    r.ok = false;
                    r.error = QObject::tr(
                                  "channel %1: the device holds a different hysteresis model "
                                  "than was sent (read back '%2')")
                                  .arg(ch)
                                  .arg(r.text.left(80));
                }
                if (done)
                    done(r.ok ? w : r);
            });
        });
}

void Controller::setHysteresisState(int ch, bool on, Done done) {
    client_.write(QStringLiteral("HYST%1:STAT %2")
                      .arg(ch)
                      .arg(on ? QStringLiteral("ON") : QStringLiteral("OFF")),
                  std::move(done));
}

void Controller::setHysteresisMode(int ch, control::HysteresisMode mode, Done done) {
    client_.write(
        QStringLiteral("SERV%1:HYST:MODE %2")
            .arg(ch)
            .arg(mode == control::HysteresisMode::Cascade ? QStringLiteral("CASCADE")
                                                          : QStringLiteral("FEEDFORWARD")),
        std::move(done));
}

void Controller::setPositionNm(int ch, double nm, Done done) {
    if (!std::isfinite(nm))
        return refuse(done, QObject::tr("channel %1: position is not a number").arg(ch));
    client_.write(QStringLiteral("SOUR%1:POS %2").arg(ch).arg(num(nm)), std::move(done));
}

QString Controller::stepCommand(int ch, double u0, double u1, double delayS, double holdS) {
    return QStringLiteral("SEQ%1:STEP %2,%3,%4,%5")
        .arg(ch)
        .arg(num(u0), num(u1), num(delayS), num(holdS));
}

QString Controller::staircaseCommand(int ch, double start, double stop, double inc, double dwellS,
                                     Direction d) {
    const char* dir = d == Direction::Up ? "UP" : d == Direction::Down ? "DOWN" : "UPDOWN";
    return QStringLiteral("SEQ%1:STAIR %2,%3,%4,%5,%6")
        .arg(ch)
        .arg(num(start), num(stop), num(inc), num(dwellS), QLatin1String(dir));
}

QString Controller::waveCommand(int ch, Wave shape, double offset, double amplitude, double periodS,
                                int cycles) {
    return QStringLiteral("SEQ%1:%2 %3,%4,%5,%6")
        .arg(ch)
        .arg(shape == Wave::Sine ? QStringLiteral("SINE") : QStringLiteral("TRI"))
        .arg(num(offset), num(amplitude), num(periodS))
        .arg(cycles);
}

void Controller::startStep(int ch, double u0, double u1, double delayS, double holdS, Done done) {
    client_.write(stepCommand(ch, u0, u1, delayS, holdS), std::move(done));
}

void Controller::startStaircase(int ch, double start, double stop, double inc, double dwellS,
                                Direction d, Done done) {
    if (!(inc > 0))
        return refuse(done, QObject::tr("channel %1: the increment must be > 0").arg(ch));
    client_.write(staircaseCommand(ch, start, stop, inc, dwellS, d), std::move(done));
}

void Controller::startWave(int ch, Wave shape, double offset, double amplitude, double periodS,
                           int cycles, Done done) {
    if (cycles < 1)
        return refuse(done, QObject::tr("channel %1: at least one cycle").arg(ch));
    client_.write(waveCommand(ch, shape, offset, amplitude, periodS, cycles), std::move(done));
}

void Controller::startAt(const QString& sequence, Started started) {
    // "SEQ...;:SYST:TICK?;:SYST:ERR?": the tick is read in the line that starts the
    // sequence, and the error queue says whether the device took it.
    const QString line = sequence + QStringLiteral(";:SYST:TICK?;:SYST:ERR?");
    client_.query(line, [started = std::move(started)](const Reply& r) {
        if (!started)
            return;
        if (!r.ok)
            return started(std::nullopt, r.error.isEmpty() ? r.text : r.error);
        const qsizetype sep = r.text.indexOf(QLatin1Char(';'));
        const QString error = sep < 0 ? r.text : r.text.mid(sep + 1);
        if (sep < 0 || !error.startsWith(QLatin1String("0,")))
            return started(std::nullopt, error);
        bool ok = false;
        const quint64 tick = r.text.left(sep).toULongLong(&ok);
        if (!ok)
            return started(std::nullopt, QStringLiteral("unexpected tick '%1'").arg(r.text));
        started(tick, {});
    });
}

void Controller::startStepAt(int ch, double u0, double u1, double delayS, double holdS,
                             Started started) {
    startAt(stepCommand(ch, u0, u1, delayS, holdS), std::move(started));
}

void Controller::startStaircaseAt(int ch, double start, double stop, double inc, double dwellS,
                                  Direction d, Started started) {
    if (!(inc > 0))
        return refuseValue(started, QObject::tr("channel %1: the increment must be > 0").arg(ch));
    startAt(staircaseCommand(ch, start, stop, inc, dwellS, d), std::move(started));
}

void Controller::startWaveAt(int ch, Wave shape, double offset, double amplitude, double periodS,
                             int cycles, Started started) {
    if (cycles < 1)
        return refuseValue(started, QObject::tr("channel %1: at least one cycle").arg(ch));
    startAt(waveCommand(ch, shape, offset, amplitude, periodS, cycles), std::move(started));
}

void Controller::sequenceState(int ch, Value<SequenceState> done) {
    queryFields<SequenceState>(
        QStringLiteral("SEQ%1:STAT?;PROG?;:SYST:TICK?").arg(ch), 3, std::move(done),
        [](const QStringList& f) -> std::optional<SequenceState> {
            bool okP = false, okT = false;
            SequenceState st{f[0], f[1].toDouble(&okP), f[2].toULongLong(&okT)};
            return okP && okT ? std::optional<SequenceState>(st) : std::nullopt;
        });
}

void Controller::abortSequence(int ch, Done done) {
    client_.write(QStringLiteral("SEQ%1:ABOR").arg(ch), std::move(done));
}

void Controller::sequenceProgress(int ch, Value<double> done) {
    queryValue<double>(QStringLiteral("SEQ%1:PROG?").arg(ch), std::move(done), toDouble);
}

// --- coarse stick-slip axes -------------------------------------------------------------

namespace {
QString coarseAxisRange(int channel) {
    return QObject::tr("coarse axis %1 does not exist: the axes are 1..%2 (M1 X ... M4 Z)")
        .arg(channel)
        .arg(protocol::kChannelCount);
}
}  // namespace

bool Controller::refuseCoarseAxis(int ch, const Done& done) {
    if (ch >= 1 && ch <= protocol::kChannelCount)
        return false;
    refuse(done, coarseAxisRange(ch));
    return true;
}

template <typename T>
bool Controller::refuseCoarseAxisValue(int ch, const Value<T>& done) {
    if (ch >= 1 && ch <= protocol::kChannelCount)
        return false;
    refuseValue(done, coarseAxisRange(ch));
    return true;
}

namespace {
bool coarseStepsInRange(qint64 steps) {
    return steps >= -protocol::kCoarseMaxSteps && steps <= protocol::kCoarseMaxSteps;
}
QString coarseStepsRefusal(int ch, qint64 steps) {
    return QObject::tr(
               "coarse axis %1: %2 steps are more than one run makes (at most %3 "
               "either way)")
        .arg(ch)
        .arg(steps)
        .arg(protocol::kCoarseMaxSteps);
}
}  // namespace

void Controller::coarseStep(int ch, qint64 steps, Done done) {
    if (refuseCoarseAxis(ch, done))
        return;
    if (!coarseStepsInRange(steps))
        return refuse(done, coarseStepsRefusal(ch, steps));
    client_.write(QStringLiteral("COAR%1:STEP %2").arg(ch).arg(steps), std::move(done));
}

void Controller::coarseStepAt(int ch, qint64 steps, Value<qint64> started) {
    if (refuseCoarseAxisValue(ch, started))
        return;
    if (!coarseStepsInRange(steps))
        return refuseValue(started, coarseStepsRefusal(ch, steps));
    // A checked write that reads the count first, in the same line: the device executes a
    // line between two servo ticks, so no step falls between the two; the write's verdict
    // (SYST:ERR:ALL?) follows the count.
    const QString line = QStringLiteral("COAR%1:COUN?;:COAR%1:STEP %2").arg(ch).arg(steps);
    client_.write(line, [started = std::move(started)](const Reply& r) {
        if (!started)
            return;
        if (!r.ok)
            return started(std::nullopt, r.error);
        bool ok = false;
        const qint64 count = r.text.section(QLatin1Char(';'), 0, 0).toLongLong(&ok);
        if (!ok)
            return started(std::nullopt, QStringLiteral("unexpected count '%1'").arg(r.text));
        started(count, {});
    });
}

void Controller::coarseStop(int ch, Done done) {
    if (refuseCoarseAxis(ch, done))
        return;
    client_.write(QStringLiteral("COAR%1:STOP").arg(ch), std::move(done));
}

void Controller::coarseZero(int ch, Done done) {
    if (refuseCoarseAxis(ch, done))
        return;
    client_.write(QStringLiteral("COAR%1:ZERO").arg(ch), std::move(done));
}

void Controller::setCoarseFrequency(int ch, double hz, Done done) {
    if (refuseCoarseAxis(ch, done))
        return;
    if (!(hz >= protocol::kCoarseMinFrequencyHz) || !std::isfinite(hz))
        return refuse(done, QObject::tr("coarse axis %1: %2 Hz is not a step frequency (at "
                                        "least %3 Hz, at most half the servo rate)")
                                .arg(ch)
                                .arg(hz)
                                .arg(protocol::kCoarseMinFrequencyHz));
    client_.write(QStringLiteral("COAR%1:FREQ %2").arg(ch).arg(num(hz)), std::move(done));
}

void Controller::setCoarseAmplitude(int ch, double volts, Done done) {
    if (refuseCoarseAxis(ch, done))
        return;
    if (!(volts >= protocol::kCoarseMinAmplitudeVolts &&
          volts <= protocol::kCoarseMaxAmplitudeVolts))
        return refuse(done,
                      QObject::tr("coarse axis %1: %2 V is outside 0..150 V").arg(ch).arg(volts));
    client_.write(QStringLiteral("COAR%1:AMPL %2").arg(ch).arg(num(volts)), std::move(done));
}

void Controller::coarseState(int ch, Value<CoarseState> done) {
    if (refuseCoarseAxisValue(ch, done))
        return;
    queryValue<CoarseState>(QStringLiteral("COAR%1:STAT?").arg(ch), std::move(done),
                            [](const QString& text) -> std::optional<CoarseState> {
                                const QStringList f = text.split(QLatin1Char(','));
                                if (f.size() != 2)
                                    return std::nullopt;
                                bool ok = false;
                                const long left = f[1].toLong(&ok);
                                if (!ok)
                                    return std::nullopt;
                                if (f[0] == QLatin1String("MOVING") && left != 0)
                                    return CoarseState{true, left};
                                if (f[0] == QLatin1String("IDLE") && left == 0)
                                    return CoarseState{false, 0};
                                return std::nullopt;
                            });
}

void Controller::coarseCount(int ch, Value<qint64> done) {
    if (refuseCoarseAxisValue(ch, done))
        return;
    queryValue<qint64>(QStringLiteral("COAR%1:COUN?").arg(ch), std::move(done),
                       [](const QString& text) -> std::optional<qint64> {
                           bool ok = false;
                           const qint64 v = text.toLongLong(&ok);
                           return ok ? std::optional<qint64>(v) : std::nullopt;
                       });
}

void Controller::coarseSettings(int ch, Value<CoarseSettings> done) {
    if (refuseCoarseAxisValue(ch, done))
        return;
    queryValue<CoarseSettings>(QStringLiteral("COAR%1:FREQ?;AMPL?").arg(ch), std::move(done),
                               [](const QString& text) -> std::optional<CoarseSettings> {
                                   const auto v = numbers(text.split(QLatin1Char(';')), 2);
                                   if (!v)
                                       return std::nullopt;
                                   return CoarseSettings{(*v)[0], (*v)[1]};
                               });
}

void Controller::simulatedCoarseTruePosition(int ch, Value<double> done) {
    if (refuseCoarseAxisValue(ch, done))
        return;
    // With the error queue in the same line: a real controller answers an empty field and
    // says why (-113), and the queue is left as it was found.
    client_.query(QStringLiteral("SIM:COAR%1:TRUE?;:SYST:ERR?").arg(ch),
                  [ch, done = std::move(done)](const Reply& r) {
                      if (!done)
                          return;
                      if (!r.ok)
                          return done(std::nullopt, r.error);
                      const qsizetype sep = r.text.indexOf(QLatin1Char(';'));
                      const auto v = sep < 0 ? std::nullopt : toDouble(r.text.left(sep));
                      if (v)
                          return done(v, {});
                      done(std::nullopt,
                           QObject::tr("coarse axis %1: this controller has no simulator-only "
                                       "true position (SIM:COAR:TRUE?): %2")
                               .arg(ch)
                               .arg(sep < 0 ? r.text : r.text.mid(sep + 1)));
                  });
}

void Controller::startRecorder(int decimation, Done done) {
    if (decimation < 1)
        return refuse(done, QObject::tr("recorder decimation must be >= 1"));
    client_.write(QStringLiteral("REC:DEC %1;:REC:STAT ON").arg(decimation), std::move(done));
}

void Controller::stopRecorder(Done done) {
    client_.write(QStringLiteral("REC:STAT OFF"), std::move(done));
}

void Controller::recorderData(int ch, Done done) {
    client_.query(QStringLiteral("REC%1:DATA?").arg(ch), std::move(done));
}

void Controller::recorderData(int ch, int maxRecords, Done done) {
    if (maxRecords < 1 || maxRecords > 20000)
        return refuse(done, QObject::tr("record limit %1 outside 1..20000").arg(maxRecords));
    if (maxRecords == 20000)
        return recorderData(ch, std::move(done));
    client_.query(QStringLiteral("REC%1:DATA? %2").arg(ch).arg(maxRecords), std::move(done));
}

void Controller::setLock(bool take, Done done) {
    client_.write(
        QStringLiteral("SYST:LOCK %1").arg(take ? QStringLiteral("ON") : QStringLiteral("OFF")),
        std::move(done));
}

void Controller::setWatchdog(double seconds, Done done) {
    if (!(seconds >= 0 && seconds <= 3600))
        return refuse(done, QObject::tr("watchdog must be 0 (off) to 3600 s"));
    client_.write(QStringLiteral("SYST:WDOG %1").arg(num(seconds)), std::move(done));
}

void Controller::emergencyStop(Done done) {
    client_.write(QStringLiteral("SYST:EST"), std::move(done));
}

}  // namespace piezo::device

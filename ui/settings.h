#pragma once
// The window's settings: one class with a named key per setting over QSettings, so no
// widget writes a string key of its own (after PulseView's GlobalSettings). Tests and the
// headless modes point it at a temporary file with useFile().
#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>

#include <memory>

namespace piezo::ui {

class Settings {
public:
    static constexpr const char* kLastAddress = "device/lastAddress";
    static constexpr const char* kRecentAddresses = "device/recentAddresses";
    static constexpr const char* kLastSession = "session/last";
    static constexpr const char* kRecentSessions = "session/recent";
    static constexpr const char* kWindowGeometry = "window/geometry";
    static constexpr const char* kWindowState = "window/state";
    static constexpr const char* kLanguage = "ui/language";
    static constexpr const char* kLiveHistoryS = "live/historySeconds";
    static constexpr const char* kLiveRateHz = "live/rateHz";
    static constexpr const char* kLiveChannels = "live/channels";
    static constexpr const char* kJogStepNm = "position/jogStepNm";
    static constexpr const char* kRetractNm = "position/retractNm";

    /// The settings every window uses: the user's, or the file given to useFile().
    static Settings& instance();
    /// From now on read and write this INI file (tests, --settings FILE).
    static void useFile(const QString& path);

    QVariant value(const char* key, const QVariant& fallback = {}) const;
    void setValue(const char* key, const QVariant& value);

    QString lastAddress() const;
    void setLastAddress(const QString& address);
    QStringList recentSessions() const;
    /// Puts the session first in the recent list (at most 8) and makes it the last one.
    void addRecentSession(const QString& path);
    QString lastSession() const;
    /// The SEM image's rotation of manipulator m (degrees): arrow keys jog in the image.
    double imageRotationDeg(int manipulator) const;
    void setImageRotationDeg(int manipulator, double degrees);
    /// A coarse axis's nominal step length (nm per step; the operator's calibration).
    double coarseStepNm(int channel) const;
    void setCoarseStepNm(int channel, double nm);
    void sync();

private:
    Settings();
    std::unique_ptr<QSettings> settings_;
};

}  // namespace piezo::ui

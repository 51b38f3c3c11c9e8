#pragma once
// What the session report holds, built from the stored runs without widgets: the cover
// (session file, device identity and profile, date, software version), the list of every
// run, per channel each completed run in the order of the day (initialization, sweep,
// step test, identification, verification, closed loop) with its parameters and its
// RunFigures, and per channel the model it controls with and its PID trials. ui/report
// renders it to PDF; tests check it without a display.
#include "session/run_figures.h"
#include "store/records.h"

#include <QCoreApplication>
#include <QDateTime>

#include <utility>
#include <vector>

namespace piezo::store {
class SessionStore;
}

namespace piezo::session {

struct ReportSection {
    store::RunInfo run;
    int channel = 1;
    QString title;  ///< "Step test — channel 1 (M1 X), run 3"
    /// The run's parameters as the operator set them, key and value as text (numbers to
    /// six significant digits, lists as "[1.30135, 47.474]"), the channel left out (it is
    /// in the title).
    std::vector<std::pair<QString, QString>> parameters;
    RunFigures figures;
};

/// Per channel with a model or a PID trial: the model the channel controls with (chosen on
/// Identify or the online model) and its PID trials, as the Tune PID page lists them.
struct ChannelDesigns {
    int channel = 1;
    QString title;  ///< "Model and PID trials — channel 1 (M1 X)"
    QString model;  ///< "2p1z (step run 3, channel 1): G(s) = ..., fit 99.65 %, R² 100.00 %"
    FigureTable trials;
};

struct SessionReport {
    Q_DECLARE_TR_FUNCTIONS(piezo::session::SessionReport)
public:
    QString sessionFile;     ///< the file name
    QString deviceIdentity;  ///< the last *IDN? a run recorded, empty without one
    QString softwareVersion;
    QDateTime written;
    std::vector<store::RunInfo> runs;  ///< every run, oldest first
    std::vector<ReportSection> sections;
    std::vector<ChannelDesigns> designs;  ///< by channel

    static SessionReport build(store::SessionStore& store);
};

}  // namespace piezo::session

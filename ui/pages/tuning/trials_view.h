#pragma once
// The PID trials of a channel, newest first (applied designs and closed-loop step runs,
// with their predicted and measured settling), and "Back to this trial", which hands the
// selected trial's design to whoever edits the gains. The trials come from the session
// store and are decoded by session::trialDesign, the codec AppSession writes them with.
#include "control/pid.h"
#include "control/reference_shaper.h"

#include <QWidget>

class QStandardItemModel;
class QTableView;

namespace piezo::store {
class SessionStore;
}

namespace piezo::ui {

class TrialsView : public QWidget {
    Q_OBJECT
public:
    explicit TrialsView(QWidget* parent = nullptr);

    /// Lists the trials of `channel` in `store` (nothing without a store).
    void reload(store::SessionStore* store, int channel);
    QTableView* table() const { return table_; }

Q_SIGNALS:
    /// "Back to this trial": the selected trial's gains and reference path.
    void designChosen(const piezo::control::PidGains& gains,
                      const piezo::control::ReferenceFilter& reference);

private:
    QStandardItemModel* model_ = nullptr;
    QTableView* table_ = nullptr;
};

}  // namespace piezo::ui

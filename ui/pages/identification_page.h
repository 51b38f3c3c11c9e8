#pragma once
// The identification page (the paper's section III-B and TABLE I, after MATLAB's System
// Identification app), a wiring of parts (pages/identification/): RecordSource (a stored
// step test or identification run of the session, or a CSV file, and the range of it),
// StructureBox (the structures and the recommendation's settings), ModelTablePane (TABLE
// I, sortable, copy, export, "Use for control") and ModelPlots (the record, and each
// selected model's simulated output over the measured one (Figs. 3-4) with residuals, the
// pole-zero map, the step and the Bode plot). The page runs ident::identifyTable off the
// GUI thread with progress and Cancel, and "Use for control" makes a model the channel's
// active model of the session and hands it to the tuning page.
#include "ident/model_table.h"

#include <QWidget>

#include <atomic>
#include <memory>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableView;
class QwtPlotCurve;

namespace piezo::session {
class AppSession;
}
namespace piezo::data {
class StallMonitor;
}

namespace piezo::ui {

class ModelPlots;
class ModelTableModel;
class ModelTablePane;
class RecordSource;
class StructureBox;

class IdentificationPage : public QWidget {
    Q_OBJECT
public:
    explicit IdentificationPage(session::AppSession& session, QWidget* parent = nullptr);
    ~IdentificationPage() override;

    /// Where the record comes from (a run of the session or a CSV file).
    RecordSource* recordSource() const { return source_; }
    /// The table of models, its recommendation and "Use for control".
    ModelTablePane* modelTable() const { return table_; }
    QLabel* messageLabel() const { return message_; }
    QPushButton* identifyButton() const { return identify_; }
    QPushButton* cancelButton() const { return cancel_; }
    /// The simulated-output curve of a model of the table (null when its row is not selected).
    QwtPlotCurve* overlayCurve(int modelIndex) const;

    /// Reads a CSV (columns and sample time from the page's fields) and makes it the
    /// source; false with the reader's message in messageLabel(), nothing else changed.
    bool importCsv(const QString& path);
    /// The selected part of the record (what Identify fits).
    const ident::IdentData& selection() const;
    bool identifying() const { return running_ != nullptr; }
    /// Starts the table (what Identify does); false with the reason in messageLabel().
    bool identify();
    /// The longest event-loop stall while the last table was computed, ms.
    double lastStallMs() const { return lastStallMs_; }

Q_SIGNALS:
    /// A model became the channel's active model ("Use for control").
    void useForControl(int channel);
    void message(const QString& text);
    /// The table of the last Identify is in (or cancelled/failed: `ok` false).
    void identified(bool ok);

protected:
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    void buildUi();
    void onRecordChanged();
    void onTable(ident::ModelTable table);
    void updateOverlays();
    void updateButtons();
    void setMessage(const QString& text, bool error);
    void useForControlClicked();

    session::AppSession& session_;
    RecordSource* source_ = nullptr;
    StructureBox* structures_ = nullptr;
    ModelTablePane* table_ = nullptr;
    ModelPlots* plots_ = nullptr;
    QPushButton* identify_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* message_ = nullptr;
    ident::IdentData tableData_;  // what the shown table was fitted to
    double tableStart_ = 0;
    std::shared_ptr<std::atomic<bool>> running_;
    double lastStallMs_ = 0;
    std::unique_ptr<data::StallMonitor> stall_;
};

}  // namespace piezo::ui

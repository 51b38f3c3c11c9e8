#pragma once
// The identification page (the paper's section III-B and TABLE I, after MATLAB's System
// Identification app): a record (a stored step test or identification run of the session,
// or a CSV file read by core's record reader), a range of it, a set of structures, and
// ident::identifyTable run off the GUI thread with progress and Cancel. The table is laid
// out like TABLE I and sortable; selecting rows overlays each model's simulated output on
// the measured one (Figs. 3-4) with residuals, the pole-zero map, the step and the Bode
// plot. "Use for control" makes a model the channel's active model of the session and
// hands it to the tuning page.
#include "ident/model_table.h"

#include <Eigen/Core>
#include <QWidget>

#include <atomic>
#include <map>
#include <memory>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSortFilterProxyModel;
class QTabWidget;
class QTableView;
class QCheckBox;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotZoneItem;

namespace piezo::session {
class AppSession;
}
namespace piezo::data {
class StallMonitor;
}

namespace piezo::ui {

class ModelTableModel;

class IdentificationPage : public QWidget {
    Q_OBJECT
public:
    explicit IdentificationPage(session::AppSession& session, QWidget* parent = nullptr);
    ~IdentificationPage() override;

    QComboBox* sourceCombo() const { return source_; }
    QComboBox* validationCombo() const { return validation_; }
    /// "paper", "all" or "custom" (then the structure_<label> check boxes count).
    QComboBox* structureSetCombo() const { return structureSet_; }
    QLabel* messageLabel() const { return message_; }
    QPushButton* identifyButton() const { return identify_; }
    QPushButton* cancelButton() const { return cancel_; }
    QPushButton* useButton() const { return use_; }
    QProgressBar* progressBar() const { return progress_; }
    QTableView* tableView() const { return view_; }
    ModelTableModel* tableModel() const { return model_; }
    QLabel* recommendationLabel() const { return recommendation_; }
    QTabWidget* plotTabs() const { return tabs_; }
    QwtPlot* dataPlot() const { return dataPlot_; }
    QwtPlot* outputPlot() const { return outputPlot_; }
    /// The simulated-output curve of a model of the table (null when its row is not selected).
    QwtPlotCurve* overlayCurve(int modelIndex) const;

    /// Reads a CSV (columns and sample time from the page's fields) and makes it the
    /// source; false with the reader's message in messageLabel(), nothing else changed.
    bool importCsv(const QString& path);
    /// Selects a stored run as the source; false when the session does not list it.
    bool selectRun(qint64 runId);
    /// The part of the record the fit uses, in seconds from the record's start.
    void selectRange(double from, double to);
    /// The selected part of the record (what Identify fits).
    const ident::IdentData& selection() const { return selection_; }
    bool identifying() const { return running_ != nullptr; }
    /// Starts the table (what Identify does); false with the reason in messageLabel().
    bool identify();
    /// The model row that "Use for control" takes: the first selected row, else the
    /// recommended one (-1: none).
    int chosenModel() const;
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
    struct Record {
        ident::IdentData data;
        Eigen::VectorXd t;  // s from the record's start
        QString label;
        std::optional<qint64> runId;
        int channel = 1;
    };
    void buildUi();
    void reloadSources();
    void onSourceChanged();
    void setRecord(std::optional<Record> r);
    void updateSelection();
    void drawData();
    void onTable(ident::ModelTable table);
    void updateOverlays();
    void updateButtons();
    void setMessage(const QString& text, bool error);
    std::vector<ident::Structure> structures(QString* error) const;
    std::optional<Record> readCsv(const QString& path, QString* error) const;
    std::optional<ident::IdentData> validationData(QString* error) const;
    void useForControlClicked();
    void copyTable(bool csv);
    void exportTable();

    session::AppSession& session_;
    QComboBox* source_ = nullptr;
    QComboBox* validation_ = nullptr;
    QLineEdit* tCol_ = nullptr;
    QLineEdit* uCol_ = nullptr;
    QLineEdit* yCol_ = nullptr;
    QDoubleSpinBox* csvTs_ = nullptr;
    QDoubleSpinBox* from_ = nullptr;
    QDoubleSpinBox* to_ = nullptr;
    QComboBox* structureSet_ = nullptr;
    QWidget* customGrid_ = nullptr;
    std::map<QString, QCheckBox*> structureBoxes_;  // by label
    QDoubleSpinBox* margin_ = nullptr;
    QComboBox* criterion_ = nullptr;
    QPushButton* identify_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QPushButton* use_ = nullptr;
    QPushButton* copy_ = nullptr;
    QPushButton* export_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* recommendation_ = nullptr;
    QTableView* view_ = nullptr;
    ModelTableModel* model_ = nullptr;
    QSortFilterProxyModel* proxy_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    QwtPlot* dataPlot_ = nullptr;
    QwtPlotCurve* dataY_ = nullptr;
    QwtPlotCurve* dataU_ = nullptr;
    QwtPlotZoneItem* zone_ = nullptr;
    QwtPlot* outputPlot_ = nullptr;
    QwtPlotCurve* measured_ = nullptr;
    QwtPlot* residualPlot_ = nullptr;
    QwtPlot* pzPlot_ = nullptr;
    QwtPlot* stepPlot_ = nullptr;
    QwtPlot* magPlot_ = nullptr;
    QwtPlot* phasePlot_ = nullptr;
    std::map<int, QwtPlotCurve*> overlays_;  // model index -> output curve
    std::vector<Record> imported_;
    qint64 newestRun_ = -1;  // the newest stored step run listed so far
    std::optional<Record> record_;
    ident::IdentData selection_;
    double selectionStart_ = 0;   // s, t of the selection's first sample
    ident::IdentData tableData_;  // what the shown table was fitted to
    double tableStart_ = 0;
    std::shared_ptr<std::atomic<bool>> running_;
    double lastStallMs_ = 0;
    std::unique_ptr<data::StallMonitor> stall_;
};

}  // namespace piezo::ui

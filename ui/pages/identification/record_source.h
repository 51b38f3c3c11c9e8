#pragma once
// The identification page's record: where it comes from (a stored step test or
// identification run of the session, read by experiment::stepRecord, or a CSV file read by
// ident::loadRecordCsv with the columns and sample time of its fields), the range of it the
// fit uses and the record a table is validated on. It says what it read or refused through
// message(); the page draws the record and fits the selection.
#include "ident/estimator.h"

#include <Eigen/Core>
#include <QGroupBox>

#include <optional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace piezo::session {
class AppSession;
}

namespace piezo::ui {

class RecordSource : public QGroupBox {
    Q_OBJECT
public:
    struct Record {
        ident::IdentData data;
        Eigen::VectorXd t;  // s from the record's start
        QString label;
        std::optional<qint64> runId;
        int channel = 1;
    };

    explicit RecordSource(session::AppSession& session, QWidget* parent = nullptr);

    /// Lists the session's records (again) and follows the choice: call once the page
    /// listens.
    void reload();
    QComboBox* sourceCombo() const { return source_; }
    const std::optional<Record>& record() const { return record_; }
    /// The selected part of the record (what Identify fits) and its first and last t.
    const ident::IdentData& selection() const { return selection_; }
    double selectionStart() const { return selectionStart_; }
    double selectionEnd() const { return selectionEnd_; }
    /// The selection is less than the whole record.
    bool partial() const { return partial_; }
    /// The record chosen under "Validate on" (none: nullopt, *error empty).
    std::optional<ident::IdentData> validationData(QString* error) const;

    /// Reads a CSV and makes it the source; false with the reader's message, nothing else
    /// changed.
    bool importCsv(const QString& path);
    /// The part of the record the fit uses, in seconds from the record's start.
    void selectRange(double from, double to);
    /// While a table is being fitted the source stays.
    void setBusy(bool busy);

Q_SIGNALS:
    /// Another record (or none) is the source; selectionChanged follows.
    void recordChanged();
    void selectionChanged();
    void message(const QString& text, bool error);

private:
    void reloadSources();
    void onSourceChanged();
    void setRecord(std::optional<Record> r);
    void updateSelection();
    std::optional<Record> readCsv(const QString& path, QString* error) const;

    session::AppSession& session_;
    QComboBox* source_ = nullptr;
    QComboBox* validation_ = nullptr;
    QLineEdit* tCol_ = nullptr;
    QLineEdit* uCol_ = nullptr;
    QLineEdit* yCol_ = nullptr;
    QDoubleSpinBox* csvTs_ = nullptr;
    QDoubleSpinBox* from_ = nullptr;
    QDoubleSpinBox* to_ = nullptr;
    std::vector<Record> imported_;
    qint64 newestRun_ = -1;  // the newest stored step run listed so far
    std::optional<Record> record_;
    ident::IdentData selection_;
    double selectionStart_ = 0;  // s, t of the selection's first sample
    double selectionEnd_ = 0;
    bool partial_ = false;
};

}  // namespace piezo::ui

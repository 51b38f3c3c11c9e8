#pragma once
// The session page: every run of the session database, newest first, filterable by kind
// and channel; selecting one shows its parameters, result and data (from the store,
// nothing is re-run); runs interrupted by a crash are marked. A stored sweep can feed the
// Verify page; a run or the whole session is exported through core/store's export.
#include <QWidget>

class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTableView;

namespace piezo::session {
class AppSession;
}

namespace piezo::ui {

class ResultView;
class RunsFilter;
class RunsModel;

class SessionPage : public QWidget {
    Q_OBJECT
public:
    explicit SessionPage(session::AppSession& session, QWidget* parent = nullptr);

    QTableView* table() const { return table_; }
    RunsModel* model() const { return model_; }
    RunsFilter* filter() const { return filter_; }
    ResultView* resultView() const { return result_; }
    /// The selected run (-1: none).
    qint64 selectedRun() const;
    void selectRun(qint64 runId);
    void reload();

    /// Writes the selected run's CSV (+ .meta.json sidecar) and JSON; false and *error
    /// when it cannot. `written` receives the files.
    bool exportRun(qint64 runId, const QString& csvPath, QStringList* written, QString* error);
    /// Asks where (a file dialog, started by the operator), exports, and says what it wrote
    /// through message().
    void exportRunWithDialog(qint64 runId);

Q_SIGNALS:
    /// "Use for Verify" on a sweep run.
    void useSweepForVerify(qint64 runId);
    void message(const QString& text);

private:
    void showSelected();

    session::AppSession& session_;
    RunsModel* model_ = nullptr;
    RunsFilter* filter_ = nullptr;
    QTableView* table_ = nullptr;
    QLabel* header_ = nullptr;
    QPlainTextEdit* parameters_ = nullptr;
    ResultView* result_ = nullptr;
    QPushButton* useForVerify_ = nullptr;
    QPushButton* exportRun_ = nullptr;
};

}  // namespace piezo::ui

#pragma once
// The identification page's table: TABLE I of the last fit, sortable, with the
// recommendation under it, copy (text or CSV) and export (CSV or piezoctl identify's
// JSON), and "Use for control". It shows the table it is given and says which rows are
// selected; the page decides what a selection draws and what "Use" does.
#include "ident/model_table.h"

#include <QWidget>

#include <vector>

class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace piezo::ui {

class ModelTableModel;

class ModelTablePane : public QWidget {
    Q_OBJECT
public:
    explicit ModelTablePane(QWidget* parent = nullptr);

    /// Shows the table and selects its recommended row (which redraws the overlays).
    void setTable(const ident::ModelTable& table);
    void clear();
    const ident::ModelTable& table() const;
    bool empty() const;
    /// The selected models (indices into table().models), ascending.
    std::vector<int> selectedModels() const;
    /// The model "Use for control" takes: the first selected row, else the recommended
    /// one (-1: none).
    int chosenModel() const;
    /// Copy and Export follow the table; Use also waits for the fit.
    void updateButtons(bool busy);

    QTableView* view() const { return view_; }
    ModelTableModel* model() const { return model_; }
    QLabel* recommendationLabel() const { return recommendation_; }
    QPushButton* useButton() const { return use_; }

Q_SIGNALS:
    void selectionChanged();
    void useClicked();
    /// For the status bar: the table was copied or written.
    void message(const QString& text);
    /// The table could not be written.
    void failed(const QString& text);

private:
    void copyTable(bool csv);
    void exportTable();

    QTableView* view_ = nullptr;
    ModelTableModel* model_ = nullptr;
    QSortFilterProxyModel* proxy_ = nullptr;
    QLabel* recommendation_ = nullptr;
    QPushButton* copy_ = nullptr;
    QPushButton* export_ = nullptr;
    QPushButton* use_ = nullptr;
};

}  // namespace piezo::ui

#pragma once
// Draws a model column's HTML (a role of the model, e.g. G(s) with superscripts) in a
// table cell; the plain DisplayRole text stays what copy, sort and accessibility read.
#include <QStyledItemDelegate>

namespace piezo::ui {

class RichTextDelegate : public QStyledItemDelegate {
    Q_OBJECT
public:
    RichTextDelegate(int htmlRole, QObject* parent = nullptr)
        : QStyledItemDelegate(parent), role_(htmlRole) {}
    void paint(QPainter* painter, const QStyleOptionViewItem& option,
               const QModelIndex& index) const override;
    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;

private:
    int role_;
};

}  // namespace piezo::ui

#pragma once
// Parts every work page of the window shares: the fixed-width column of controls beside
// its plots (scrolling vertically when the window is short), the one-line message under
// them that says what happened or, in red, what was refused, the buttons and secondary
// notes of the controls, and the two-pane splitters of the plots.
#include <QKeySequence>
#include <QList>
#include <QString>
#include <Qt>

class QLabel;
class QPushButton;
class QScrollArea;
class QSplitter;
class QWidget;

namespace piezo::ui {

/// `content` in a vertically scrolling column of `width` pixels, or as wide as the content
/// needs with its scroll bar when that is more (no horizontal scrolling).
QScrollArea* controlColumn(QWidget* content, int width);
/// A word-wrapped, selectable message label.
QLabel* messageLabel(const QString& objectName);
/// Shows `text` in the label, red when it is an error.
void showMessage(QLabel* label, const QString& text, bool error);
/// The error red and the warning amber that read on the widget's palette (light or dark).
QString errorColor(const QWidget* w);
QString warningColor(const QWidget* w);
/// Secondary text (help under a title): the palette's placeholder colour.
void makeSecondary(QLabel* label);
/// A word-wrapped label of secondary text (a note under the controls it explains).
QLabel* noteLabel(const QString& text, const QString& objectName = {});
/// A push button with its object name (tests and the self-test find it by that), tool
/// tip and shortcut; each is left unset when empty.
QPushButton* pushButton(const QString& text, const QString& objectName = {},
                        const QString& toolTip = {}, const QKeySequence& shortcut = {});
/// `first` and `second` side by side (Qt::Horizontal) or one over the other, sharing the
/// room `firstStretch` : `secondStretch`.
QSplitter* splitPair(Qt::Orientation orientation, QWidget* first, QWidget* second, int firstStretch,
                     int secondStretch);

}  // namespace piezo::ui

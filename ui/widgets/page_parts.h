#pragma once
// Parts every work page of the window shares: the fixed-width column of controls beside
// its plots (scrolling vertically when the window is short), and the one-line message
// under them that says what happened or, in red, what was refused.
#include <QString>

class QLabel;
class QScrollArea;
class QWidget;

namespace piezo::ui {

/// `content` in a vertically scrolling column of `width` pixels (no horizontal scrolling:
/// the content must fit the width).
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

}  // namespace piezo::ui

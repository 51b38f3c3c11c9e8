#include "widgets/page_parts.h"

#include <QLabel>
#include <QPalette>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>

#include <algorithm>

namespace piezo::ui {

QScrollArea* controlColumn(QWidget* content, int width) {
    auto* scroll = new QScrollArea;
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // Wider when the content needs it (a language's longer labels): nothing is cut.
    const int needed =
        content->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width();
    scroll->setFixedWidth(std::max(width, needed));
    return scroll;
}

QLabel* messageLabel(const QString& objectName) {
    auto* label = new QLabel;
    label->setObjectName(objectName);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

namespace {
bool darkPalette(const QWidget* w) {
    return w->palette().color(QPalette::Window).lightness() < 128;
}
}  // namespace

QString errorColor(const QWidget* w) {
    return darkPalette(w) ? QStringLiteral("#ff6b6b") : QStringLiteral("#c62828");
}

QString warningColor(const QWidget* w) {
    return darkPalette(w) ? QStringLiteral("#f0b429") : QStringLiteral("#a05a00");
}

void showMessage(QLabel* label, const QString& text, bool error) {
    label->setText(text);
    label->setStyleSheet(error ? QStringLiteral("color: %1;").arg(errorColor(label)) : QString());
}

void makeSecondary(QLabel* label) {
    QPalette p = label->palette();
    p.setColor(QPalette::WindowText, p.color(QPalette::PlaceholderText));
    label->setPalette(p);
}

QLabel* noteLabel(const QString& text, const QString& objectName) {
    auto* label = new QLabel(text);
    if (!objectName.isEmpty())
        label->setObjectName(objectName);
    label->setWordWrap(true);
    makeSecondary(label);
    return label;
}

QPushButton* pushButton(const QString& text, const QString& objectName, const QString& toolTip,
                        const QKeySequence& shortcut) {
    auto* button = new QPushButton(text);
    if (!objectName.isEmpty())
        button->setObjectName(objectName);
    if (!toolTip.isEmpty())
        button->setToolTip(toolTip);
    if (!shortcut.isEmpty())
        button->setShortcut(shortcut);
    return button;
}

QSplitter* splitPair(Qt::Orientation orientation, QWidget* first, QWidget* second, int firstStretch,
                     int secondStretch) {
    auto* split = new QSplitter(orientation);
    split->addWidget(first);
    split->addWidget(second);
    split->setStretchFactor(0, firstStretch);
    split->setStretchFactor(1, secondStretch);
    return split;
}

}  // namespace piezo::ui

#include "widgets/page_parts.h"

#include <QLabel>
#include <QPalette>
#include <QScrollArea>

namespace piezo::ui {

QScrollArea* controlColumn(QWidget* content, int width) {
    auto* scroll = new QScrollArea;
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setFixedWidth(width);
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

}  // namespace piezo::ui

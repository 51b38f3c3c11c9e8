#include "widgets/rich_text_delegate.h"

#include <QAbstractTextDocumentLayout>
#include <QApplication>
#include <QPainter>
#include <QTextDocument>

namespace piezo::ui {

namespace {
void prepare(QTextDocument* doc, const QStyleOptionViewItem& option, const QString& html) {
    doc->setDocumentMargin(2);
    doc->setDefaultFont(option.font);
    doc->setHtml(html);
}
}  // namespace

void RichTextDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option,
                             const QModelIndex& index) const {
    const QString html = index.data(role_).toString();
    if (html.isEmpty())
        return QStyledItemDelegate::paint(painter, option, index);
    QStyleOptionViewItem opt = option;
    initStyleOption(&opt, index);
    opt.text.clear();
    QStyle* style = opt.widget ? opt.widget->style() : QApplication::style();
    style->drawControl(QStyle::CE_ItemViewItem, &opt, painter, opt.widget);
    QTextDocument doc;
    prepare(&doc, opt, html);
    QAbstractTextDocumentLayout::PaintContext ctx;
    ctx.palette = opt.palette;
    const QPalette::ColorRole textRole =
        (opt.state & QStyle::State_Selected) ? QPalette::HighlightedText : QPalette::Text;
    ctx.palette.setColor(QPalette::Text, opt.palette.color(QPalette::Active, textRole));
    const QRect r = style->subElementRect(QStyle::SE_ItemViewItemText, &opt, opt.widget);
    painter->save();
    painter->translate(r.left(), r.top() + (r.height() - doc.size().height()) / 2);
    painter->setClipRect(QRectF(0, 0, r.width(), r.height() + 4));
    doc.documentLayout()->draw(painter, ctx);
    painter->restore();
}

QSize RichTextDelegate::sizeHint(const QStyleOptionViewItem& option,
                                 const QModelIndex& index) const {
    const QString html = index.data(role_).toString();
    if (html.isEmpty())
        return QStyledItemDelegate::sizeHint(option, index);
    QTextDocument doc;
    prepare(&doc, option, html);
    return {static_cast<int>(doc.idealWidth()) + 6, static_cast<int>(doc.size().height())};
}

}  // namespace piezo::ui

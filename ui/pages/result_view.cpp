#include "pages/result_view.h"

#include "plots/figure_plot.h"
#include "plots/plot_tools.h"
#include "session/run_figures.h"
#include "widgets/page_parts.h"

#include <QFont>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <qwt_legend.h>
#include <qwt_plot.h>

#include <algorithm>

namespace piezo::ui {

namespace {

// What the table needs to show `rows` rows (its header at the height of two lines) without
// scrolling.
int tableHeight(const QTableWidget* t, int rows) {
    return t->horizontalHeader()->sizeHint().height() +
           rows * t->verticalHeader()->defaultSectionSize() + 2 * t->frameWidth() + 2;
}

void fillTable(QTableWidget* t, const session::FigureTable& table) {
    t->clear();
    t->setColumnCount(static_cast<int>(table.header.size()));
    // The unit under the name ("error" over "[% of range]"): the columns take the width
    // of their numbers, and five of them fit beside the run's parameters.
    QStringList header;
    for (const QString& h : table.header)
        header << QString(h).replace(QStringLiteral(" ["), QStringLiteral("\n["));
    t->setHorizontalHeaderLabels(header);
    t->setRowCount(static_cast<int>(table.rows.size()));
    QFont bold = t->font();
    bold.setBold(true);
    for (int r = 0; r < static_cast<int>(table.rows.size()); ++r)
        for (int c = 0; c < table.rows[static_cast<std::size_t>(r)].size(); ++c) {
            auto* item = new QTableWidgetItem(table.rows[static_cast<std::size_t>(r)][c]);
            item->setTextAlignment(c == 0 ? Qt::AlignLeft | Qt::AlignVCenter
                                          : Qt::AlignRight | Qt::AlignVCenter);
            if (r == table.highlighted)
                item->setFont(bold);
            if (!table.note.isEmpty())
                item->setToolTip(table.note);
            t->setItem(r, c, item);
        }
    t->resizeColumnsToContents();
    t->setVisible(!table.rows.empty());
    // At least two rows visible: the figures are the point of the table. Its header's
    // height is what it needs for two lines, before the table is shown.
    const int rows = std::min(t->rowCount(), 2);
    t->setMinimumHeight(tableHeight(t, rows));
}

}  // namespace

ResultView::ResultView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    summary_ = new QLabel;
    summary_->setObjectName(QStringLiteral("resultSummary"));
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    summary_->setTextFormat(Qt::RichText);
    summary_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    // A long summary (TABLE I) scrolls instead of pushing the figures away.
    summaryScroll_ = new QScrollArea;
    summaryScroll_->setWidget(summary_);
    summaryScroll_->setWidgetResizable(true);
    summaryScroll_->setFrameShape(QFrame::NoFrame);
    layout->addWidget(summaryScroll_);
    // The main figure beside the secondary one, the table of figures across the width
    // under them: its columns (target, input, measured, error, ...) need the width more
    // than the plots need the height, and the panel fits a 1280 x 800 window beside the
    // run's parameters.
    main_ = new QwtPlot;
    main_->setObjectName(QStringLiteral("resultPlot"));
    setupPlot(main_, {}, {}, {}, {});
    main_->setAccessibleName(tr("The run's result"));
    main_->insertLegend(new QwtLegend, QwtPlot::TopLegend);
    second_ = new QwtPlot;
    second_->setObjectName(QStringLiteral("resultPlot2"));
    setupPlot(second_, {}, {}, {}, {});
    second_->setAccessibleName(tr("The run's result, second plot"));
    table_ = new QTableWidget;
    table_->setObjectName(QStringLiteral("resultTable"));
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->setVisible(false);
    auto* plots = splitPair(Qt::Horizontal, main_, second_, 3, 2);
    for (QwtPlot* p : {main_, second_})
        p->setMinimumSize(200, 160);
    figuresOverTable_ = splitPair(Qt::Vertical, plots, table_, 3, 1);
    layout->addWidget(figuresOverTable_, 1);
    clear();
}

void ResultView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    fitSummary();
}

void ResultView::fitSummary() {
    const int width = std::max(summaryScroll_->viewport()->width(), 100);
    const int text = summary_->heightForWidth(width);
    summaryScroll_->setFixedHeight(std::clamp(text + 4, summary_->fontMetrics().height() + 4, 240));
}

void ResultView::clear(const QString& message) {
    summary_->setText(message.isEmpty() ? tr("No result yet.") : message);
    fitSummary();
    for (QwtPlot* p : {main_, second_})
        drawFigure(p, {});
    second_->setVisible(false);
    table_->clear();
    table_->setRowCount(0);
    table_->setVisible(false);
}

void ResultView::show(const session::RunFigures& f) {
    clear();
    QString text = f.headline;
    if (!f.warnings.isEmpty()) {
        QStringList w;
        for (const QString& v : f.warnings)
            w << v.toHtmlEscaped();
        text += QStringLiteral("<br><span style='color:#b06000'>") +
                tr("Warnings: %1").arg(w.join(QStringLiteral("; "))) + QStringLiteral("</span>");
    }
    summary_->setText(text);
    fitSummary();
    if (!f.figures.empty())
        drawFigure(main_, f.figures[0]);
    second_->setVisible(f.figures.size() > 1);
    if (f.figures.size() > 1)
        drawFigure(second_, f.figures[1]);
    if (!f.tables.empty()) {
        fillTable(table_, f.tables[0]);
        // Every row when that leaves the figures two thirds of the height, else a third
        // for the table, which then scrolls (a short panel, as on the Session page).
        const int total = std::max(figuresOverTable_->height(), 3 * table_->minimumHeight());
        const int table = std::min(tableHeight(table_, table_->rowCount()), total / 3);
        figuresOverTable_->setSizes({total - table, table});
    }
}

}  // namespace piezo::ui

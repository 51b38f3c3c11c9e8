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

void fillTable(QTableWidget* t, const session::FigureTable& table) {
    t->clear();
    t->setColumnCount(static_cast<int>(table.header.size()));
    t->setHorizontalHeaderLabels(table.header);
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
    // Every row visible without scrolling: the figures are the point of the table.
    const int h =
        t->horizontalHeader()->height() + t->verticalHeader()->length() + 2 * t->frameWidth() + 2;
    t->setMinimumHeight(std::min(h, 140));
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
    summaryScroll_->setMaximumHeight(240);
    layout->addWidget(summaryScroll_);
    // The main figure on the left; the secondary figure and the table of figures on the
    // right, so the panel fits a 1280 x 800 window beside the run plot.
    auto* side = new QSplitter(Qt::Vertical);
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
    side->addWidget(second_);
    side->addWidget(table_);
    auto* split = splitPair(Qt::Horizontal, main_, side, 1, 1);
    side->setMinimumWidth(300);
    for (QwtPlot* p : {main_, second_})
        p->setMinimumSize(220, 120);
    layout->addWidget(split, 1);
    clear();
}

void ResultView::clear(const QString& message) {
    summaryScroll_->setMinimumHeight(summary_->fontMetrics().height() * 3);
    summary_->setText(message.isEmpty() ? tr("No result yet.") : message);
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
    if (!f.figures.empty())
        drawFigure(main_, f.figures[0]);
    second_->setVisible(f.figures.size() > 1);
    if (f.figures.size() > 1)
        drawFigure(second_, f.figures[1]);
    if (!f.tables.empty())
        fillTable(table_, f.tables[0]);
}

}  // namespace piezo::ui

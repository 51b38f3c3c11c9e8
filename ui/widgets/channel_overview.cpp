#include "widgets/channel_overview.h"

#include "session/app_session.h"

#include <QHeaderView>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <utility>

namespace piezo::ui {

namespace {
enum Col { Name, Position, Output, Mode, Sequence, Cols };
}

ChannelOverview::ChannelOverview(session::AppSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    table_ = new QTableWidget(session::AppSession::kChannels, Cols);
    table_->setObjectName(QStringLiteral("channelTable"));
    table_->setHorizontalHeaderLabels({tr("Ch"), tr("nm"), tr("V"), tr("Loop"), tr("Seq")});
    table_->horizontalHeaderItem(Mode)->setToolTip(
        tr("closed: the servo loop holds the position; open: the output is set directly"));
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    const QFontMetrics fm(table_->font());
    // Columns sized once for their widest value (ResizeToContents measured every cell on
    // every refresh, four times a second); the displacement takes what is left.
    auto* header = table_->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::Fixed);
    header->setSectionResizeMode(Position, QHeaderView::Stretch);
    const QFontMetrics hm(header->font());
    const std::pair<int, QString> widest[] = {{Name, QStringLiteral("12  M4 Z")},
                                              {Output, QStringLiteral("150.00")},
                                              {Mode, tr("closed")},
                                              {Sequence, QStringLiteral("○")}};
    for (const auto& [column, text] : widest)
        header->resizeSection(
            column, std::max(fm.horizontalAdvance(text),
                             hm.horizontalAdvance(table_->horizontalHeaderItem(column)->text())) +
                        12);
    table_->verticalHeader()->setDefaultSectionSize(fm.height() + 6);
    for (int r = 0; r < session::AppSession::kChannels; ++r) {
        const int ch = r + 1;
        auto* name =
            new QTableWidgetItem(QStringLiteral("%1  %2").arg(ch, 2).arg(session::channelName(ch)));
        name->setToolTip(tr("Channel %1: manipulator %2, axis %3")
                             .arg(ch)
                             .arg((ch - 1) / 3 + 1)
                             .arg(session::channelName(ch).right(1)));
        table_->setItem(r, Name, name);
        for (int c = Position; c < Cols; ++c) {
            auto* item = new QTableWidgetItem(QStringLiteral("—"));
            item->setTextAlignment(c == Sequence ? Qt::AlignCenter
                                                 : Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(r, c, item);
        }
    }
    layout->addWidget(table_);
    // Wide enough for every column without a scroll bar; tall enough for all 12 rows.
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // (The fixed columns as sized, the displacement's widest value with the same padding,
    // the vertical scroll bar the 12 rows need in a short dock, and the frame.)
    int width = fm.horizontalAdvance(QStringLiteral("-00000.0")) + 12;
    for (const auto& [column, text] : widest)
        width += header->sectionSize(column);
    table_->setMinimumWidth(width + table_->verticalScrollBar()->sizeHint().width() +
                            2 * table_->frameWidth());
    table_->setMinimumHeight(6 * (fm.height() + 6));
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) {
        if (row >= 0)
            session_.setChannel(row + 1);
    });
    connect(&session_, &session::AppSession::statusUpdated, this, &ChannelOverview::refresh);
    connect(&session_, &session::AppSession::channelChanged, this, &ChannelOverview::selectCurrent);
    connect(&session_, &session::AppSession::stateChanged, this, &ChannelOverview::refresh);
    selectCurrent();
}

void ChannelOverview::selectCurrent() {
    const int row = session_.channel() - 1;
    if (table_->currentRow() != row) {
        const QSignalBlocker block(table_);
        table_->setCurrentCell(row, Name);
    }
}

void ChannelOverview::refresh() {
    // Only what changed: every setter on an item repaints and re-lays out the view, and
    // the overview refreshes four times a second (most of an idle window's cost before).
    auto text = [](QTableWidgetItem* item, const QString& t) {
        if (item->text() != t)
            item->setText(t);
    };
    auto color = [](QTableWidgetItem* item, const QColor& c) {
        if (item->foreground().color() != c)
            item->setForeground(c);
    };
    const bool known = session_.connected() && session_.statusKnown();
    for (int r = 0; r < session::AppSession::kChannels; ++r) {
        const auto& s = session_.status(r + 1);
        text(table_->item(r, Position),
             known ? QString::number(s.positionNm, 'f', 1) : QStringLiteral("—"));
        text(table_->item(r, Output),
             known ? QString::number(s.volts, 'f', 2) : QStringLiteral("—"));
        text(table_->item(r, Mode),
             known ? (s.closedLoop ? tr("closed") : tr("open")) : QStringLiteral("—"));
        color(table_->item(r, Mode),
              s.closedLoop && known ? QColor(0x1f, 0x5f, 0xbf) : palette().text().color());
        auto* lamp = table_->item(r, Sequence);
        const bool running = known && (s.sequenceRunning || session_.runningExperiment(r + 1));
        text(lamp, running ? QStringLiteral("●") : QStringLiteral("○"));
        color(lamp, running ? QColor(0x2c, 0xa0, 0x2c) : QColor(0x80, 0x80, 0x80));
        const QString tip = running ? tr("a sequence or an experiment is running") : tr("idle");
        if (lamp->toolTip() != tip)
            lamp->setToolTip(tip);
    }
}

}  // namespace piezo::ui

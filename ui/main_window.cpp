#include "main_window.h"

#include "experiment/kinds.h"
#include "pages/experiment_page.h"
#include "pages/identification_page.h"
#include "pages/position_page.h"
#include "pages/result_view.h"
#include "pages/session_page.h"
#include "pages/tuning_page.h"
#include "plots/live_view.h"
#include "plots/plot_tools.h"
#include "protocol/contract.h"
#include "report.h"
#include "settings.h"
#include "store/session_export.h"
#include "store/session_store.h"
#include "widgets/channel_overview.h"
#include "widgets/online_model_panel.h"
#include "widgets/output_panel.h"
#include "widgets/page_parts.h"
#include "widgets/parameter_form.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDesktopServices>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <qwt_plot.h>

#include <algorithm>

namespace piezo::ui {

using session::AppSession;

MainWindow::MainWindow(const QString& initialAddress, const QString& sessionPath, QWidget* parent)
    : QMainWindow(parent) {
    buildUi();
    buildMenus();
    addressEdit_->setText(initialAddress);
    connect(&session_, &AppSession::stateChanged, this, &MainWindow::onStateChanged);
    connect(&session_, &AppSession::eventLogged, this, &MainWindow::onEvent);
    connect(&session_, &AppSession::sessionChanged, this, [this](const QString& path) {
        Settings::instance().addRecentSession(path);
        updateTitle();
        updateRecentMenu();
    });
    connect(&session_, &AppSession::controlChanged, this, [this](bool has) {
        controlText_->setText(has ? tr("Control: this window")
                                  : tr("Read-only: another host holds control"));
        controlText_->setStyleSheet(has ? QString()
                                        : QStringLiteral("color:#b06000; font-weight:bold;"));
    });
    connect(&session_, &AppSession::experimentStarted, this, [this](experiment::Experiment* e) {
        connect(e, &experiment::Experiment::progress, this,
                [this, e](double f, double eta, const QString& m) {
                    statusBar()->showMessage(
                        tr("run %1 %2 %3% %4")
                            .arg(e->runId())
                            .arg(experiment::kindTitle(e->kind()))
                            .arg(f * 100, 0, 'f', 0)
                            .arg(eta >= 0 ? tr("ETA %1 s").arg(eta, 0, 'f', 0) : m));
                });
    });
    connect(&session_, &AppSession::experimentEnded, this, [this](experiment::Experiment* e) {
        // The run's progress line gives way to how it ended (it stayed for minutes).
        using experiment::Status;
        const QString how = e->status() == Status::Completed   ? tr("completed")
                            : e->status() == Status::Cancelled ? tr("cancelled")
                                                               : tr("failed");
        statusBar()->showMessage(
            tr("run %1 %2 %3").arg(e->runId()).arg(experiment::kindTitle(e->kind())).arg(how),
            8000);
        if (closing_ && !session_.anyExperimentRunning()) {
            closeConfirmed_ = true;
            QTimer::singleShot(0, this, &QWidget::close);
        }
    });

    QString error;
    const QString path = !sessionPath.isEmpty() ? sessionPath : Settings::instance().lastSession();
    if (path.isEmpty() || !session_.openSession(path, &error))
        session_.newSession(&error);
    onStateChanged(session_.state());
    restoreGeometry(Settings::instance().value(Settings::kWindowGeometry).toByteArray());
    restoreState(Settings::instance().value(Settings::kWindowState).toByteArray());
    if (auto* live = findChild<QDockWidget*>(QStringLiteral("liveDock"));
        live && !live->isHidden() &&
        pageOrder_.value(steps_->currentRow()) == QLatin1String("live")) {
        liveDockHidden_ = true;
        live->hide();
    }
}

MainWindow::~MainWindow() = default;

void MainWindow::buildUi() {
    setWindowIcon(QIcon(QStringLiteral(":/piezodesk.svg")));
    resize(1280, 800);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    // Connection bar.
    auto* bar = addToolBar(tr("Connection"));
    bar->setObjectName(QStringLiteral("connectionBar"));
    bar->setMovable(false);
    bar->addWidget(new QLabel(tr(" Controller ")));
    addressEdit_ = new QLineEdit;
    addressEdit_->setToolTip(
        tr("sim[?profile=paper&speed=10&seed=1], tcp://HOST[:PORT] or "
           "serial:/dev/ttyUSB0[?baud=115200]"));
    addressEdit_->setMinimumWidth(220);
    bar->addWidget(addressEdit_);
    connectButton_ = new QPushButton(tr("Connect"));
    bar->addWidget(connectButton_);
    bar->addSeparator();
    linkLamp_ = new QLabel;
    linkLamp_->setFixedSize(14, 14);
    bar->addWidget(linkLamp_);
    linkText_ = new QLabel;
    linkText_->setContentsMargins(6, 0, 6, 0);
    bar->addWidget(linkText_);
    bar->addSeparator();
    controlText_ = new QLabel;
    controlText_->setContentsMargins(6, 0, 6, 0);
    bar->addWidget(controlText_);
    connect(addressEdit_, &QLineEdit::returnPressed, this, &MainWindow::connectToDevice);
    connect(connectButton_, &QPushButton::clicked, this, [this] {
        if (session_.state() == device::DeviceClient::State::Disconnected)
            connectToDevice();
        else
            session_.disconnectDevice();
    });

    // Central area: the step list and the pages.
    auto* central = new QWidget;
    auto* cl = new QHBoxLayout(central);
    cl->setContentsMargins(4, 4, 4, 4);
    steps_ = new QListWidget;
    steps_->setObjectName(QStringLiteral("stepList"));
    steps_->setToolTip(
        tr("The operator's day, in order; any step can be opened at any time (Ctrl+1 … Ctrl+9, "
           "Ctrl+0)"));
    pages_ = new QStackedWidget;
    cl->addWidget(steps_);
    cl->addWidget(pages_, 1);
    setCentralWidget(central);
    auto addPage = [this](const QString& name, const QString& label, QWidget* page) {
        page->setObjectName(QStringLiteral("page_") + name);
        pageByName_[name] = page;
        pageOrder_ << name;
        pages_->addWidget(page);
        auto* item = new QListWidgetItem(label, steps_);
        item->setData(Qt::UserRole, name);
        const auto index = pageOrder_.size();  // 1-based: Ctrl+1 ... Ctrl+9, then Ctrl+0
        if (index > 10)
            return;
        auto* shortcut = new QAction(this);
        shortcut->setShortcut(QKeySequence(
            Qt::CTRL |
            static_cast<Qt::Key>(index == 10 ? int(Qt::Key_0) : Qt::Key_1 + int(index) - 1)));
        connect(shortcut, &QAction::triggered, this, [this, name] { showPage(name); });
        addAction(shortcut);
    };
    // The live page: the live view and, below it on demand, the online model.
    liveView_ = new LiveView(session_);
    onlinePanel_ = new OnlineModelPanel(session_);
    onlinePanel_->setObjectName(QStringLiteral("onlineModelPanel"));
    auto* livePage = new QWidget;
    auto* lv = new QVBoxLayout(livePage);
    lv->setContentsMargins(0, 0, 0, 0);
    lv->setSpacing(0);
    auto* liveSplit = splitPair(Qt::Vertical, liveView_, onlinePanel_, 3, 2);
    // Room for its axis titles ("displacement [nm]") under the online model, which gets
    // the rest when shown.
    liveView_->plot()->setMinimumHeight(230);
    onlinePanel_->setVisible(false);
    onlineToggle_ = pushButton(tr("&Online model"), QStringLiteral("onlineToggle"),
                               tr("Re-identify the active structure on a sliding window of the "
                                  "live record (drift of the stack)"));
    onlineToggle_->setCheckable(true);
    connect(onlineToggle_, &QPushButton::toggled, this, [this, liveSplit](bool on) {
        onlinePanel_->setVisible(on);
        if (on) {  // the panel's controls and plots take three fifths, the live view the rest
            const int h = liveSplit->height();
            liveSplit->setSizes({h * 2 / 5, h - h * 2 / 5});
        }
    });
    auto* liveBar = new QHBoxLayout;
    liveBar->setContentsMargins(0, 0, 0, 2);
    liveBar->addStretch(1);
    liveBar->addWidget(onlineToggle_);
    lv->addLayout(liveBar);
    lv->addWidget(liveSplit, 1);
    addPage(QStringLiteral("live"), tr("Live"), livePage);
    positionPage_ = new PositionPage(session_);
    addPage(QStringLiteral("position"), tr("Position"), positionPage_);
    auto addExperiment = [this, &addPage](experiment::Kind kind, const QString& label) {
        const QString name = experiment::kindName(kind);
        addPage(name, label, new ExperimentPage(name, session_));
    };
    using experiment::Kind;
    addExperiment(Kind::Init, tr("Initialize"));
    addExperiment(Kind::Sweep, tr("Sweep"));
    addExperiment(Kind::Step, tr("Step test"));
    identificationPage_ = new IdentificationPage(session_);
    addPage(QStringLiteral("identification"), tr("Identify"), identificationPage_);
    addExperiment(Kind::Verify, tr("Verify"));
    tuningPage_ = new TuningPage(session_);
    addPage(QStringLiteral("tuning"), tr("Tune PID"), tuningPage_);
    addExperiment(Kind::ClosedLoop, tr("Closed loop"));
    connect(identificationPage_, &IdentificationPage::useForControl, this, &MainWindow::openTuning);
    connect(onlinePanel_, &OnlineModelPanel::useForControl, this, &MainWindow::openTuning);
    auto toStatusBar = [this](const QString& m) { statusBar()->showMessage(m, 8000); };
    connect(identificationPage_, &IdentificationPage::message, this, toStatusBar);
    connect(tuningPage_, &TuningPage::message, this, toStatusBar);
    sessionPage_ = new SessionPage(session_);
    addPage(QStringLiteral("session"), tr("Session"), sessionPage_);
    connect(steps_, &QListWidget::currentRowChanged, pages_, &QStackedWidget::setCurrentIndex);
    // Each experiment page's context menu (outside its plots, whose right button zooms out):
    // export of its result plot and of its last run.
    for (const QString& name : pageOrder_) {
        auto* page = experimentPage(name);
        if (!page)
            continue;
        page->setContextMenuPolicy(Qt::ActionsContextMenu);
        auto* plotAction = new QAction(tr("Export the result plot…"), page);
        connect(plotAction, &QAction::triggered, this,
                [this, page] { exportPlotAs(page->resultView()->mainPlot()); });
        auto* runAction = new QAction(tr("Export this run (CSV + JSON)…"), page);
        connect(runAction, &QAction::triggered, this, [this, page] {
            if (!page->experiment() || page->experiment()->runId() < 0)
                return statusBar()->showMessage(tr("No run on this page yet"), 8000);
            sessionPage_->exportRunWithDialog(page->experiment()->runId());
        });
        page->addAction(plotAction);
        page->addAction(runAction);
    }
    steps_->setCurrentRow(0);
    // As wide as the longest step's name in the window's language: fixed, so that a window
    // squeezed to its minimum does not cut the names.
    steps_->setFixedWidth(steps_->sizeHintForColumn(0) + 2 * steps_->frameWidth() + 8);
    connect(sessionPage_, &SessionPage::useSweepForVerify, this, [this](qint64 id) {
        const QString verifyPage = experiment::kindName(experiment::Kind::Verify);
        auto* verify = experimentPage(verifyPage);
        verify->form()->setValues({{QStringLiteral("sweep-run"), QString::number(id)},
                                   {QStringLiteral("slope"), QString()},
                                   {QStringLiteral("intercept"), QString()}});
        showPage(verifyPage);
    });
    connect(sessionPage_, &SessionPage::message, this, [this](const QString& m) {
        session_.log(m);
        statusBar()->showMessage(m, 8000);
    });

    // Docks: channel overview and output panel on the right, events and a small live
    // view at the bottom.
    auto dock = [this](const QString& name, const QString& title, QWidget* w,
                       Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    dock(QStringLiteral("channelsDock"), tr("Channels"), new ChannelOverview(session_),
         Qt::RightDockWidgetArea);
    outputPanel_ = new OutputPanel(session_);
    auto* output =
        dock(QStringLiteral("outputDock"), tr("Output"), outputPanel_, Qt::RightDockWidgetArea);
    // STOP never moves out of reach: the output dock cannot be closed.
    output->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    eventLog_ = new QPlainTextEdit;
    eventLog_->setObjectName(QStringLiteral("eventLog"));
    eventLog_->setReadOnly(true);
    eventLog_->setMaximumBlockCount(5000);
    auto* events =
        dock(QStringLiteral("eventsDock"), tr("Events"), eventLog_, Qt::BottomDockWidgetArea);
    dockLive_ = new LiveView(session_, true);
    dockLive_->setMinimumHeight(120);
    auto* live =
        dock(QStringLiteral("liveDock"), tr("Live view"), dockLive_, Qt::BottomDockWidgetArea);
    // The Live page draws the same trace, larger: the dock steps aside while it is shown
    // and comes back (if it was open) on the other pages.
    connect(steps_, &QListWidget::currentRowChanged, this, [this, live](int row) {
        const bool livePage =
            row >= 0 && row < pageOrder_.size() && pageOrder_[row] == QLatin1String("live");
        if (livePage && !live->isHidden()) {
            liveDockHidden_ = true;
            live->hide();
        } else if (!livePage && liveDockHidden_) {
            liveDockHidden_ = false;
            live->show();
        }
    });
    splitDockWidget(events, live, Qt::Horizontal);
    resizeDocks({events, live}, {500, 700}, Qt::Horizontal);
    resizeDocks({events}, {170}, Qt::Vertical);

    sessionLabel_ = new QLabel;
    statusBar()->addPermanentWidget(sessionLabel_);
    statusBar()->showMessage(tr("Ready"));
}

void MainWindow::buildMenus() {
    auto* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New session"), QKeySequence::New, this, [this] {
        QString error;
        if (!session_.newSession(&error))
            statusBar()->showMessage(error, 10000);
    });
    file->addAction(tr("&Open session…"), QKeySequence::Open, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open session"), QFileInfo(session_.sessionPath()).absolutePath(),
            tr("Sessions (*.sqlite *.db);;All files (*)"));
        if (!path.isEmpty())
            openSessionFile(path);
    });
    recentMenu_ = file->addMenu(tr("&Recent sessions"));
    file->addSeparator();
    file->addAction(tr("&Import step record (CSV)…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Import a step record"), QString(), tr("CSV files (*.csv);;All files (*)"));
        if (path.isEmpty())
            return;
        showPage(QStringLiteral("identification"));
        identificationPage_->importCsv(path);
    });
    file->addAction(tr("Export selected &run…"), this, [this] {
        showPage(QStringLiteral("session"));
        if (sessionPage_->selectedRun() < 0)
            statusBar()->showMessage(tr("Select a run on the Session page first"), 8000);
    });
    file->addAction(tr("Export &session…"), this, &MainWindow::exportSessionFolder);
    file->addAction(tr("Export &plot…"), QKeySequence(Qt::CTRL | Qt::Key_P), this,
                    &MainWindow::exportCurrentPlot);
    file->addAction(tr("Session &report (PDF)…"), this, &MainWindow::writeReport);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    auto* device = menuBar()->addMenu(tr("&Device"));
    device->addAction(tr("&Connect"), QKeySequence(Qt::CTRL | Qt::Key_K), this,
                      &MainWindow::connectToDevice);
    device->addAction(tr("&Disconnect"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K), this,
                      [this] { session_.disconnectDevice(); });
    device->addAction(tr("Controller &address"), QKeySequence(Qt::CTRL | Qt::Key_L), this, [this] {
        addressEdit_->setFocus();
        addressEdit_->selectAll();
    });
    device->addSeparator();
    device->addAction(tr("Emergency &stop"), this, [this] { outputPanel_->stopButton()->click(); });

    auto* run = menuBar()->addMenu(tr("&Run"));
    for (const QString& name : pageOrder_)
        if (auto* page = experimentPage(name))
            run->addAction(
                tr("Start %1")
                    .arg(steps_->item(static_cast<int>(pageOrder_.indexOf(name)))->text()),
                this, [this, name, page] {
                    showPage(name);
                    page->start();
                });
    run->addSeparator();
    run->addAction(tr("Cancel every run"), this, [this] { session_.cancelAll(); });

    auto* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* d : findChildren<QDockWidget*>())
        view->addAction(d->toggleViewAction());
    view->addSeparator();
    for (const QString& name : pageOrder_)
        view->addAction(steps_->item(static_cast<int>(pageOrder_.indexOf(name)))->text(), this,
                        [this, name] { showPage(name); });

    auto* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About PiezoDesk"), this, [this] {
        session_.log(
            tr("PiezoDesk %1 — operator application for nanoscale piezo actuators; user guide: "
               "docs/user-guide.md")
                .arg(QStringLiteral(PIEZODESK_VERSION)));
    });
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    for (const QString& p : Settings::instance().recentSessions())
        recentMenu_->addAction(QFileInfo(p).fileName(), this, [this, p] { openSessionFile(p); })
            ->setToolTip(p);
    recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

void MainWindow::openSessionFile(const QString& path) {
    QString error;
    if (!session_.openSession(path, &error))
        statusBar()->showMessage(error, 10000);
}

void MainWindow::updateTitle() {
    const QString path = session_.sessionPath();
    setWindowTitle(path.isEmpty() ? tr("PiezoDesk")
                                  : tr("%1 — PiezoDesk").arg(QFileInfo(path).fileName()));
    sessionLabel_->setText(tr("session: %1").arg(QFileInfo(path).fileName()));
    sessionLabel_->setToolTip(path);
}

void MainWindow::openTuning(int channel) {
    session_.setChannel(channel);
    tuningPage_->useActiveModel();
    showPage(QStringLiteral("tuning"));
}

ExperimentPage* MainWindow::experimentPage(const QString& kind) const {
    return qobject_cast<ExperimentPage*>(page(kind));
}

QStringList MainWindow::pageNames() const {
    return pageOrder_;
}

QWidget* MainWindow::page(const QString& name) const {
    const auto it = pageByName_.find(name);
    return it == pageByName_.end() ? nullptr : it->second;
}

bool MainWindow::showPage(const QString& name) {
    const int i = static_cast<int>(pageOrder_.indexOf(name));
    if (i < 0)
        return false;
    steps_->setCurrentRow(i);
    return true;
}

void MainWindow::connectToDevice() {
    Settings::instance().setLastAddress(addressEdit_->text().trimmed());
    QString error;
    if (!session_.connectTo(addressEdit_->text(), &error))
        statusBar()->showMessage(error, 10000);
}

void MainWindow::onEvent(const session::Event& e) {
    // Level colours that read on the desktop's light and dark palettes alike; plain
    // information in the palette's own text colour.
    const bool dark = eventLog_->palette().color(QPalette::Base).lightness() < 128;
    const QString color = e.level == session::Event::Level::Error
                              ? (dark ? QStringLiteral("#ff6b6b") : QStringLiteral("#b71c1c"))
                          : e.level == session::Event::Level::Warning
                              ? (dark ? QStringLiteral("#f0b429") : QStringLiteral("#9a6700"))
                              : eventLog_->palette().color(QPalette::Text).name();
    const QString time = dark ? QStringLiteral("#9a9a9a") : QStringLiteral("#777");
    eventLog_->appendHtml(
        QStringLiteral("<span style='color:%4'>%1</span> <span style='color:%2'>%3</span>")
            .arg(e.when.toString(QStringLiteral("HH:mm:ss")), color, e.text.toHtmlEscaped(), time));
    if (e.level != session::Event::Level::Info)
        statusBar()->showMessage(e.text, 8000);
}

void MainWindow::onStateChanged(device::DeviceClient::State s) {
    QString color, text;
    switch (s) {
        case device::DeviceClient::State::Disconnected:
            color = QStringLiteral("#b0b0b0");
            text = tr("Disconnected");
            connectButton_->setText(tr("Connect"));
            break;
        case device::DeviceClient::State::Connecting:
            color = QStringLiteral("#e0a020");
            text = tr("Connecting…");
            connectButton_->setText(tr("Cancel"));
            break;
        case device::DeviceClient::State::Reconnecting:
            color = QStringLiteral("#d04040");
            text = tr("Link lost: reconnecting…");
            connectButton_->setText(tr("Cancel"));
            break;
        case device::DeviceClient::State::Connected:
            color = QStringLiteral("#2ca02c");
            // The model field of *IDN? in the bar; all four fields in the tooltip.
            text = tr("Connected: %1").arg(session_.identity().section(QLatin1Char(','), 1, 1));
            linkText_->setToolTip(session_.identity());
            connectButton_->setText(tr("Disconnect"));
            break;
    }
    linkLamp_->setStyleSheet(QStringLiteral("background:%1; border-radius:7px;").arg(color));
    linkText_->setText(text);
    const bool live = s == device::DeviceClient::State::Connected;
    if (!live)
        controlText_->clear();
}

void MainWindow::exportCurrentPlot() {
    QWidget* current = pages_->currentWidget();
    QwtPlot* plot = current->findChild<QwtPlot*>(QStringLiteral("resultPlot"));
    if (current == page(QStringLiteral("live")))
        plot = liveView_->plot();
    // Pages with plot tabs: the plot on show.
    for (QwtPlot* p : current->findChildren<QwtPlot*>())
        if (!plot && p->isVisible())
            plot = p;
    if (!plot) {
        statusBar()->showMessage(tr("This page has no plot to export"), 8000);
        return;
    }
    exportPlotAs(plot);
}

void MainWindow::exportPlotAs(QwtPlot* plot) {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export plot"), QStringLiteral("plot.png"),
                                     tr("PNG (*.png);;SVG (*.svg);;PDF (*.pdf)"));
    if (path.isEmpty())
        return;
    bool ok = false;
    const QString size =
        QInputDialog::getText(this, tr("Plot size"), tr("Width x height in mm (96 dpi):"),
                              QLineEdit::Normal, QStringLiteral("200 x 120"), &ok);
    if (!ok)
        return;
    const QStringList parts = size.split(QLatin1Char('x'));
    const double w = parts.value(0).trimmed().toDouble();
    const double h = parts.value(1).trimmed().toDouble();
    QString error;
    if (exportPlot(plot, path, w, h, &error))
        session_.log(tr("plot written to %1 (%2 x %3 mm)").arg(path).arg(w).arg(h));
    else
        session_.log(error, session::Event::Level::Error);
}

void MainWindow::writeReport() {
    if (!session_.store())
        return;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Session report"),
        QFileInfo(session_.sessionPath()).absolutePath() + QLatin1Char('/') +
            QFileInfo(session_.sessionPath()).completeBaseName() + QStringLiteral("-report.pdf"),
        tr("PDF (*.pdf)"));
    if (path.isEmpty())
        return;
    QString error;
    int pages = 0;
    if (writeSessionReport(*session_.store(), path, &error, &pages))
        session_.log(tr("report written to %1 (%2 pages)").arg(path).arg(pages));
    else
        session_.log(error, session::Event::Level::Error);
}

void MainWindow::exportSessionFolder() {
    if (!session_.store())
        return;
    const QString folder =
        QFileDialog::getExistingDirectory(this, tr("Export the session into a folder"));
    if (folder.isEmpty())
        return;
    QStringList written;
    QString error;
    if (store::exportSession(*session_.store(), folder, &written, &error))
        session_.log(tr("session exported: %1 files in %2").arg(written.size()).arg(folder));
    else
        session_.log(error, session::Event::Level::Error);
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape && event->modifiers() == Qt::NoModifier &&
        outputPanel_->stopButton()->isEnabled()) {
        outputPanel_->stopButton()->click();
        event->accept();
        return;
    }
    QMainWindow::keyPressEvent(event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (session_.anyExperimentRunning() && !closing_) {
        // The only dialog of the window: closing would cancel a run.
        const auto answer =
            QMessageBox::question(this, tr("An experiment is running"),
                                  tr("Closing the window cancels the running experiment; its "
                                     "channel goes to 0 V in open loop and "
                                     "the data measured so far is kept. Close anyway?"));
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
        closing_ = true;
        session_.cancelAll();
        // The window closes when the cancelled runs have ended (their channels made safe,
        // experimentEnded), or after 3 s whatever the link does.
        QTimer::singleShot(3000, this, [this] {
            closeConfirmed_ = true;
            close();
        });
        event->ignore();
        return;
    }
    if (closing_ && !closeConfirmed_ && session_.anyExperimentRunning()) {
        event->ignore();
        return;
    }
    Settings::instance().setValue(Settings::kWindowGeometry, saveGeometry());
    // The layout the operator chose: the live dock as it is on the other pages.
    if (auto* live = findChild<QDockWidget*>(QStringLiteral("liveDock")); live && liveDockHidden_)
        live->show();
    Settings::instance().setValue(Settings::kWindowState, saveState());
    Settings::instance().sync();
    event->accept();
}

}  // namespace piezo::ui

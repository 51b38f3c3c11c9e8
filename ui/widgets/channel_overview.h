#pragma once
// All twelve channels (M1..M4 x X, Y, Z) at a glance: live displacement, output voltage,
// mode (open or closed loop) and a lamp while a sequence runs; clicking a row selects the
// channel everywhere.
#include <QWidget>

class QTableWidget;

namespace piezo::session {
class AppSession;
}

namespace piezo::ui {

class ChannelOverview : public QWidget {
    Q_OBJECT
public:
    explicit ChannelOverview(session::AppSession& session, QWidget* parent = nullptr);
    QTableWidget* table() const { return table_; }

private:
    void refresh();
    void selectCurrent();
    session::AppSession& session_;
    QTableWidget* table_ = nullptr;
};

}  // namespace piezo::ui

#pragma once
// The result panel of a run, drawn from what core computed: the result JSON, the stored or
// recorded samples, and (while the run's experiment object exists) its typed data. Used by
// the experiment pages (the run just done) and the session page (any stored run), so a
// stored run looks exactly as it did when it ended.
//   init        zero position, std, drift; the samples with the mean
//   sweep       y against u, ascending and descending branches (Fig. 5), eq. (2)'s fit,
//               R^2, hysteresis; the residuals
//   step        the response with the step instant, the settling band and time
//   verify      targets against measured (eqs. 8-9) as a table, the errors plotted
//   closed-loop reference, measured and predicted; the tracking figures side by side
//   identify    the TABLE I text and the step it was fitted on
#include "store/records.h"

#include <QJsonObject>
#include <QWidget>

#include <vector>

class QLabel;
class QTableWidget;
class QwtPlot;

namespace piezo::experiment {
class Experiment;
}

namespace piezo::ui {

class ResultView : public QWidget {
    Q_OBJECT
public:
    explicit ResultView(QWidget* parent = nullptr);

    void clear(const QString& message = {});
    /// `experiment` may be null (a stored run); samples are the run's own.
    void show(const QString& kind, const QJsonObject& result,
              const std::vector<store::SampleRecord>& samples,
              const experiment::Experiment* experiment = nullptr);

    QLabel* summary() const { return summary_; }
    QwtPlot* mainPlot() const { return main_; }
    QwtPlot* secondPlot() const { return second_; }
    QTableWidget* table() const { return table_; }

private:
    void showInit(const QJsonObject& r, const std::vector<store::SampleRecord>& samples);
    void showSweep(const QJsonObject& r, const experiment::Experiment* e);
    void showStep(const QJsonObject& r, const std::vector<store::SampleRecord>& samples);
    void showVerify(const QJsonObject& r);
    void showClosedLoop(const QJsonObject& r, const std::vector<store::SampleRecord>& samples,
                        const experiment::Experiment* e);
    void showIdentify(const QJsonObject& r, const std::vector<store::SampleRecord>& samples);
    void resetPlot(QwtPlot* plot, const QString& x, const QString& y, const QString& xu,
                   const QString& yu);

    QLabel* summary_ = nullptr;
    QwtPlot* main_ = nullptr;
    QwtPlot* second_ = nullptr;
    QTableWidget* table_ = nullptr;
};

}  // namespace piezo::ui

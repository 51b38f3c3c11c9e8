#pragma once
// Import of step-test data recorded by other tools: a CSV with the columns `piezoctl
// identify` reads (t, u, y by default; read with data::readCsvColumns, the project's one
// CSV reader), stored as a completed run so that it can be identified, compared and
// exported like a recorded one.
#include "store/session_store.h"

#include <optional>

namespace piezo::store {

// Which columns hold the data, and in which units u and y are.
struct StepImportOptions {
    QString tColumn = QStringLiteral("t");  ///< seconds
    QString uColumn = QStringLiteral("u");
    QString yColumn = QStringLiteral("y");
    std::optional<double> ts;  ///< sample time; when set there is no time column (t = k ts)

    // The paper's tables give u as DAC codes and y as sensor counts; other tools give
    // volts and nanometres. Derived columns are filled only where the conversion is exact
    // (code -> volts always; counts -> nm when the channel's nm_per_count is known).
    enum class Input { Volts, DacCode };
    enum class Output { Nanometres, Counts };
    Input input = Input::Volts;
    Output output = Output::Nanometres;

    /// With t, u, y absent from the header, take a PiezoDesk export's t_s, dac_code (in
    /// DAC codes) and counts (in counts), as `piezoctl identify` does.
    bool readExport = false;

    int channel = 1;
    QString type = QStringLiteral("step");  ///< the run type
    QString deviceIdn;                      ///< what recorded it, when known
};

// Reads `csvPath` and stores it as a new completed run (result: samples, imported: true);
// returns its id. Identification reads it when u is in DAC codes and y in counts. On a bad file
// nothing is stored and *error is one line naming the file, the line and the column
// ("step.csv:17: column 'u' (2nd): 'abc' is not a number").
std::optional<qint64> importStepCsv(SessionStore& store, const QString& csvPath,
                                    const StepImportOptions& options = {},
                                    QString* error = nullptr);

}  // namespace piezo::store

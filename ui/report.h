#pragma once
// The session report: one PDF with the device identity and date, then per channel the
// initialization, the sweep fit with its figure, the step test, verification, closed-loop
// tests and identification, each section on its own page, drawn by the same result panels
// the window shows. `piezodesk --report SESSION --out report.pdf` writes it without a
// window.
#include <QString>

namespace piezo::store {
class SessionStore;
}

namespace piezo::ui {

/// Writes the report of every completed run of `store`; false and *error (naming the file)
/// when it cannot. *pages receives the number of pages written.
bool writeSessionReport(store::SessionStore& store, const QString& pdfPath, QString* error,
                        int* pages = nullptr);

}  // namespace piezo::ui

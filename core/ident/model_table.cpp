#include "ident/model_table.h"

#include "ident/table_io.h"
#include "math/enum_names.h"

#include <QCoreApplication>
#include <QString>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>

namespace piezo::ident {

namespace {
// The recommendation's sentences, translated (lupdate reads this file).
struct TableText {
    Q_DECLARE_TR_FUNCTIONS(piezo::ident::ModelTable)
};
}  // namespace

std::vector<Structure> paperStructures() {
    return {{1, 0, false}, {2, 0, false}, {2, 1, false}, {3, 0, false}, {3, 0, true},
            {3, 1, false}, {3, 1, true},  {3, 2, false}, {3, 2, true}};
}

std::vector<Structure> allStructures(int maxPoles) {
    std::vector<Structure> out;
    for (int np = 1; np <= maxPoles; ++np)
        for (int nz = 0; nz < np; ++nz)
            for (bool d : {false, true})
                out.push_back({np, nz, d});
    return out;
}

namespace {

std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos)
        return {};
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool parseSmallInt(const std::string& s, int* v) {
    if (s.empty() || s.size() > 2)
        return false;
    for (char c : s)
        if (c < '0' || c > '9')
            return false;
    *v = std::stoi(s);
    return true;
}

}  // namespace

std::optional<std::vector<Structure>> parseStructures(const std::string& text, std::string* error) {
    std::string dummy;
    std::string& err = error ? *error : dummy;
    const std::string t = trimmed(text);
    if (t == "paper")
        return paperStructures();
    if (t == "all")
        return allStructures(4);
    if (t.empty()) {
        err = "The structure list is empty; use paper, all or a list like 2:1,3:2:d.";
        return std::nullopt;
    }
    std::vector<Structure> out;
    std::size_t start = 0;
    while (start <= t.size()) {
        const auto comma = t.find(',', start);
        const std::string item = trimmed(
            t.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        std::vector<std::string> parts;
        std::size_t p = 0;
        while (true) {
            const auto colon = item.find(':', p);
            parts.push_back(
                item.substr(p, colon == std::string::npos ? std::string::npos : colon - p));
            if (colon == std::string::npos)
                break;
            p = colon + 1;
        }
        Structure s;
        const bool shapeOk = (parts.size() == 2 || (parts.size() == 3 && parts[2] == "d")) &&
                             parseSmallInt(parts[0], &s.poles) && parseSmallInt(parts[1], &s.zeros);
        if (!shapeOk) {
            err = "The structure '" + item +
                  "' is not poles:zeros or poles:zeros:d (for example 2:1 or 3:2:d).";
            return std::nullopt;
        }
        s.delay = parts.size() == 3;
        if (s.poles < 1 || s.poles > 6 || s.zeros >= s.poles) {
            err = "The structure '" + item +
                  "' is not supported: 1 to 6 poles and fewer zeros than poles.";
            return std::nullopt;
        }
        if (std::find(out.begin(), out.end(), s) != out.end()) {
            err = "The structure '" + item + "' is listed twice.";
            return std::nullopt;
        }
        out.push_back(s);
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    return out;
}

constexpr math::EnumName<Criterion> kCriterionNames[] = {
    {Criterion::Aic, "AIC"},
    {Criterion::Aicc, "AICc"},
    {Criterion::Bic, "BIC"},
    {Criterion::Fpe, "FPE"},
};

const char* criterionName(Criterion c) {
    return math::nameOf(kCriterionNames, c);
}

std::optional<Criterion> parseCriterion(const std::string& name) {
    return math::valueOf(kCriterionNames, name);
}

double criterionValue(const FitFigures& f, Criterion c) {
    switch (c) {
        case Criterion::Aic:
            return f.aic;
        case Criterion::Aicc:
            return f.aicc;
        case Criterion::Bic:
            return f.bic;
        case Criterion::Fpe:
            return f.fpe;
    }
    return f.aicc;
}

void orderTable(ModelTable* t) {
    const int n = static_cast<int>(t->models.size());
    const bool useValidation = static_cast<int>(t->validation.size()) == n && n > 0;
    auto figures = [&](int i) -> const FitFigures& {
        return useValidation ? t->validation[static_cast<std::size_t>(i)]
                             : t->models[static_cast<std::size_t>(i)].figures;
    };
    t->byFit.resize(static_cast<std::size_t>(n));
    std::iota(t->byFit.begin(), t->byFit.end(), 0);
    // Ties keep the table's order, so the ranking is reproducible.
    std::stable_sort(t->byFit.begin(), t->byFit.end(),
                     [&](int a, int b) { return figures(a).fitPercent > figures(b).fitPercent; });
    t->byCriterion = t->byFit;
    std::stable_sort(t->byCriterion.begin(), t->byCriterion.end(), [&](int a, int b) {
        return criterionValue(figures(a), t->criterion) < criterionValue(figures(b), t->criterion);
    });
}

void rankTable(ModelTable* t, double marginPercent) {
    const int n = static_cast<int>(t->models.size());
    const bool useValidation = static_cast<int>(t->validation.size()) == n && n > 0;
    auto figures = [&](int i) -> const FitFigures& {
        return useValidation ? t->validation[static_cast<std::size_t>(i)]
                             : t->models[static_cast<std::size_t>(i)].figures;
    };
    orderTable(t);
    t->recommended = -1;
    t->reason.clear();
    // Recommendable: stable, and an estimated initial state (if any) inside the record.
    auto candidate = [&](int i) {
        const auto& m = t->models[static_cast<std::size_t>(i)];
        return m.stable && !m.startBeyondRecord;
    };
    int beyond = 0;
    for (const auto& m : t->models)
        beyond += m.stable && m.startBeyondRecord ? 1 : 0;
    auto notConsidered = [beyond] {
        return beyond == 0  ? QString()
               : beyond > 1 ? TableText::tr(
                                  "%1 models whose estimated initial state leaves the record "
                                  "(it cancels the level) were not considered.")
                                  .arg(beyond)
                            : TableText::tr(
                                  "1 model whose estimated initial state leaves the record (it "
                                  "cancels the level) was not considered.");
    };
    int best = -1;
    for (int i : t->byFit)
        if (candidate(i)) {
            best = i;
            break;
        }
    if (best < 0) {
        QString reason =
            n ? TableText::tr("No identified model is stable, so none is recommended.") : QString();
        if (beyond)
            reason = TableText::tr(
                         "No stable model has its initial state inside the record, so "
                         "none is recommended.") +
                     QStringLiteral(" ") + notConsidered();
        t->reason = reason.toStdString();
        return;
    }
    const double bestFit = figures(best).fitPercent;
    // Simplicity is the number of parameters, then the order: the paper preferred the
    // second-order model as "much easier to implement" than any third-order one.
    int pick = best;
    for (int i = 0; i < n; ++i) {
        const auto& m = t->models[static_cast<std::size_t>(i)];
        if (!candidate(i) || figures(i).fitPercent < bestFit - marginPercent)
            continue;
        const auto& p = t->models[static_cast<std::size_t>(pick)];
        const auto key = [&](const IdentifiedModel& x) {
            return std::make_pair(x.structure.parameterCount(), x.structure.poles);
        };
        if (key(m) < key(p) ||
            (key(m) == key(p) && figures(i).fitPercent > figures(pick).fitPercent))
            pick = i;
    }
    t->recommended = pick;
    const auto& bm = t->models[static_cast<std::size_t>(best)];
    const auto& pm = t->models[static_cast<std::size_t>(pick)];
    const QString margin = QString::fromStdString(formatFixed(marginPercent, 1));
    auto label = [](const IdentifiedModel& m) {
        return QString::fromStdString(m.structure.label());
    };
    auto fit = [](double v) { return percentQText(v); };
    // In the window's language (the reason is shown as it is, and kept with the table).
    QString reason;
    if (pick == best)
        reason =
            (useValidation ? TableText::tr("%1 has the best fit on the validation data (%2%) and "
                                           "no simpler stable model comes within %3 points of it.")
                           : TableText::tr("%1 has the best fit (%2%) and no simpler stable model "
                                           "comes within %3 points of it."))
                .arg(label(pm), fit(bestFit), margin);
    else
        reason =
            (useValidation ? TableText::tr("%1 fits the validation data %2%, within %3 points of "
                                           "the best, %4 (%5%), with %6 parameters instead of %7.")
                           : TableText::tr("%1 fits %2%, within %3 points of the best, %4 (%5%), "
                                           "with %6 parameters instead of %7."))
                .arg(label(pm), fit(figures(pick).fitPercent), margin, label(bm), fit(bestFit))
                .arg(pm.structure.parameterCount())
                .arg(bm.structure.parameterCount());
    if (!pm.minimumPhase)
        reason += QStringLiteral(" ") +
                  TableText::tr(
                      "It is non-minimum-phase (a right-half-plane zero): expect an initial "
                      "undershoot and keep the loop gain moderate.");
    int unstable = 0;
    for (const auto& m : t->models)
        unstable += m.stable ? 0 : 1;
    if (unstable)
        reason += QStringLiteral(" ") + (unstable > 1 ? TableText::tr("%1 unstable models were not "
                                                                      "considered.")
                                                      : TableText::tr("%1 unstable model was not "
                                                                      "considered."))
                                            .arg(unstable);
    if (beyond)
        reason += QStringLiteral(" ") + notConsidered();
    t->reason = reason.toStdString();
}

ModelTable identifyTable(const IdentData& data, const std::vector<Structure>& structures,
                         const TableOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    ModelTable table;
    table.samples = static_cast<int>(data.y.size());
    table.ts = data.ts;
    table.criterion = options.criterion;
    const int total = static_cast<int>(structures.size());
    // Reject unusable data once, up front, with the largest structure's parameter count.
    for (const auto& s : structures) {
        const int d =
            s.parameterCount() + (options.estimation.offset == OffsetMode::Estimate ? 1 : 0);
        if (table.samples < d + 2)
            throw std::invalid_argument(std::to_string(table.samples) +
                                        " samples are too few for the " + std::to_string(d) +
                                        " parameters of structure " + s.spec());
    }
    std::vector<std::optional<IdentifiedModel>> results(static_cast<std::size_t>(total));
    // Costly structures (delays, more parameters) start first, so that no worker is left
    // with a long one at the end while the others idle.
    std::vector<int> order(static_cast<std::size_t>(total));
    std::iota(order.begin(), order.end(), 0);
    auto cost = [&](int i) {
        const Structure& s = structures[static_cast<std::size_t>(i)];
        return s.parameterCount() + (s.delay ? 4 : 0);
    };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost(a) > cost(b); });
    // The table's criterion also chooses the initial condition under Auto; threads left
    // over when there are fewer structures than threads refine the starts of each one.
    int threads = options.threads > 0 ? options.threads
                                      : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::max(threads, 1);
    EstimationOptions estimation = options.estimation;
    estimation.criterion = options.criterion;
    if (estimation.threads <= 1)
        estimation.threads = std::max(1, threads / std::max(1, total));
    std::atomic<int> next{0};
    std::atomic<bool> cancelled{false};
    std::mutex progressMutex;
    std::exception_ptr failure;
    int done = 0;
    auto worker = [&]() {
        while (true) {
            const int slot = next.fetch_add(1);
            if (slot >= total || cancelled.load())
                return;
            const int i = order[static_cast<std::size_t>(slot)];
            try {
                results[static_cast<std::size_t>(i)] =
                    estimate(data, structures[static_cast<std::size_t>(i)], estimation);
            } catch (const Cancelled&) {
                cancelled = true;
                return;
            } catch (...) {
                std::lock_guard<std::mutex> lock(progressMutex);
                if (!failure)
                    failure = std::current_exception();
                cancelled = true;
                return;
            }
            std::lock_guard<std::mutex> lock(progressMutex);
            ++done;
            if (options.progress)
                options.progress(done, total, structures[static_cast<std::size_t>(i)]);
        }
    };
    threads = std::clamp(threads, 1, std::max(1, total));
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i)
        pool.emplace_back(worker);
    worker();
    for (auto& th : pool)
        th.join();
    if (failure)
        std::rethrow_exception(failure);
    table.cancelled =
        cancelled.load() || (options.estimation.cancel && options.estimation.cancel->load());
    for (auto& r : results)
        if (r)
            table.models.push_back(std::move(*r));
    if (static_cast<int>(table.models.size()) < total)
        table.cancelled = true;
    rankTable(&table, options.marginPercent);
    table.wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return table;
}

void validateTable(ModelTable* table, const IdentData& validationData, double marginPercent,
                   ValidationOffset mode) {
    table->validation.clear();
    for (const auto& m : table->models)
        table->validation.push_back(validate(m, validationData, mode));
    rankTable(table, marginPercent);
}

}  // namespace piezo::ident

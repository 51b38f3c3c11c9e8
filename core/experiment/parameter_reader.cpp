// The Reader of catalog_detail.h (values into typed fields, a sentence naming the key
// otherwise) and the readers of the parameter parts a kind's table does not bind to a
// field (a closed loop's reference path and model).
#include "experiment/catalog_detail.h"

#include "control/reference_shaper.h"
#include "ident/table_io.h"

#include <QFileInfo>

#include <string>
#include <utility>

namespace piezo::experiment {

bool Reader::checkKeys() {
    for (auto it = values_.begin(); it != values_.end(); ++it) {
        if (spec_.find(it.key()))
            continue;
        QStringList keys;
        for (const auto& p : spec_.parameters)
            keys << p.key;
        return fail(tr("'%1' is not a parameter of %2 (%3)")
                        .arg(it.key(), spec_.kind, keys.join(QStringLiteral(", "))));
    }
    return true;
}

bool Reader::has(const QString& key) const {
    return values_.contains(key) && !values_.value(key).toString().trimmed().isEmpty();
}

QString Reader::text(const QString& key) const {
    if (has(key))
        return values_.value(key).toString().trimmed();
    return spec_.find(key) ? spec_.find(key)->defaultValue.toString() : QString();
}

bool Reader::number(const QString& key, double* out) {
    if (!has(key))
        return true;
    bool ok = false;
    const double v = values_.value(key).toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return fail(tr("%1 must be a number, not '%2'").arg(key, values_.value(key).toString()));
    *out = v;
    return true;
}

bool Reader::optionalNumber(const QString& key, std::optional<double>* out) {
    if (!has(key))
        return true;
    double v = 0;
    if (!number(key, &v))
        return false;
    *out = v;
    return true;
}

bool Reader::integer(const QString& key, int* out) {
    double v = *out;
    if (!number(key, &v))
        return false;
    if (v != std::floor(v) || std::abs(v) > 2e9)
        return fail(
            tr("%1 must be a whole number, not '%2'").arg(key, values_.value(key).toString()));
    *out = static_cast<int>(v);
    return true;
}

bool Reader::list(const QString& key, std::vector<double>* out) {
    if (!has(key))
        return true;
    out->clear();
    for (const auto& part : text(key).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double v = part.trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(v))
            return fail(tr("%1: '%2' is not a number").arg(key, part.trimmed()));
        out->push_back(v);
    }
    return true;
}

bool Reader::fail(const QString& why) {
    if (error_)
        *error_ = why;
    return false;
}

bool readReferencePath(Reader& r, control::ReferenceFilter* f) {
    const QString sp = QStringLiteral("setpoint-filter"), ff = QStringLiteral("feedforward-filter"),
                  im = QStringLiteral("impulses");
    if (!r.has(sp) && !r.has(ff) && !r.has(im))
        return true;
    if (!r.has(sp) || !r.has(ff))
        return r.fail(tr("%1: a reference path needs both %2 and %3 (as piezoctl tune --method "
                         "2dof writes them)")
                          .arg(r.has(sp) ? ff : sp, sp, ff));
    std::string why;
    for (auto [key, part] : {std::pair{sp, &f->setpoint}, std::pair{ff, &f->feedforward}}) {
        const auto g = control::parseReferenceFilterPart(r.text(key).toStdString(), &why);
        if (!g)
            return r.fail(tr("%1: %2").arg(key, QString::fromStdString(why)));
        *part = *g;
    }
    const auto impulses = control::parseShaperImpulses(r.text(im).toStdString(), &why);
    if (!impulses)
        return r.fail(tr("%1: %2").arg(im, QString::fromStdString(why)));
    f->impulses = *impulses;
    return true;
}

bool readModel(const QString& argument, ClosedLoopParams* p, QString* error) {
    std::string why;
    const auto g = ident::modelFromArgument(argument.toStdString(), &why);
    if (!g) {
        *error = tr("model: %1").arg(QString::fromStdString(why));
        return false;
    }
    p->model = *g;
    const ident::Structure s{g->poles(), g->zeros(), g->delay > 0};
    p->modelSource =
        QFileInfo(argument).isFile()
            ? QStringLiteral("%1 (%2)").arg(argument, QString::fromStdString(s.label()))
            : tr("G(s) = %1").arg(QString::fromStdString(g->toString()));
    return true;
}

}  // namespace piezo::experiment

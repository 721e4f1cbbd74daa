#include "BrushPresetJson.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace ug::core {

namespace {

QString tr(const char* s)
{
    // The project file's messages, whose context they were written in.
    return QCoreApplication::translate("ug::core::ProjectStore", s);
}

struct BrushField
{
    const char* key;
    double sim::brush::BrushPreset::*real;
    int sim::brush::BrushPreset::*integer;
    bool sim::brush::BrushPreset::*flag;
};
using BP = sim::brush::BrushPreset;
const BrushField kBrushFields[] = {
    {"length_mm", &BP::lengthMm, nullptr, nullptr},
    {"width_mm", &BP::widthMm, nullptr, nullptr},
    {"thickness_mm", &BP::thicknessMm, nullptr, nullptr},
    {"taper", &BP::taper, nullptr, nullptr},
    {"tip_shape", &BP::tipShape, nullptr, nullptr},
    {"chisel", &BP::chisel, nullptr, nullptr},
    {"stiffness", &BP::stiffness, nullptr, nullptr},
    {"flat_stiffness", &BP::flatStiffness, nullptr, nullptr},
    {"rest_curve", &BP::restCurve, nullptr, nullptr},
    {"friction", &BP::friction, nullptr, nullptr},
    {"friction_anisotropy", &BP::frictionAnisotropy, nullptr, nullptr},
    {"splay", &BP::splay, nullptr, nullptr},
    {"press_depth", &BP::pressDepth, nullptr, nullptr},
    {"capacity", &BP::capacity, nullptr, nullptr},
    {"streaks", &BP::streaks, nullptr, nullptr},
    {"bristles", nullptr, &BP::bristles, nullptr},
    {"segments", nullptr, &BP::segments, nullptr},
    {"rigid", nullptr, nullptr, &BP::rigid},
};

} // namespace

QString brushPresetsToJson(const std::vector<sim::brush::BrushPreset>& presets)
{
    QJsonArray a;
    for (const BP& p : presets) {
        QJsonObject o;
        o.insert(QStringLiteral("name"), QString::fromStdString(p.name));
        for (const BrushField& f : kBrushFields) {
            const QString key = QString::fromLatin1(f.key);
            if (f.real)
                o.insert(key, p.*f.real);
            else if (f.integer)
                o.insert(key, p.*f.integer);
            else
                o.insert(key, p.*f.flag);
        }
        a.append(o);
    }
    return QString::fromUtf8(QJsonDocument(a).toJson(QJsonDocument::Compact));
}

// Every field must be there with its type; values as BrushPreset::validate() wants them.
bool brushPresetsFromJson(const QString& text, std::vector<sim::brush::BrushPreset>& out, QString* why)
{
    QJsonParseError err;
    const QJsonDocument d = QJsonDocument::fromJson(text.toUtf8(), &err);
    if (err.error != QJsonParseError::NoError || !d.isArray()) {
        *why = err.error != QJsonParseError::NoError ? tr("is not valid JSON (%1)").arg(err.errorString())
                                                    : tr("is not a JSON array");
        return false;
    }
    const QJsonArray a = d.array();
    if (a.size() > kMaxBrushPresets) {
        *why = tr("has %1 presets, at most %2").arg(a.size()).arg(kMaxBrushPresets);
        return false;
    }
    out.clear();
    for (qsizetype i = 0; i < a.size(); ++i) {
        if (!a[i].isObject()) {
            *why = tr("preset %1 is not an object").arg(i + 1);
            return false;
        }
        const QJsonObject o = a[i].toObject();
        BP p;
        if (!o.value(QStringLiteral("name")).isString()) {
            *why = tr("preset %1 has no name").arg(i + 1);
            return false;
        }
        p.name = o.value(QStringLiteral("name")).toString().toStdString();
        for (const BrushField& f : kBrushFields) {
            const QJsonValue v = o.value(QString::fromLatin1(f.key));
            const bool ok = f.flag ? v.isBool() : v.isDouble();
            if (!ok || (f.integer && v.toDouble() != std::floor(v.toDouble()))) {
                *why = tr("preset %1 ('%2'): '%3' is missing or not a %4")
                           .arg(i + 1)
                           .arg(QString::fromStdString(p.name), QString::fromLatin1(f.key),
                                f.flag ? tr("boolean") : (f.integer ? tr("whole number") : tr("number")));
                return false;
            }
            if (f.real)
                p.*f.real = v.toDouble();
            else if (f.integer)
                p.*f.integer = int(std::clamp(v.toDouble(), -1e6, 1e6));
            else
                p.*f.flag = v.toBool();
        }
        try {
            p.validate();
        } catch (const std::invalid_argument& e) {
            *why = tr("preset %1: %2").arg(i + 1).arg(QString::fromStdString(e.what()));
            return false;
        }
        if (sim::brush::BrushPreset::find(out, p.name) >= 0) {
            *why = tr("preset %1: the name '%2' is used twice").arg(i + 1).arg(QString::fromStdString(p.name));
            return false;
        }
        out.push_back(std::move(p));
    }
    return true;
}

} // namespace ug::core

#include "FtirSettings.h"
#include "VariantValue.h"

#include "ContactJson.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace ug::input {

namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("ug::input::FtirSettings", text);
}

// Reads map[key] into *out when it is there: a real number (not text, not a boolean) within
// min..max. Absent leaves the default.
bool readNumber(const QVariantMap& map, const char* key, double min, double max, double* out, QString* error)
{
    const auto it = map.find(QLatin1String(key));
    if (it == map.end())
        return true;
    const double d = it->toDouble();
    if (!isRealNumber(*it) || !std::isfinite(d)) {
        *error = tr("setting '%1' is %2, not a number").arg(QLatin1String(key), writtenValue(*it));
        return false;
    }
    if (d < min || d > max) {
        *error = tr("setting '%1' is %2, outside %3..%4")
                     .arg(QLatin1String(key), writtenValue(*it), QString::number(min), QString::number(max));
        return false;
    }
    *out = d;
    return true;
}

// As readNumber(), for a whole number.
bool readInt(const QVariantMap& map, const char* key, int min, int max, int* out, QString* error)
{
    double d = *out;
    if (!readNumber(map, key, min, max, &d, error))
        return false;
    if (d != std::trunc(d)) {
        *error = tr("setting '%1' is %2, not a whole number")
                     .arg(QLatin1String(key), writtenValue(map.value(QLatin1String(key))));
        return false;
    }
    *out = int(d); // within min..max, so within int
    return true;
}

int editDistance(const QString& a, const QString& b)
{
    QList<int> row(b.size() + 1);
    for (qsizetype j = 0; j <= b.size(); ++j)
        row[j] = int(j);
    for (qsizetype i = 1; i <= a.size(); ++i) {
        int diagonal = row[0];
        row[0] = int(i);
        for (qsizetype j = 1; j <= b.size(); ++j) {
            const int up = row[j];
            const bool same = a.at(i - 1).toCaseFolded() == b.at(j - 1).toCaseFolded();
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// Every key of the map must be one of `known`: a misspelt setting would otherwise keep its
// default without a word. The message names the nearest known key when one is close.
bool checkKnownKeys(const QVariantMap& map, const QStringList& known, QString* error)
{
    for (auto it = map.cbegin(); it != map.cend(); ++it) {
        if (known.contains(it.key()))
            continue;
        QString nearest;
        int best = std::max<int>(2, int(it.key().size()) / 3) + 1;
        for (const QString& k : known) {
            const int d = editDistance(it.key(), k);
            if (d < best) {
                best = d;
                nearest = k;
            }
        }
        *error = nearest.isEmpty() ? tr("unknown setting '%1'").arg(it.key())
                                   : tr("unknown setting '%1' (did you mean '%2'?)").arg(it.key(), nearest);
        return false;
    }
    return true;
}

bool readBool(const QVariantMap& map, const char* key, bool* out, QString* error)
{
    const auto it = map.find(QLatin1String(key));
    if (it == map.end())
        return true;
    if (it->metaType().id() != QMetaType::Bool) {
        *error = tr("setting '%1' is %2, not true or false").arg(QLatin1String(key), writtenValue(*it));
        return false;
    }
    *out = it->toBool();
    return true;
}
} // namespace

QVariantMap FtirSettings::toVariantMap() const
{
    return {
        {QStringLiteral("backgroundLearnFrames"), backgroundLearnFrames},
        {QStringLiteral("backgroundAdaptRate"), backgroundAdaptRate},
        {QStringLiteral("hotPixelFilter"), hotPixelFilter},
        {QStringLiteral("threshold"), threshold},
        {QStringLiteral("minBlobAreaPx"), minBlobAreaPx},
        {QStringLiteral("fullContactLevel"), fullContactLevel},
        {QStringLiteral("confirmFrames"), confirmFrames},
        {QStringLiteral("maxMissingFrames"), maxMissingFrames},
        {QStringLiteral("gatePx"), gatePx},
        {QStringLiteral("velocitySmoothing"), velocitySmoothing},
        {QStringLiteral("opticalFlow"), opticalFlow},
        {QStringLiteral("flowWeight"), flowWeight},
        {QStringLiteral("footprintCellMm"), footprintCellMm},
        {QStringLiteral("tools"), tools.toVariantMap()},
    };
}

bool FtirSettings::fromVariantMap(const QVariantMap& map, FtirSettings* out, QString* error)
{
    FtirSettings s;
    if (!checkKnownKeys(map, s.toVariantMap().keys(), error))
        return false;
    constexpr int kMaxFrames = 100000;
    constexpr double kMaxPx = 1.0e6;
    if (!readInt(map, "backgroundLearnFrames", 0, kMaxFrames, &s.backgroundLearnFrames, error) ||
        !readNumber(map, "backgroundAdaptRate", 0.0, 1.0, &s.backgroundAdaptRate, error) ||
        !readInt(map, "hotPixelFilter", 0, 31, &s.hotPixelFilter, error) ||
        !readInt(map, "threshold", 0, 255, &s.threshold, error) ||
        !readInt(map, "minBlobAreaPx", 0, int(kMaxPx), &s.minBlobAreaPx, error) ||
        !readNumber(map, "fullContactLevel", 1.0, 255.0, &s.fullContactLevel, error) ||
        !readInt(map, "confirmFrames", 1, kMaxFrames, &s.confirmFrames, error) ||
        !readInt(map, "maxMissingFrames", 0, kMaxFrames, &s.maxMissingFrames, error) ||
        !readNumber(map, "gatePx", 0.0, kMaxPx, &s.gatePx, error) ||
        !readNumber(map, "velocitySmoothing", 0.0, 1.0, &s.velocitySmoothing, error) ||
        !readBool(map, "opticalFlow", &s.opticalFlow, error) ||
        !readNumber(map, "flowWeight", 0.0, 1.0, &s.flowWeight, error) ||
        !readNumber(map, "footprintCellMm", ContactJson::kMinFootprintCellMm,
                    ContactJson::kMaxFootprintCellMm, &s.footprintCellMm, error))
        return false;
    // The median filter's aperture is odd; an even one would silently become the next odd.
    if (s.hotPixelFilter >= 2 && s.hotPixelFilter % 2 == 0) {
        *error = tr("setting 'hotPixelFilter' is %1: it must be 0 or 1 (off) or an odd aperture")
                     .arg(s.hotPixelFilter);
        return false;
    }
    const auto tools = map.find(QLatin1String("tools"));
    if (tools != map.end()) {
        if (tools->metaType().id() != QMetaType::QVariantMap) {
            *error = tr("setting 'tools' is %1, not an object").arg(writtenValue(*tools));
            return false;
        }
        const QVariantMap t = tools->toMap();
        if (!checkKnownKeys(t, FootprintThresholds().toVariantMap().keys(), error)) {
            *error = tr("tools: %1").arg(*error);
            return false;
        }
        FootprintThresholds d;
        double ignored = 0.0;
        for (const char* key : {"fingerMaxAreaMm2", "fingerMinRoundness", "tissueMinSoftness",
                                "palmMinRoundness", "minAreaMm2"}) {
            if (!readNumber(t, key, 0.0, 1.0e9, &ignored, error)) {
                *error = tr("tools: %1").arg(*error);
                return false;
            }
        }
        s.tools = FootprintThresholds::fromVariantMap(t); // every value there is a number now
    }
    *out = s;
    return true;
}

} // namespace ug::input

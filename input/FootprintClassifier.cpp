#include "FootprintClassifier.h"

namespace ug::input {

QVariantMap FootprintThresholds::toVariantMap() const
{
    return {
        {QStringLiteral("fingerMaxAreaMm2"), fingerMaxAreaMm2},
        {QStringLiteral("fingerMinRoundness"), fingerMinRoundness},
        {QStringLiteral("tissueMinSoftness"), tissueMinSoftness},
        {QStringLiteral("palmMinRoundness"), palmMinRoundness},
        {QStringLiteral("minAreaMm2"), minAreaMm2},
    };
}

FootprintThresholds FootprintThresholds::fromVariantMap(const QVariantMap& map)
{
    FootprintThresholds t;
    const auto read = [&map](const char* key, double fallback) {
        bool ok = false;
        const double v = map.value(QLatin1String(key)).toDouble(&ok);
        return ok ? v : fallback;
    };
    t.fingerMaxAreaMm2 = read("fingerMaxAreaMm2", t.fingerMaxAreaMm2);
    t.fingerMinRoundness = read("fingerMinRoundness", t.fingerMinRoundness);
    t.tissueMinSoftness = read("tissueMinSoftness", t.tissueMinSoftness);
    t.palmMinRoundness = read("palmMinRoundness", t.palmMinRoundness);
    t.minAreaMm2 = read("minAreaMm2", t.minAreaMm2);
    return t;
}

ToolHint FootprintClassifier::classify(const FootprintFeatures& f) const
{
    const FootprintThresholds& t = m_thresholds;
    if (f.areaMm2 < t.minAreaMm2)
        return ToolHint::Unknown;
    if (f.areaMm2 <= t.fingerMaxAreaMm2)
        return f.roundness >= t.fingerMinRoundness ? ToolHint::Finger : ToolHint::Brush;
    if (f.softness >= t.tissueMinSoftness || f.roundness < t.palmMinRoundness)
        return ToolHint::Tissue;
    return ToolHint::Palm;
}

} // namespace ug::input

#include "FtirSettings.h"

namespace ug::input {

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

FtirSettings FtirSettings::fromVariantMap(const QVariantMap& map)
{
    FtirSettings s;
    const auto num = [&map](const char* key, double fallback) {
        bool ok = false;
        const double v = map.value(QLatin1String(key)).toDouble(&ok);
        return ok ? v : fallback;
    };
    s.backgroundLearnFrames = int(num("backgroundLearnFrames", s.backgroundLearnFrames));
    s.backgroundAdaptRate = num("backgroundAdaptRate", s.backgroundAdaptRate);
    s.hotPixelFilter = int(num("hotPixelFilter", s.hotPixelFilter));
    s.threshold = int(num("threshold", s.threshold));
    s.minBlobAreaPx = int(num("minBlobAreaPx", s.minBlobAreaPx));
    s.fullContactLevel = num("fullContactLevel", s.fullContactLevel);
    s.confirmFrames = int(num("confirmFrames", s.confirmFrames));
    s.maxMissingFrames = int(num("maxMissingFrames", s.maxMissingFrames));
    s.gatePx = num("gatePx", s.gatePx);
    s.velocitySmoothing = num("velocitySmoothing", s.velocitySmoothing);
    if (map.contains(QLatin1String("opticalFlow")))
        s.opticalFlow = map.value(QLatin1String("opticalFlow")).toBool();
    s.flowWeight = num("flowWeight", s.flowWeight);
    s.footprintCellMm = num("footprintCellMm", s.footprintCellMm);
    s.tools = FootprintThresholds::fromVariantMap(map.value(QLatin1String("tools")).toMap());
    return s;
}

} // namespace ug::input

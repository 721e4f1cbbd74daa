#pragma once
// Chooses a tool hint from a footprint's shape, for camera contacts where nothing else says
// what touches the glass: small and round is a finger, small and long a brush, large and soft
// or ragged a tissue, large and firm a palm. The thresholds are settings, with defaults.
#include "Contact.h"
#include "FootprintFeatures.h"

#include <QVariantMap>

namespace ug::input {

struct FootprintThresholds
{
    double fingerMaxAreaMm2 = 450.0;  // about a 24 mm disc
    double fingerMinRoundness = 0.55; // below: a brush stroke's long mark
    double tissueMinSoftness = 0.35;  // large and at least this soft: tissue (a pressed palm is ~0.2)
    double palmMinRoundness = 0.5;    // large, firm but ragged: still tissue
    double minAreaMm2 = 2.0;          // below: a speck, Unknown

    QVariantMap toVariantMap() const;
    static FootprintThresholds fromVariantMap(const QVariantMap& map);
};

class FootprintClassifier
{
public:
    explicit FootprintClassifier(const FootprintThresholds& thresholds = {})
        : m_thresholds(thresholds)
    {
    }
    void setThresholds(const FootprintThresholds& thresholds) { m_thresholds = thresholds; }
    const FootprintThresholds& thresholds() const { return m_thresholds; }

    ToolHint classify(const FootprintFeatures& features) const;

private:
    FootprintThresholds m_thresholds;
};

} // namespace ug::input

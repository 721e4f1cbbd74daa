#pragma once
// The knobs of the FTIR pipeline, with defaults that work for a 640x480 infrared camera
// under a lit acrylic sheet. QSettings-compatible through toVariantMap()/fromVariantMap().
#include "FootprintClassifier.h"

#include <QVariantMap>

namespace ug::input {

struct FtirSettings
{
    // Background model
    int backgroundLearnFrames = 10;     // frames averaged before tracking starts (keep the glass clear)
    double backgroundAdaptRate = 0.01;  // running-average weight, applied outside blobs only
    // Segmentation
    int hotPixelFilter = 3;             // median filter aperture (odd; 0/1 = off)
    int threshold = 30;                 // infrared above background, 0..255
    int minBlobAreaPx = 12;
    double fullContactLevel = 120.0;    // brightness above background that counts as full contact
    // Tracking
    int confirmFrames = 2;              // a new blob must be seen this often before its Down
    int maxMissingFrames = 5;           // occlusion a track survives (about 170 ms at 30 fps)
    double gatePx = 40.0;               // farthest a blob may move between frames, camera pixels
    double velocitySmoothing = 0.6;     // weight of the newest tracked velocity
    // Optical flow (DIS) inside footprints
    bool opticalFlow = true;
    double flowWeight = 0.5;            // share of flow in the reported velocity
    // Output
    double footprintCellMm = 1.0;       // canvas resolution of the footprint masks
    FootprintThresholds tools;

    QVariantMap toVariantMap() const;
    // Strict: a setting that is there must be a real number (a whole one for an int) or a
    // boolean within its range; false with a translated error naming it and its value as
    // written, *settings untouched. A setting that is not there keeps its default; one that is
    // not a setting (a misspelt name) is refused, naming it and the nearest real one.
    static bool fromVariantMap(const QVariantMap& map, FtirSettings* settings, QString* error);
};

} // namespace ug::input

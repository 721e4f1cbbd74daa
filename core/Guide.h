#pragma once
// A keyframed guide: an outline (or the shot's reference image) with position, rotation,
// scale and opacity set at key frames and interpolated between them, drawn on the canvas
// as the target the animator pushes the paint towards.
#include <QByteArray>
#include <QPointF>
#include <QString>

#include <vector>

namespace ug::core {

struct GuideKey
{
    enum class Easing { Linear, Ease, Hold };
    int frame = 0;            // index of the frame in the shot
    QPointF positionMm;       // where the guide's origin sits on the canvas
    double rotationDeg = 0.0;
    double scale = 1.0;
    double opacity = 1.0;
    Easing easing = Easing::Linear; // how it moves on to the next key
    bool operator==(const GuideKey&) const = default;
};

struct Guide
{
    enum class Kind { Outline, Reference };
    QString name;
    Kind kind = Kind::Outline;
    std::vector<QPointF> outline; // mm, relative to the guide's origin; closed polyline
    std::vector<GuideKey> keys;   // sorted by frame, distinct frames
    bool visible = true;
    bool operator==(const Guide&) const = default;

    // The pose at a (possibly fractional) frame: held before the first key and after the last.
    GuideKey evaluate(double frame) const;
    // The outline placed at a pose, in canvas mm.
    std::vector<QPointF> placedOutline(const GuideKey& pose) const;
    // Sets or replaces the key at key.frame.
    void setKey(const GuideKey& key);
    bool removeKey(int frame);
    // Keys follow their drawing when the shot's frames change (keys are frame indices): a frame
    // inserted at `index` moves the keys at and after it one later; a frame removed there takes
    // its key with it (a guide's only key stays, on the frame that took its place, among the
    // `framesLeft`) and moves the later keys one earlier; a frame moved from `from` to `to`
    // takes its key along.
    void frameInserted(int index);
    void frameRemoved(int index, int framesLeft);
    void frameMoved(int from, int to);
    // Empty when valid, else names the first problem.
    QString validate() const;
};

// JSON for the project file: an array of guides. fromJson checks every value.
QByteArray guidesToJson(const std::vector<Guide>& guides);
bool guidesFromJson(const QByteArray& json, std::vector<Guide>& out, QString* error);

} // namespace ug::core

#pragma once
// A synthetic FTIR camera scene with exact ground truth, for the tracker tests and for
// ug_ftir_synth: a static glass background with fixed-pattern glow, sensor noise and hot
// pixels, two fingers that meet (their blobs merge) and part again, a finger that briefly
// drops out and later lifts and lands elsewhere, a finger from which a brush dot splits off,
// and a large, soft, ragged tissue that turns in place.
#include <QJsonObject>
#include <QList>
#include <QPointF>
#include <QString>

#include <opencv2/core.hpp>

namespace ug::input::test {

class SyntheticFtirScene
{
public:
    struct Truth
    {
        QString name;    // "A", "B", "C", "D1", "D2", "T"
        int segment = 0; // increments when a new contact id is expected (a real lift)
        bool visible = false;
        QPointF positionPx;
        QPointF velocityPxPerS;
        double omegaRadPerS = 0.0;
        bool merged = false;   // shares a blob with another contact this frame
        int steadyFrames = 0;  // frames since its velocity last changed
        QString tool;          // "finger", "tissue", "brush"
    };

    explicit SyntheticFtirScene(int width = 320, int height = 240, int frames = 75, double fps = 30.0,
                                quint64 seed = 1);

    int width() const { return m_width; }
    int height() const { return m_height; }
    int frameCount() const { return m_frames; }
    double fps() const { return m_fps; }

    cv::Mat render(int frame) const; // 8-bit gray
    QList<Truth> truth(int frame) const;
    QJsonObject truthJson() const;

    // Writes the video (FFMPEG backend, FFV1 in Matroska: lossless) and returns false with a reason.
    bool writeVideo(const QString& path, QString* error) const;

private:
    void stamp(cv::Mat& f, QPointF centre, double sigma, double peak) const;

    int m_width;
    int m_height;
    int m_frames;
    double m_fps;
    quint64 m_seed;
    cv::Mat m_background;   // CV_32F
    cv::Mat m_tissue;       // CV_32F template, centred
    QPointF m_tissueOffset; // its brightness centroid relative to the centre of rotation
    std::vector<cv::Point> m_hotPixels;
};

} // namespace ug::input::test

#pragma once
// The camera-to-canvas mapping of an FTIR table: a homography fitted from the four canvas
// corners touched in the camera image (or more point pairs), saved in the settings. Without
// a fit it maps the whole camera frame onto the whole canvas.
#include <QCoreApplication>
#include <QJsonObject>
#include <QList>
#include <QPointF>
#include <QSize>
#include <QSizeF>
#include <QVariantMap>

#include <array>

namespace ug::input {

class FtirCalibration
{
    Q_DECLARE_TR_FUNCTIONS(ug::input::FtirCalibration)

public:
    FtirCalibration();
    // The uncalibrated default: camera rectangle -> canvas rectangle.
    FtirCalibration(QSizeF cameraSizePx, QSizeF canvasSizeMm);

    QSizeF cameraSizePx() const { return m_cameraSize; }
    QSizeF canvasSizeMm() const { return m_canvasSize; }
    bool isFitted() const { return m_fitted; }

    // Corners in the camera image where the canvas corners top-left, top-right,
    // bottom-right, bottom-left were touched (cv::getPerspectiveTransform).
    bool fitFourCorners(const std::array<QPointF, 4>& cameraCorners);
    // Four or more pairs, least squares with RANSAC outlier rejection (cv::findHomography).
    bool fit(const QList<QPointF>& cameraPoints, const QList<QPointF>& canvasPointsMm);

    QPointF toCanvas(QPointF cameraPx) const;
    QPointF toCamera(QPointF canvasMm) const;
    // Row-major 3x3, camera px -> canvas mm.
    std::array<double, 9> homography() const { return m_h; }
    std::array<double, 9> inverse() const { return m_inv; }
    // Mean distance (mm) of the fitted points from where the homography puts them.
    double residualMm() const { return m_residualMm; }
    QString errorString() const { return m_error; }

    QVariantMap toVariantMap() const;
    static bool fromVariantMap(const QVariantMap& map, FtirCalibration* calibration, QString* error);
    QJsonObject toJson() const;
    static bool fromJson(const QJsonObject& object, FtirCalibration* calibration, QString* error);
    // Reads a calibration file; origin() is then its path.
    bool loadFile(const QString& path);
    bool saveFile(const QString& path) const;

    // Where the calibration came from (a calibration or settings file), for messages; empty
    // for one made here. Not saved with it.
    QString origin() const { return m_origin; }
    void setOrigin(const QString& origin) { m_origin = origin; }
    // A fit holds for the camera resolution it was made at only: empty when frames of this
    // size may use it, otherwise why not, naming origin() and both resolutions.
    QString checkCamera(QSize frameSize) const;

private:
    bool setHomography(const std::array<double, 9>& h);

    QSizeF m_cameraSize;
    QSizeF m_canvasSize;
    std::array<double, 9> m_h{};
    std::array<double, 9> m_inv{};
    bool m_fitted = false;
    double m_residualMm = 0.0;
    QString m_origin;
    mutable QString m_error; // saveFile() says why it failed too
};

} // namespace ug::input

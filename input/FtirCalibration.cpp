#include "FtirCalibration.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace ug::input {

namespace {
std::array<double, 9> fromMat(const cv::Mat& m)
{
    std::array<double, 9> a{};
    cv::Mat d;
    m.convertTo(d, CV_64F);
    for (int i = 0; i < 9; ++i)
        a[size_t(i)] = d.at<double>(i / 3, i % 3);
    return a;
}

QPointF apply(const std::array<double, 9>& h, QPointF p)
{
    const double w = h[6] * p.x() + h[7] * p.y() + h[8];
    return {(h[0] * p.x() + h[1] * p.y() + h[2]) / w, (h[3] * p.x() + h[4] * p.y() + h[5]) / w};
}
} // namespace

FtirCalibration::FtirCalibration()
    : FtirCalibration(QSizeF(640, 480), QSizeF(640, 480))
{
}

FtirCalibration::FtirCalibration(QSizeF cameraSizePx, QSizeF canvasSizeMm)
    : m_cameraSize(cameraSizePx)
    , m_canvasSize(canvasSizeMm)
{
    const double sx = canvasSizeMm.width() / std::max(1.0, cameraSizePx.width());
    const double sy = canvasSizeMm.height() / std::max(1.0, cameraSizePx.height());
    setHomography({sx, 0, 0, 0, sy, 0, 0, 0, 1});
}

bool FtirCalibration::setHomography(const std::array<double, 9>& h)
{
    cv::Mat m(3, 3, CV_64F);
    for (int i = 0; i < 9; ++i)
        m.at<double>(i / 3, i % 3) = h[size_t(i)];
    const double det = cv::determinant(m);
    for (double v : h) {
        if (!std::isfinite(v)) {
            m_error = tr("the calibration holds a value that is not finite");
            return false;
        }
    }
    if (!std::isfinite(det) || std::abs(det) < 1e-12) {
        m_error = tr("the calibration is degenerate (the points are collinear or coincide)");
        return false;
    }
    m_h = h;
    m_inv = fromMat(m.inv());
    return true;
}

bool FtirCalibration::fitFourCorners(const std::array<QPointF, 4>& c)
{
    const QList<QPointF> canvas = {QPointF(0, 0), QPointF(m_canvasSize.width(), 0),
        QPointF(m_canvasSize.width(), m_canvasSize.height()), QPointF(0, m_canvasSize.height())};
    std::vector<cv::Point2f> src, dst;
    for (int i = 0; i < 4; ++i) {
        src.emplace_back(float(c[size_t(i)].x()), float(c[size_t(i)].y()));
        dst.emplace_back(float(canvas[i].x()), float(canvas[i].y()));
    }
    // Orientation check: the four corners must form a convex quadrilateral in this order.
    if (!cv::isContourConvex(src) || std::abs(cv::contourArea(src)) < 1.0) {
        m_error = tr("the four corners do not form a quadrilateral (touch them in order: top-left, "
                     "top-right, bottom-right, bottom-left)");
        return false;
    }
    const cv::Mat h = cv::getPerspectiveTransform(src, dst);
    if (!setHomography(fromMat(h)))
        return false;
    m_fitted = true;
    m_residualMm = 0.0;
    return true;
}

bool FtirCalibration::fit(const QList<QPointF>& cam, const QList<QPointF>& canvas)
{
    if (cam.size() < 4 || cam.size() != canvas.size()) {
        m_error = tr("a calibration needs at least four point pairs");
        return false;
    }
    std::vector<cv::Point2d> src, dst;
    for (qsizetype i = 0; i < cam.size(); ++i) {
        src.emplace_back(cam[i].x(), cam[i].y());
        dst.emplace_back(canvas[i].x(), canvas[i].y());
    }
    const cv::Mat h = cv::findHomography(src, dst, cam.size() > 4 ? cv::RANSAC : 0, 3.0);
    if (h.empty()) {
        m_error = tr("no homography fits these points");
        return false;
    }
    if (!setHomography(fromMat(h)))
        return false;
    double sum = 0.0;
    for (qsizetype i = 0; i < cam.size(); ++i) {
        const QPointF d = toCanvas(cam[i]) - canvas[i];
        sum += std::hypot(d.x(), d.y());
    }
    m_residualMm = sum / double(cam.size());
    m_fitted = true;
    return true;
}

QPointF FtirCalibration::toCanvas(QPointF p) const
{
    return apply(m_h, p);
}

QPointF FtirCalibration::toCamera(QPointF p) const
{
    return apply(m_inv, p);
}

QVariantMap FtirCalibration::toVariantMap() const
{
    QVariantList h;
    for (double v : m_h)
        h.append(v);
    return {
        {QStringLiteral("cameraWidthPx"), m_cameraSize.width()},
        {QStringLiteral("cameraHeightPx"), m_cameraSize.height()},
        {QStringLiteral("canvasWidthMm"), m_canvasSize.width()},
        {QStringLiteral("canvasHeightMm"), m_canvasSize.height()},
        {QStringLiteral("homography"), h},
        {QStringLiteral("fitted"), m_fitted},
        {QStringLiteral("residualMm"), m_residualMm},
    };
}

bool FtirCalibration::fromVariantMap(const QVariantMap& map, FtirCalibration* out, QString* error)
{
    const auto num = [&map](const char* key, bool* ok) { return map.value(QLatin1String(key)).toDouble(ok); };
    bool ok1 = false, ok2 = false, ok3 = false, ok4 = false;
    const QSizeF cam(num("cameraWidthPx", &ok1), num("cameraHeightPx", &ok2));
    const QSizeF canvas(num("canvasWidthMm", &ok3), num("canvasHeightMm", &ok4));
    if (!ok1 || !ok2 || !ok3 || !ok4 || !(cam.width() > 0) || !(cam.height() > 0) || !(canvas.width() > 0)
        || !(canvas.height() > 0)) {
        *error = tr("the calibration has no valid camera and canvas sizes");
        return false;
    }
    const QVariantList h = map.value(QLatin1String("homography")).toList();
    if (h.size() != 9) {
        *error = tr("the calibration homography must have 9 numbers, not %1").arg(h.size());
        return false;
    }
    FtirCalibration c(cam, canvas);
    std::array<double, 9> a{};
    for (int i = 0; i < 9; ++i) {
        bool ok = false;
        a[size_t(i)] = h[i].toDouble(&ok);
        if (!ok) {
            *error = tr("the calibration homography holds something that is not a number");
            return false;
        }
    }
    if (!c.setHomography(a)) {
        *error = c.m_error;
        return false;
    }
    c.m_fitted = map.value(QLatin1String("fitted")).toBool();
    c.m_residualMm = map.value(QLatin1String("residualMm")).toDouble();
    *out = c;
    return true;
}

QJsonObject FtirCalibration::toJson() const
{
    return QJsonObject::fromVariantMap(toVariantMap());
}

bool FtirCalibration::fromJson(const QJsonObject& object, FtirCalibration* calibration, QString* error)
{
    return fromVariantMap(object.toVariantMap(), calibration, error);
}

bool FtirCalibration::loadFile(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        m_error = tr("%1: cannot read: %2").arg(path, f.errorString());
        return false;
    }
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &pe);
    if (pe.error != QJsonParseError::NoError) {
        m_error = tr("%1: not a JSON calibration: %2").arg(path, pe.errorString());
        return false;
    }
    if (!doc.isObject()) {
        m_error = tr("%1: not a JSON calibration: the file holds no JSON object").arg(path);
        return false;
    }
    QString error;
    FtirCalibration c;
    if (!fromJson(doc.object(), &c, &error)) {
        m_error = tr("%1: %2").arg(path, error);
        return false;
    }
    *this = c;
    return true;
}

bool FtirCalibration::saveFile(const QString& path) const
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return false;
    f.write(QJsonDocument(toJson()).toJson());
    return f.commit();
}

} // namespace ug::input

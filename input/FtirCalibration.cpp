#include "FtirCalibration.h"
#include "VariantValue.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>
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

QString num(double v)
{
    return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

constexpr double kMaxCameraPx = 65536.0;
constexpr double kMaxCanvasMm = 1.0e5; // 100 m
// How far the camera frame's image on the canvas may differ from the canvas in area.
constexpr double kMinAreaRatio = 1.0e-3;
constexpr double kMaxAreaRatio = 1.0e3;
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
    // The camera frame must land on the canvas plane as a proper quadrilateral: every corner
    // in front of the horizon, convex, and neither a speck nor a continent next to the canvas.
    const double cw = m_cameraSize.width(), ch = m_cameraSize.height();
    const QPointF corners[4] = {QPointF(0, 0), QPointF(cw, 0), QPointF(cw, ch), QPointF(0, ch)};
    QPointF mapped[4];
    for (int i = 0; i < 4; ++i) {
        const QPointF p = corners[i];
        const double w = h[6] * p.x() + h[7] * p.y() + h[8];
        mapped[i] = apply(h, p);
        if (!(w > 0.0) || !std::isfinite(mapped[i].x()) || !std::isfinite(mapped[i].y())) {
            m_error = tr("the calibration puts the horizon across the camera frame (the corner (%1, %2) px "
                         "maps to w = %3, not in front of the camera)")
                          .arg(num(p.x()), num(p.y()), num(w));
            return false;
        }
    }
    double area = 0.0;
    int positive = 0, negative = 0;
    for (int i = 0; i < 4; ++i) {
        const QPointF a = mapped[i], b = mapped[(i + 1) % 4], c = mapped[(i + 2) % 4];
        const double turn = (b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x());
        positive += turn > 0.0;
        negative += turn < 0.0;
        area += a.x() * b.y() - b.x() * a.y();
    }
    area = std::abs(area) / 2.0;
    if (positive != 4 && negative != 4) {
        m_error =
            tr("the calibration folds the camera frame: its corners map to (%1, %2), (%3, %4), (%5, %6), "
               "(%7, %8) mm, which is not a convex quadrilateral")
                .arg(num(mapped[0].x()), num(mapped[0].y()), num(mapped[1].x()), num(mapped[1].y()),
                     num(mapped[2].x()), num(mapped[2].y()), num(mapped[3].x()), num(mapped[3].y()));
        return false;
    }
    const double canvasArea = m_canvasSize.width() * m_canvasSize.height();
    if (!(area >= kMinAreaRatio * canvasArea) || !(area <= kMaxAreaRatio * canvasArea)) {
        m_error =
            tr("the calibration maps the camera frame onto %1 mm², absurd next to the %2 x %3 mm canvas")
                .arg(num(area), num(m_canvasSize.width()), num(m_canvasSize.height()));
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
    const auto field = [&](const char* key, QVariant* value) {
        const auto it = map.find(QLatin1String(key));
        if (it == map.end()) {
            *error = tr("the calibration has no '%1'").arg(QLatin1String(key));
            return false;
        }
        *value = *it;
        return true;
    };
    // A size: a real number, positive, at most max; whole when it counts pixels.
    const auto size = [&](const char* key, double max, bool whole, double* out) {
        QVariant v;
        if (!field(key, &v))
            return false;
        const double d = v.toDouble();
        if (!isRealNumber(v)) {
            *error =
                tr("the calibration's '%1' is %2, not a number").arg(QLatin1String(key), writtenValue(v));
            return false;
        }
        if (!(d > 0.0) || d > max || (whole && d != std::trunc(d))) {
            *error = whole ? tr("the calibration's '%1' is %2, not a whole number of pixels from 1 to %3")
                                 .arg(QLatin1String(key), writtenValue(v), QString::number(max))
                           : tr("the calibration's '%1' is %2, not a size above 0 and up to %3 mm")
                                 .arg(QLatin1String(key), writtenValue(v), QString::number(max));
            return false;
        }
        *out = d;
        return true;
    };
    double camW = 0, camH = 0, canvasW = 0, canvasH = 0;
    if (!size("cameraWidthPx", kMaxCameraPx, true, &camW) ||
        !size("cameraHeightPx", kMaxCameraPx, true, &camH) ||
        !size("canvasWidthMm", kMaxCanvasMm, false, &canvasW) ||
        !size("canvasHeightMm", kMaxCanvasMm, false, &canvasH))
        return false;
    QVariant hv;
    if (!field("homography", &hv))
        return false;
    if (hv.metaType().id() != QMetaType::QVariantList) {
        *error = tr("the calibration's 'homography' is %1, not a list of 9 numbers").arg(writtenValue(hv));
        return false;
    }
    const QVariantList h = hv.toList();
    if (h.size() != 9) {
        *error = tr("the calibration homography must have 9 numbers, not %1").arg(h.size());
        return false;
    }
    std::array<double, 9> a{};
    for (int i = 0; i < 9; ++i) {
        if (!isRealNumber(h[i])) {
            *error = tr("the calibration homography's entry %1 is %2, not a finite number")
                         .arg(i + 1)
                         .arg(writtenValue(h[i]));
            return false;
        }
        a[size_t(i)] = h[i].toDouble();
    }
    QVariant fitted, residual;
    if (!field("fitted", &fitted) || !field("residualMm", &residual))
        return false;
    if (fitted.metaType().id() != QMetaType::Bool) {
        *error = tr("the calibration's 'fitted' is %1, not true or false").arg(writtenValue(fitted));
        return false;
    }
    if (!isRealNumber(residual) || residual.toDouble() < 0.0) {
        *error = tr("the calibration's 'residualMm' is %1, not a distance of 0 mm or more")
                     .arg(writtenValue(residual));
        return false;
    }
    FtirCalibration c(QSizeF(camW, camH), QSizeF(canvasW, canvasH));
    if (!c.setHomography(a)) {
        *error = c.m_error;
        return false;
    }
    c.m_fitted = fitted.toBool();
    c.m_residualMm = residual.toDouble();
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
    m_origin = path;
    return true;
}

QString FtirCalibration::checkCamera(QSize frameSize) const
{
    if (!m_fitted || QSizeF(frameSize) == m_cameraSize)
        return {};
    const QString problem =
        tr("the calibration is for a %1 x %2 camera, but the camera gives %3 x %4 frames; "
           "calibrate again or load a calibration made with this camera")
            .arg(num(m_cameraSize.width()), num(m_cameraSize.height()))
            .arg(frameSize.width())
            .arg(frameSize.height());
    return m_origin.isEmpty() ? problem : tr("%1: %2").arg(m_origin, problem);
}

bool FtirCalibration::saveFile(const QString& path) const
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(toJson()).toJson()) < 0 || !f.commit()) {
        m_error = tr("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace ug::input

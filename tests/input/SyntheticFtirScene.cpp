#include "SyntheticFtirScene.h"

#include <QFile>
#include <QJsonArray>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <numbers>

namespace ug::input::test {

namespace {
constexpr int kFirst = 10; // frames 0..9: empty glass for the background model
const QPointF kTissueCentre(255.0, 150.0); // the tissue turns about this point

// Piecewise-linear x motion of the two fingers that meet: approach, touch, part.
double meetX(int f, double start, double dir, double* vx, int* steady)
{
    const int t = f - kFirst;
    const double speed = 2.0;
    if (t < 28) {
        *vx = dir * speed;
        *steady = t;
        return start + dir * speed * t;
    }
    if (t < 40) {
        *vx = 0.0;
        *steady = t - 28;
        return start + dir * speed * 28;
    }
    *vx = -dir * speed;
    *steady = t - 40;
    return start + dir * speed * 28 - dir * speed * (t - 40);
}
} // namespace

SyntheticFtirScene::SyntheticFtirScene(int width, int height, int frames, double fps, quint64 seed)
    : m_width(width)
    , m_height(height)
    , m_frames(frames)
    , m_fps(fps)
    , m_seed(seed)
{
    cv::RNG rng(seed);
    // Glass: a soft vignette of stray infrared plus fixed-pattern blotches.
    m_background.create(height, width, CV_32F);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double dx = (x - width / 2.0) / width, dy = (y - height / 2.0) / height;
            m_background.at<float>(y, x) = float(28.0 - 30.0 * (dx * dx + dy * dy));
        }
    cv::Mat blotch(height, width, CV_32F);
    rng.fill(blotch, cv::RNG::NORMAL, 0.0, 6.0);
    cv::GaussianBlur(blotch, blotch, cv::Size(0, 0), 3.0);
    m_background += blotch;
    for (int i = 0; i < 20; ++i)
        m_hotPixels.emplace_back(rng.uniform(0, width), rng.uniform(0, height));

    // Tissue: a ragged ellipse (radius modulated by harmonics), soft edge, fibrous texture.
    const int s = 81;
    m_tissue = cv::Mat::zeros(s, s, CV_32F);
    cv::Mat fibres(s, s, CV_32F);
    rng.fill(fibres, cv::RNG::NORMAL, 0.0, 1.0);
    cv::GaussianBlur(fibres, fibres, cv::Size(0, 0), 1.2);
    cv::normalize(fibres, fibres, 0.0, 1.0, cv::NORM_MINMAX);
    for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) {
            const double dx = x - s / 2, dy = y - s / 2;
            const double a = std::atan2(dy, dx);
            const double rx = 30.0, ry = 19.0;
            const double base = rx * ry / std::hypot(ry * std::cos(a), rx * std::sin(a));
            const double edge = base * (1.0 + 0.13 * std::sin(3 * a + 0.5) + 0.09 * std::sin(5 * a + 1.3)
                                        + 0.06 * std::sin(8 * a));
            const double r = std::hypot(dx, dy);
            const double inside = std::clamp((edge - r) / 3.0, 0.0, 1.0);
            m_tissue.at<float>(y, x) = float(inside * (45.0 + 50.0 * fibres.at<float>(y, x)));
        }
    double sw = 0, sx = 0, sy = 0;
    for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) {
            const double w = m_tissue.at<float>(y, x) > 30.0f ? m_tissue.at<float>(y, x) : 0.0;
            sw += w;
            sx += w * (x - s / 2);
            sy += w * (y - s / 2);
        }
    m_tissueOffset = QPointF(sx / sw, sy / sw);
}

void SyntheticFtirScene::stamp(cv::Mat& f, QPointF c, double sigma, double peak) const
{
    const int r = int(std::ceil(4 * sigma));
    for (int y = std::max(0, int(c.y()) - r); y <= std::min(m_height - 1, int(c.y()) + r); ++y)
        for (int x = std::max(0, int(c.x()) - r); x <= std::min(m_width - 1, int(c.x()) + r); ++x) {
            const double d2 = (x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y());
            // Skin ridges: a faint fixed ripple so dense flow has texture to hold on to.
            const double ridge = 1.0 + 0.08 * std::sin(0.9 * (x - c.x()) + 0.4 * (y - c.y()));
            f.at<float>(y, x) += float(peak * ridge * std::exp(-0.5 * d2 / (sigma * sigma)));
        }
}

QList<SyntheticFtirScene::Truth> SyntheticFtirScene::truth(int f) const
{
    QList<Truth> out;
    const double fps = m_fps;
    const int t = f - kFirst;
    const bool live = t >= 0;
    // A and B: approach, touch (one blob), part.
    {
        Truth a{QStringLiteral("A"), 0, live, {}, {}, 0.0, false, 0, QStringLiteral("finger")};
        Truth b{QStringLiteral("B"), 0, live, {}, {}, 0.0, false, 0, QStringLiteral("finger")};
        double vxa = 0, vxb = 0;
        const double xa = meetX(f, 72.0, 1.0, &vxa, &a.steadyFrames);
        const double xb = meetX(f, 193.0, -1.0, &vxb, &b.steadyFrames);
        a.positionPx = QPointF(xa, 60.0);
        b.positionPx = QPointF(xb, 62.0);
        a.velocityPxPerS = QPointF(vxa * fps, 0);
        b.velocityPxPerS = QPointF(vxb * fps, 0);
        a.merged = b.merged = std::abs(xb - xa) < 16.0;
        out << a << b;
    }
    // C: drops out for 2 frames (same id), later lifts for 16 frames (new id on landing).
    {
        Truth c{QStringLiteral("C"), 0, false, {}, {}, 0.0, false, 0, QStringLiteral("finger")};
        if (t >= 2 && t < 35) {
            c.visible = !(t >= 20 && t < 22);
            c.positionPx = QPointF(60.0 + 1.0 * (t - 2), 170.0 + 0.5 * (t - 2));
            c.velocityPxPerS = QPointF(1.0 * fps, 0.5 * fps);
            c.steadyFrames = t - 2;
        } else if (t >= 51) {
            c.segment = 1;
            c.visible = true;
            c.positionPx = QPointF(120.0 - 1.5 * (t - 51), 150.0);
            c.velocityPxPerS = QPointF(-1.5 * fps, 0.0);
            c.steadyFrames = t - 51;
        }
        out << c;
    }
    // D1 stays; D2, a brush dot, splits off it and moves away.
    {
        Truth d1{QStringLiteral("D1"), 0, t >= 5, QPointF(175.0, 205.0), {}, 0.0, false, t - 5,
                 QStringLiteral("finger")};
        Truth d2{QStringLiteral("D2"), 0, t >= 30, {}, {}, 0.0, false, 0, QStringLiteral("brush")};
        if (t >= 5 && t < 30) {
            d2.positionPx = QPointF(177.0, 205.0);
        } else if (t >= 30) {
            d2.positionPx = QPointF(177.0 + 2.0 * (t - 30), 205.0 - 0.3 * (t - 30));
            d2.velocityPxPerS = QPointF(2.0 * fps, -0.3 * fps);
            d2.steadyFrames = t - 30;
        }
        d1.merged = d2.merged = t < 40 && t >= 5;
        out << d1 << d2;
    }
    // T: tissue turning in place.
    {
        const double omega = 0.06; // rad per frame, turning +x toward +y (clockwise on screen)
        const double a = omega * (t - 5);
        const QPointF o(m_tissueOffset.x() * std::cos(a) - m_tissueOffset.y() * std::sin(a),
                        m_tissueOffset.x() * std::sin(a) + m_tissueOffset.y() * std::cos(a));
        Truth tt{QStringLiteral("T"), 0, t >= 5, kTissueCentre + o, QPointF(-o.y(), o.x()) * omega * fps,
                 omega * fps, false, t - 5, QStringLiteral("tissue")};
        out << tt;
    }
    return out;
}

cv::Mat SyntheticFtirScene::render(int f) const
{
    cv::Mat img = m_background.clone();
    for (const Truth& tr : truth(f)) {
        if (!tr.visible && tr.name != QLatin1String("D2"))
            continue;
        if (tr.name == QLatin1String("T")) {
            if (!tr.visible)
                continue;
            const double angle = 0.06 * (f - kFirst - 5) * 180.0 / std::numbers::pi;
            const cv::Point2f centre(float(m_tissue.cols / 2), float(m_tissue.rows / 2));
            cv::Mat rot = cv::getRotationMatrix2D(centre, -angle, 1.0); // OpenCV: positive = counter-clockwise
            rot.at<double>(0, 2) += kTissueCentre.x() - centre.x;
            rot.at<double>(1, 2) += kTissueCentre.y() - centre.y;
            cv::Mat layer;
            cv::warpAffine(m_tissue, layer, rot, img.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
            img += layer;
        } else if (tr.name == QLatin1String("D2")) {
            if (f - kFirst >= 5)
                stamp(img, tr.positionPx, 2.6, 150.0);
        } else {
            stamp(img, tr.positionPx, 4.2, 170.0);
        }
    }
    cv::RNG rng(m_seed * 7919 + quint64(f));
    cv::Mat noise(img.size(), CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 3.0);
    img += noise;
    cv::Mat out;
    img.convertTo(out, CV_8U);
    for (const cv::Point& p : m_hotPixels)
        out.at<uchar>(p) = 255;
    return out;
}

QJsonObject SyntheticFtirScene::truthJson() const
{
    QJsonArray frames;
    for (int f = 0; f < m_frames; ++f) {
        QJsonArray objects;
        for (const Truth& t : truth(f)) {
            QJsonObject o;
            o.insert(QStringLiteral("name"), t.name);
            o.insert(QStringLiteral("segment"), t.segment);
            o.insert(QStringLiteral("visible"), t.visible);
            o.insert(QStringLiteral("x"), t.positionPx.x());
            o.insert(QStringLiteral("y"), t.positionPx.y());
            o.insert(QStringLiteral("vx"), t.velocityPxPerS.x());
            o.insert(QStringLiteral("vy"), t.velocityPxPerS.y());
            o.insert(QStringLiteral("omega"), t.omegaRadPerS);
            o.insert(QStringLiteral("merged"), t.merged);
            o.insert(QStringLiteral("steadyFrames"), t.steadyFrames);
            o.insert(QStringLiteral("tool"), t.tool);
            objects.append(o);
        }
        frames.append(QJsonObject{{QStringLiteral("frame"), f}, {QStringLiteral("objects"), objects}});
    }
    return QJsonObject{{QStringLiteral("width"), m_width}, {QStringLiteral("height"), m_height},
                       {QStringLiteral("fps"), m_fps}, {QStringLiteral("units"), QStringLiteral("camera px, s")},
                       {QStringLiteral("frames"), frames}};
}

bool SyntheticFtirScene::writeVideo(const QString& path, QString* error) const
{
    cv::VideoWriter writer(QFile::encodeName(path).toStdString(), cv::CAP_FFMPEG,
                           cv::VideoWriter::fourcc('F', 'F', 'V', '1'), m_fps, cv::Size(m_width, m_height), false);
    if (!writer.isOpened()) {
        *error = QStringLiteral("cannot open an FFV1 video writer for %1").arg(path);
        return false;
    }
    for (int f = 0; f < m_frames; ++f)
        writer.write(render(f));
    writer.release();
    return true;
}

} // namespace ug::input::test

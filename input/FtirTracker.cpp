#include "FtirTracker.h"

#include "FootprintClassifier.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <QElapsedTimer>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ug::input {

namespace {

// A blob of this frame: a connected component, or the share of one a track owns when several
// tracks lie in the same component (merged contacts).
struct Blob
{
    cv::Rect roi;         // in the frame
    cv::Mat mask;         // roi-sized, 255 inside
    cv::Point2d centroid; // brightness-weighted, camera px
    double areaPx = 0.0;
    int component = -1;
    bool merged = false;
};

struct TrackState
{
    quint32 id = 0;
    cv::Point2d pos;      // camera px
    cv::Point2d velPx;    // camera px per second
    QPointF posMm;
    QPointF velMm;
    double areaPx = 0.0;
    int age = 0;
    int missing = 0;
    bool confirmed = false;
    bool merged = false;
    qint64 lastUs = 0;
    cv::Point2d predicted;
};

double msSince(const QElapsedTimer& t)
{
    return double(t.nsecsElapsed()) / 1.0e6;
}

} // namespace

struct FtirTracker::Private
{
    FtirSettings settings;
    FtirCalibration calibration{QSizeF(640, 480), QSizeF(640, 480)};
    FootprintClassifier classifier;

    cv::Mat background; // CV_32F
    int learned = 0;
    cv::Mat gray, filtered, diff, prevDiff, fg, labels, stats, centroids;
    cv::Ptr<cv::DISOpticalFlow> flow[3]; // by finest pyramid scale
    struct FlowPatch
    {
        int component = -1;
        cv::Rect roi;
        cv::Mat field; // CV_32FC2 over roi
    };
    std::vector<FlowPatch> flowPatches; // one per blob (component) of this frame
    qint64 lastUs = -1;
    qint64 prevFrameUs = -1;

    QList<TrackState> tracks;
    quint32 nextId = 1;
    Timings timings;

    void toGray(const cv::Mat& frame);
    void updateBackground();
    void measure(Blob& b) const;
    QList<Blob> components(int count) const;
    void splitMerged(const Blob& whole, const QList<int>& owners, QList<Blob>* parts) const;
    void computeFlow(const QList<Blob>& blobs);
    bool flowMotion(const Blob& b, double dtS, QPointF* velMm, double* omega) const;
    Footprint footprintOf(const Blob& b) const;
    FootprintFeatures featuresOf(const Blob& b) const;
    Contact contactOf(const TrackState& t, ContactPhase phase, qint64 timeUs) const;
};

void FtirTracker::Private::toGray(const cv::Mat& frame)
{
    if (frame.channels() == 3)
        cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    else if (frame.channels() == 4)
        cv::cvtColor(frame, gray, cv::COLOR_BGRA2GRAY);
    else
        gray = frame;
    if (gray.depth() == CV_16U)
        gray.convertTo(gray, CV_8U, 1.0 / 256.0);
    else if (gray.depth() != CV_8U)
        gray.convertTo(gray, CV_8U);
    const int k = settings.hotPixelFilter;
    if (k >= 3)
        cv::medianBlur(gray, filtered, k | 1);
    else
        gray.copyTo(filtered);
}

void FtirTracker::Private::updateBackground()
{
    if (background.empty() || background.size() != filtered.size()) {
        filtered.convertTo(background, CV_32F);
        learned = 1;
        return;
    }
    if (learned < settings.backgroundLearnFrames) {
        ++learned;
        cv::accumulateWeighted(filtered, background, 1.0 / learned);
        return;
    }
    // Adapt slowly, and never under a blob (a finger held still must not fade into the glass).
    if (settings.backgroundAdaptRate > 0.0) {
        cv::Mat keep;
        cv::dilate(fg, keep, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
        cv::bitwise_not(keep, keep);
        cv::accumulateWeighted(filtered, background, settings.backgroundAdaptRate, keep);
    }
}

void FtirTracker::Private::measure(Blob& b) const
{
    double sw = 0.0, sx = 0.0, sy = 0.0;
    int n = 0;
    for (int y = 0; y < b.roi.height; ++y) {
        const uchar* m = b.mask.ptr<uchar>(y);
        const uchar* v = diff.ptr<uchar>(b.roi.y + y) + b.roi.x;
        for (int x = 0; x < b.roi.width; ++x) {
            if (!m[x])
                continue;
            const double w = v[x];
            sw += w;
            sx += w * (b.roi.x + x);
            sy += w * (b.roi.y + y);
            ++n;
        }
    }
    b.areaPx = n;
    if (sw > 0.0)
        b.centroid = cv::Point2d(sx / sw, sy / sw);
}

QList<Blob> FtirTracker::Private::components(int count) const
{
    QList<Blob> out;
    for (int i = 1; i < count; ++i) {
        const int area = stats.at<int>(i, cv::CC_STAT_AREA);
        if (area < settings.minBlobAreaPx)
            continue;
        Blob b;
        b.component = i;
        b.roi = cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                         stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
        cv::compare(labels(b.roi), i, b.mask, cv::CMP_EQ);
        measure(b);
        out.append(b);
    }
    return out;
}

// Shares a component among the tracks inside it: brightness-weighted k-means seeded at the
// tracks' predicted positions, so each finger of a pair that touches keeps its own contact.
void FtirTracker::Private::splitMerged(const Blob& whole, const QList<int>& owners, QList<Blob>* parts) const
{
    std::vector<cv::Point2d> centres;
    for (int t : owners)
        centres.push_back(tracks[t].predicted);
    const int k = int(centres.size());
    cv::Mat assign(whole.roi.size(), CV_8U, cv::Scalar(255));
    for (int iter = 0; iter < 5; ++iter) {
        std::vector<double> sw(size_t(k), 0.0), sx(size_t(k), 0.0), sy(size_t(k), 0.0);
        for (int y = 0; y < whole.roi.height; ++y) {
            const uchar* m = whole.mask.ptr<uchar>(y);
            const uchar* v = diff.ptr<uchar>(whole.roi.y + y) + whole.roi.x;
            uchar* a = assign.ptr<uchar>(y);
            for (int x = 0; x < whole.roi.width; ++x) {
                if (!m[x])
                    continue;
                const double px = whole.roi.x + x;
                const double py = whole.roi.y + y;
                int best = 0;
                double bestD = 1e300;
                for (int c = 0; c < k; ++c) {
                    const double dx = px - centres[size_t(c)].x;
                    const double dy = py - centres[size_t(c)].y;
                    const double dd = dx * dx + dy * dy;
                    if (dd < bestD) {
                        bestD = dd;
                        best = c;
                    }
                }
                a[x] = uchar(best);
                sw[size_t(best)] += v[x];
                sx[size_t(best)] += v[x] * px;
                sy[size_t(best)] += v[x] * py;
            }
        }
        for (int c = 0; c < k; ++c)
            if (sw[size_t(c)] > 0.0)
                centres[size_t(c)] = cv::Point2d(sx[size_t(c)] / sw[size_t(c)], sy[size_t(c)] / sw[size_t(c)]);
    }
    parts->clear();
    for (int c = 0; c < k; ++c) {
        Blob b;
        b.roi = whole.roi;
        b.component = whole.component;
        b.merged = true;
        cv::compare(assign, c, b.mask, cv::CMP_EQ);
        b.mask &= whole.mask;
        measure(b);
        parts->append(b);
    }
}

// Dense flow (DIS) around each blob only: a few small patches cost far less than the frame.
void FtirTracker::Private::computeFlow(const QList<Blob>& blobs)
{
    flowPatches.clear();
    if (!settings.opticalFlow || blobs.isEmpty() || prevDiff.empty() || prevDiff.size() != diff.size())
        return;
    for (const Blob& b : blobs) {
        const int pad = 12;
        cv::Rect roi(b.roi.x - pad, b.roi.y - pad, b.roi.width + 2 * pad, b.roi.height + 2 * pad);
        // Whole multiples of 16 (DIS's patch grid), at least 48, kept inside the frame.
        const int w = std::min(diff.cols, std::max(48, (roi.width + 15) / 16 * 16));
        const int h = std::min(diff.rows, std::max(48, (roi.height + 15) / 16 * 16));
        roi.x = std::clamp(roi.x - (w - roi.width) / 2, 0, diff.cols - w);
        roi.y = std::clamp(roi.y - (h - roi.height) / 2, 0, diff.rows - h);
        roi.width = w;
        roi.height = h;
        if (roi.width < 32 || roi.height < 32)
            continue;
        FlowPatch patch;
        patch.component = b.component;
        patch.roi = roi;
        // DIS wants continuous images, and a fresh output: it would take an output of the
        // same size as an initial guess (and OpenCV 4.6 crashes on that path).
        // The finest pyramid level DIS works at: full resolution for finger-sized blobs, coarser
        // for big ones (a tissue has texture to spare; full resolution would cost frames).
        const double diameter = 2.0 * std::sqrt(b.areaPx / std::numbers::pi);
        const int scale = diameter < 24.0 ? 0 : (diameter < 64.0 ? 1 : 2);
        if (!flow[scale]) {
            flow[scale] = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_FAST);
            flow[scale]->setUseSpatialPropagation(true);
            flow[scale]->setFinestScale(scale);
        }
        flow[scale]->calc(prevDiff(roi).clone(), diff(roi).clone(), patch.field);
        flowPatches.push_back(std::move(patch));
    }
}

// The rigid motion (translation and rotation) that best explains the flow inside the blob,
// fitted in canvas millimetres so the homography's scale and mirroring are accounted for.
bool FtirTracker::Private::flowMotion(const Blob& b, double dtS, QPointF* velMm, double* omega) const
{
    if (!(dtS > 0.0))
        return false;
    const FlowPatch* patch = nullptr;
    for (const FlowPatch& p : flowPatches)
        if (p.component == b.component)
            patch = &p;
    if (!patch)
        return false;
    const cv::Rect& flowRoi = patch->roi;
    const cv::Mat& flowField = patch->field;
    const cv::Rect r = b.roi & flowRoi;
    if (r.empty())
        return false;
    const int stride = b.areaPx > 400 ? 2 : 1;
    std::vector<cv::Point2d> from, to;
    std::vector<double> weight;
    for (int y = r.y; y < r.y + r.height; y += stride) {
        const uchar* m = b.mask.ptr<uchar>(y - b.roi.y);
        const uchar* v = diff.ptr<uchar>(y);
        const cv::Vec2f* f = flowField.ptr<cv::Vec2f>(y - flowRoi.y);
        for (int x = r.x; x < r.x + r.width; x += stride) {
            if (!m[x - b.roi.x])
                continue;
            const cv::Vec2f fv = f[x - flowRoi.x];
            from.emplace_back(x, y);
            to.emplace_back(x + fv[0], y + fv[1]);
            weight.push_back(v[x]);
        }
    }
    if (from.size() < 4)
        return false;
    // Drop vectors far from the median motion (occlusion edges, a neighbour's flow).
    std::vector<double> fx, fy;
    for (size_t i = 0; i < from.size(); ++i) {
        fx.push_back(to[i].x - from[i].x);
        fy.push_back(to[i].y - from[i].y);
    }
    std::nth_element(fx.begin(), fx.begin() + fx.size() / 2, fx.end());
    std::nth_element(fy.begin(), fy.begin() + fy.size() / 2, fy.end());
    const cv::Point2d median(fx[fx.size() / 2], fy[fy.size() / 2]);
    const double reach = 2.0 + std::sqrt(b.areaPx / std::numbers::pi) * 0.25; // rotation spreads the vectors
    size_t kept = 0;
    for (size_t i = 0; i < from.size(); ++i) {
        if (cv::norm((to[i] - from[i]) - median) > reach)
            continue;
        from[kept] = from[i];
        to[kept] = to[i];
        weight[kept] = weight[i];
        ++kept;
    }
    if (kept < 4)
        return false;
    from.resize(kept);
    to.resize(kept);
    weight.resize(kept);
    const auto& h = calibration.homography();
    const auto map = [&h](const cv::Point2d& p) {
        const double w = h[6] * p.x + h[7] * p.y + h[8];
        return cv::Point2d((h[0] * p.x + h[1] * p.y + h[2]) / w, (h[3] * p.x + h[4] * p.y + h[5]) / w);
    };
    double sw = 0.0;
    cv::Point2d cFrom(0, 0), cTo(0, 0);
    for (size_t i = 0; i < from.size(); ++i) {
        from[i] = map(from[i]);
        to[i] = map(to[i]);
        sw += weight[i];
        cFrom += weight[i] * from[i];
        cTo += weight[i] * to[i];
    }
    if (!(sw > 0.0))
        return false;
    cFrom /= sw;
    cTo /= sw;
    double cross = 0.0, norm = 0.0;
    for (size_t i = 0; i < from.size(); ++i) {
        const cv::Point2d p = from[i] - cFrom;
        const cv::Point2d q = to[i] - cTo;
        cross += weight[i] * (p.x * q.y - p.y * q.x);
        norm += weight[i] * (p.x * q.x + p.y * q.y);
    }
    const cv::Point2d shift = cTo - cFrom;
    *velMm = QPointF(shift.x / dtS, shift.y / dtS);
    *omega = std::atan2(cross, norm) / dtS;
    return true;
}

Footprint FtirTracker::Private::footprintOf(const Blob& b) const
{
    double cell = settings.footprintCellMm > 0.0 ? settings.footprintCellMm : 1.0;
    // Blob brightness as weights: fullContactLevel above the background is a full press.
    cv::Mat weights;
    diff(b.roi).convertTo(weights, CV_8U, 255.0 / std::max(1.0, settings.fullContactLevel));
    weights.setTo(0, ~b.mask);
    cv::Mat padded;
    cv::copyMakeBorder(weights, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));

    double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
    const double x0 = b.roi.x - 1.5, y0 = b.roi.y - 1.5;
    const double x1 = b.roi.x + b.roi.width + 0.5, y1 = b.roi.y + b.roi.height + 0.5;
    const auto& h = calibration.homography();
    for (const QPointF& p : {QPointF(x0, y0), QPointF(x1, y0), QPointF(x1, y1), QPointF(x0, y1)}) {
        // The calibration keeps the horizon off the frame, but the roi reaches 1.5 px past it.
        if (!(h[6] * p.x() + h[7] * p.y() + h[8] > 0.0))
            return {};
        const QPointF m = calibration.toCanvas(p);
        minX = std::min(minX, m.x());
        minY = std::min(minY, m.y());
        maxX = std::max(maxX, m.x());
        maxY = std::max(maxY, m.y());
    }
    // A mask holds at most 255 cells a side: a blob that big on a fine grid gets coarser
    // cells rather than a mask cut off at its right and bottom.
    const double extent = std::max(maxX - minX, maxY - minY);
    if (std::isfinite(extent) && extent / cell > 254.0)
        cell = extent / 254.0;
    const QPointF origin(std::floor(minX / cell) * cell, std::floor(minY / cell) * cell);
    // Clamped as doubles: an int cast of a value out of int's range is undefined.
    const double cellsX = std::ceil((maxX - origin.x()) / cell),
                 cellsY = std::ceil((maxY - origin.y()) / cell);
    if (!std::isfinite(origin.x()) || !std::isfinite(origin.y()) || !std::isfinite(cellsX) ||
        !std::isfinite(cellsY))
        return {};
    const int w = int(std::clamp(cellsX, 1.0, 255.0));
    const int hgt = int(std::clamp(cellsY, 1.0, 255.0));

    // Destination cell -> canvas mm -> camera px -> padded roi px.
    const auto& inv = calibration.inverse();
    const cv::Matx33d cellToMm(cell, 0, origin.x() + 0.5 * cell, 0, cell, origin.y() + 0.5 * cell, 0, 0, 1);
    const cv::Matx33d mmToCam(inv[0], inv[1], inv[2], inv[3], inv[4], inv[5], inv[6], inv[7], inv[8]);
    const cv::Matx33d camToRoi(1, 0, -(b.roi.x - 1), 0, 1, -(b.roi.y - 1), 0, 0, 1);
    const cv::Matx33d m = camToRoi * mmToCam * cellToMm;
    cv::Mat out;
    cv::warpPerspective(padded, out, cv::Mat(m), cv::Size(w, hgt), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                        cv::BORDER_CONSTANT, cv::Scalar(0));
    Footprint f(origin, cell, w, hgt);
    QByteArray bytes(qsizetype(w) * hgt, Qt::Uninitialized);
    for (int y = 0; y < hgt; ++y)
        std::copy_n(out.ptr<uchar>(y), w, reinterpret_cast<uchar*>(bytes.data()) + qsizetype(y) * w);
    f.setWeights(bytes);
    return f;
}

FootprintFeatures FtirTracker::Private::featuresOf(const Blob& b) const
{
    FootprintFeatures f;
    // Camera px -> mm^2 at the blob: the homography's local area scale.
    const QPointF c(b.centroid.x, b.centroid.y);
    const QPointF ex = calibration.toCanvas(c + QPointF(0.5, 0)) - calibration.toCanvas(c - QPointF(0.5, 0));
    const QPointF ey = calibration.toCanvas(c + QPointF(0, 0.5)) - calibration.toCanvas(c - QPointF(0, 0.5));
    const double mm2PerPx = std::abs(ex.x() * ey.y() - ex.y() * ey.x());
    f.areaMm2 = b.areaPx * mm2PerPx;
    std::vector<std::vector<cv::Point>> contours;
    cv::Mat m = b.mask.clone();
    cv::findContours(m, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    double perimeter = 0.0, area = 0.0;
    for (const auto& contour : contours) {
        perimeter += cv::arcLength(contour, true);
        area += cv::contourArea(contour);
    }
    // Digital outlines run through pixel centres: grow them by half a pixel all round.
    perimeter += std::numbers::pi;
    area += 0.5 * cv::arcLength(contours.empty() ? std::vector<cv::Point>{} : contours.front(), true)
        + std::numbers::pi / 4.0;
    if (perimeter > 0.0)
        f.roundness = std::min(1.0, 4.0 * std::numbers::pi * area / (perimeter * perimeter));
    const double level = std::max(1.0, settings.fullContactLevel);
    const cv::Scalar mean = cv::mean(diff(b.roi), b.mask);
    f.softness = std::clamp(1.0 - mean[0] / level, 0.0, 1.0);
    return f;
}

Contact FtirTracker::Private::contactOf(const TrackState& t, ContactPhase phase, qint64 timeUs) const
{
    Contact c;
    c.id = t.id;
    c.phase = phase;
    c.timeUs = timeUs;
    c.positionMm = t.posMm;
    c.velocityMmPerS = t.velMm;
    c.pressure = 1.0;
    c.tool = ToolHint::Finger;
    c.capabilities = Contact::HasVelocity;
    return c;
}

FtirTracker::FtirTracker()
    : d(std::make_unique<Private>())
{
}

FtirTracker::~FtirTracker() = default;

void FtirTracker::setSettings(const FtirSettings& settings)
{
    d->settings = settings;
    d->classifier.setThresholds(settings.tools);
}

const FtirSettings& FtirTracker::settings() const
{
    return d->settings;
}

void FtirTracker::setCalibration(const FtirCalibration& calibration)
{
    d->calibration = calibration;
}

const FtirCalibration& FtirTracker::calibration() const
{
    return d->calibration;
}

bool FtirTracker::isLearningBackground() const
{
    return d->learned < d->settings.backgroundLearnFrames;
}

void FtirTracker::resetBackground()
{
    d->background.release();
    d->learned = 0;
}

void FtirTracker::setBackground(const cv::Mat& frame)
{
    d->toGray(frame);
    d->filtered.convertTo(d->background, CV_32F);
    d->learned = std::max(1, d->settings.backgroundLearnFrames);
}

QList<FtirTracker::Track> FtirTracker::tracks() const
{
    QList<Track> out;
    for (const TrackState& t : d->tracks) {
        Track o;
        o.id = t.id;
        o.cameraPx = QPointF(t.pos.x, t.pos.y);
        o.areaPx = t.areaPx;
        o.missingFrames = t.missing;
        o.confirmed = t.confirmed;
        o.merged = t.merged;
        out.append(o);
    }
    return out;
}

FtirTracker::Timings FtirTracker::lastTimings() const
{
    return d->timings;
}

cv::Mat FtirTracker::foreground() const
{
    return d->fg.clone();
}

QList<Contact> FtirTracker::finish(qint64 timeUs)
{
    QList<Contact> out;
    for (const TrackState& t : std::as_const(d->tracks))
        if (t.confirmed)
            out.append(d->contactOf(t, ContactPhase::Up, timeUs));
    d->tracks.clear();
    return out;
}

QList<Contact> FtirTracker::process(const cv::Mat& frame, qint64 timeUs)
{
    QElapsedTimer total;
    total.start();
    QElapsedTimer stage;
    stage.start();
    Timings timings;
    QList<Contact> out;
    if (frame.empty())
        return out;
    const FtirSettings& s = d->settings;

    d->toGray(frame);
    if (d->background.empty() || d->background.size() != d->filtered.size() || isLearningBackground()) {
        d->fg = cv::Mat::zeros(d->filtered.size(), CV_8U);
        d->updateBackground();
        d->prevDiff.release();
        d->lastUs = timeUs;
        d->timings = timings;
        return out;
    }
    cv::Mat bg8;
    d->background.convertTo(bg8, CV_8U);
    cv::subtract(d->filtered, bg8, d->diff);
    cv::threshold(d->diff, d->fg, s.threshold, 255, cv::THRESH_BINARY);
    cv::morphologyEx(d->fg, d->fg, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
    timings.preprocessMs = msSince(stage);

    stage.restart();
    const int count = cv::connectedComponentsWithStats(d->fg, d->labels, d->stats, d->centroids, 8, CV_32S);
    QList<Blob> comps = d->components(count);
    timings.segmentMs = msSince(stage);

    stage.restart();
    const double dtS = d->lastUs >= 0 && timeUs > d->lastUs ? double(timeUs - d->lastUs) / 1.0e6 : 0.0;
    QList<TrackState>& tracks = d->tracks;

    // Predict.
    for (TrackState& t : tracks) {
        const double since = double(timeUs - t.lastUs) / 1.0e6;
        t.predicted = t.pos + t.velPx * since;
        t.merged = false;
    }

    // Greedy one-to-one association by distance from the prediction to the blob's edge.
    struct Pair
    {
        double cost;
        int track;
        int comp;
    };
    std::vector<Pair> pairs;
    for (int ti = 0; ti < int(tracks.size()); ++ti) {
        const TrackState& t = tracks[ti];
        // A blob that reappears after a dropout lands near where its track was heading; a
        // wide gate there would hand a lifted finger's id to some other new touch.
        const double gate = t.missing == 0 ? s.gatePx : 0.5 * s.gatePx;
        for (int ci = 0; ci < int(comps.size()); ++ci) {
            const Blob& b = comps[ci];
            const double radius = std::sqrt(b.areaPx / std::numbers::pi);
            const double dist = std::max(0.0, cv::norm(b.centroid - t.predicted) - radius);
            if (dist <= gate)
                pairs.push_back({dist + 1e-3 * cv::norm(b.centroid - t.predicted), ti, ci});
        }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
        return a.cost < b.cost || (a.cost == b.cost && (a.track < b.track || (a.track == b.track && a.comp < b.comp)));
    });
    std::vector<int> trackComp(size_t(tracks.size()), -1);
    std::vector<QList<int>> compOwners(size_t(comps.size()));
    for (const Pair& p : pairs) {
        if (trackComp[size_t(p.track)] >= 0 || !compOwners[size_t(p.comp)].isEmpty())
            continue;
        trackComp[size_t(p.track)] = p.comp;
        compOwners[size_t(p.comp)].append(p.track);
    }
    // Merges: an unmatched track whose predicted position lies inside a claimed blob shares it.
    for (int ti = 0; ti < int(tracks.size()); ++ti) {
        if (trackComp[size_t(ti)] >= 0)
            continue;
        const cv::Point p(cvRound(tracks[ti].predicted.x), cvRound(tracks[ti].predicted.y));
        for (int dy = -2; dy <= 2 && trackComp[size_t(ti)] < 0; ++dy) {
            for (int dx = -2; dx <= 2; ++dx) {
                const cv::Point q(p.x + dx, p.y + dy);
                if (q.x < 0 || q.y < 0 || q.x >= d->labels.cols || q.y >= d->labels.rows)
                    continue;
                const int label = d->labels.at<int>(q);
                if (label <= 0)
                    continue;
                for (int ci = 0; ci < int(comps.size()); ++ci) {
                    if (comps[ci].component == label && !compOwners[size_t(ci)].isEmpty()) {
                        trackComp[size_t(ti)] = ci;
                        compOwners[size_t(ci)].append(ti);
                        break;
                    }
                }
                if (trackComp[size_t(ti)] >= 0)
                    break;
            }
        }
    }

    // One blob per track: whole components, or their shares when merged.
    std::vector<Blob> trackBlob(size_t(tracks.size()));
    QList<Blob> allBlobs;
    for (int ci = 0; ci < int(comps.size()); ++ci) {
        const QList<int>& owners = compOwners[size_t(ci)];
        if (owners.size() <= 1) {
            if (owners.size() == 1)
                trackBlob[size_t(owners.first())] = comps[ci];
            allBlobs.append(comps[ci]);
            continue;
        }
        QList<Blob> parts;
        d->splitMerged(comps[ci], owners, &parts);
        for (int k = 0; k < owners.size(); ++k)
            trackBlob[size_t(owners[k])] = parts[k];
        allBlobs.append(comps[ci]);
    }
    timings.trackMs = msSince(stage);

    stage.restart();
    d->computeFlow(allBlobs);
    timings.flowMs = msSince(stage);
    stage.restart();

    // Update matched tracks, age the others.
    QList<TrackState> kept;
    for (int ti = 0; ti < int(tracks.size()); ++ti) {
        TrackState t = tracks[ti];
        if (trackComp[size_t(ti)] < 0) {
            ++t.missing;
            if (t.missing > s.maxMissingFrames) {
                if (t.confirmed)
                    out.append(d->contactOf(t, ContactPhase::Up, timeUs));
                continue;
            }
            kept.append(t);
            continue;
        }
        const Blob& b = trackBlob[size_t(ti)];
        const double since = double(timeUs - t.lastUs) / 1.0e6;
        // Flow only means something when the blob was there in the previous frame too.
        const bool seenLastFrame = t.missing == 0;
        const QPointF mm = d->calibration.toCanvas(QPointF(b.centroid.x, b.centroid.y));
        if (since > 0.0) {
            const cv::Point2d vPx = (b.centroid - t.pos) / since;
            const QPointF vMm = (mm - t.posMm) / since;
            const double a = t.age <= 1 ? 1.0 : s.velocitySmoothing;
            t.velPx = t.velPx + (vPx - t.velPx) * a;
            t.velMm = t.velMm + (vMm - t.velMm) * a;
        }
        t.pos = b.centroid;
        t.posMm = mm;
        t.areaPx = b.areaPx;
        t.missing = 0;
        t.merged = b.merged;
        t.lastUs = timeUs;
        ++t.age;
        Contact c = d->contactOf(t, ContactPhase::Move, timeUs);
        QPointF flowVel;
        double omega = 0.0;
        if (seenLastFrame && d->flowMotion(b, dtS, &flowVel, &omega)) {
            c.velocityMmPerS = t.age <= 1 ? flowVel : flowVel * s.flowWeight + t.velMm * (1.0 - s.flowWeight);
            c.angularVelocity = omega;
            c.capabilities |= Contact::HasAngularVelocity;
        }
        c.footprint = d->footprintOf(b);
        c.capabilities |= Contact::HasFootprint;
        c.tool = d->classifier.classify(d->featuresOf(b));
        if (!t.confirmed && t.age >= s.confirmFrames) {
            t.confirmed = true;
            c.phase = ContactPhase::Down;
        }
        if (t.confirmed)
            out.append(c);
        kept.append(t);
    }
    // New tracks for unclaimed blobs.
    for (int ci = 0; ci < int(comps.size()); ++ci) {
        if (!compOwners[size_t(ci)].isEmpty())
            continue;
        const Blob& b = comps[ci];
        TrackState t;
        t.id = d->nextId++;
        t.pos = b.centroid;
        t.posMm = d->calibration.toCanvas(QPointF(b.centroid.x, b.centroid.y));
        t.areaPx = b.areaPx;
        t.age = 1;
        t.lastUs = timeUs;
        if (s.confirmFrames <= 1) {
            t.confirmed = true;
            Contact c = d->contactOf(t, ContactPhase::Down, timeUs);
            c.footprint = d->footprintOf(b);
            c.capabilities |= Contact::HasFootprint;
            c.tool = d->classifier.classify(d->featuresOf(b));
            out.append(c);
        }
        kept.append(t);
    }
    tracks = kept;

    d->updateBackground();
    cv::swap(d->prevDiff, d->diff);
    d->lastUs = timeUs;
    timings.trackMs += msSince(stage);
    timings.totalMs = msSince(total);
    d->timings = timings;
    // Ups first, then the live contacts in id order: a stable order for recordings and tests.
    std::stable_sort(out.begin(), out.end(), [](const Contact& a, const Contact& b) {
        if ((a.phase == ContactPhase::Up) != (b.phase == ContactPhase::Up))
            return a.phase == ContactPhase::Up;
        return a.id < b.id;
    });
    return out;
}

} // namespace ug::input

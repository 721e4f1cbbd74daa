// FTIR pipeline cost per 640x480 frame (the paper's 0.3 MP camera) with several moving
// fingers, a brush dot and a turning tissue, dense optical flow included. Goal: under one
// camera frame at 30 fps (33 ms). Prints BENCH lines (CONVENTIONS.md).
#include <input/FtirTracker.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTextStream>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {
cv::Mat frameAt(int f, const cv::Mat& background, const cv::Mat& tissue, cv::RNG& rng)
{
    cv::Mat img = background.clone();
    const auto blob = [&img](double cx, double cy, double sigma, double peak) {
        const int r = int(4 * sigma);
        for (int y = std::max(0, int(cy) - r); y <= std::min(img.rows - 1, int(cy) + r); ++y)
            for (int x = std::max(0, int(cx) - r); x <= std::min(img.cols - 1, int(cx) + r); ++x) {
                const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
                img.at<float>(y, x) += float(peak * (1.0 + 0.08 * std::sin(0.9 * (x - cx)))
                                             * std::exp(-0.5 * d2 / (sigma * sigma)));
            }
    };
    // Eight fingers circling, one brush dot, one tissue turning.
    for (int i = 0; i < 8; ++i) {
        const double a = 0.05 * f + i * 0.785;
        blob(320 + 180 * std::cos(a), 240 + 150 * std::sin(a), 8.0, 170.0);
    }
    blob(100 + (f % 60) * 3.0, 420, 5.0, 150.0);
    const cv::Point2f c(float(tissue.cols / 2), float(tissue.rows / 2));
    cv::Mat rot = cv::getRotationMatrix2D(c, -0.06 * f * 57.2958, 1.0);
    rot.at<double>(0, 2) += 320 - c.x;
    rot.at<double>(1, 2) += 240 - c.y;
    cv::Mat layer;
    cv::warpAffine(tissue, layer, rot, img.size());
    img += layer;
    cv::Mat noise(img.size(), CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 3.0);
    img += noise;
    cv::Mat out;
    img.convertTo(out, CV_8U);
    return out;
}
} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    cv::RNG rng(1);
    cv::Mat background(480, 640, CV_32F, cv::Scalar(25));
    cv::Mat tissue = cv::Mat::zeros(161, 161, CV_32F);
    cv::Mat fibres(161, 161, CV_32F);
    rng.fill(fibres, cv::RNG::UNIFORM, 45.0, 95.0);
    cv::GaussianBlur(fibres, fibres, cv::Size(0, 0), 1.2);
    cv::ellipse(tissue, cv::Point(80, 80), cv::Size(60, 38), 20, 0, 360, cv::Scalar(1), cv::FILLED);
    tissue = tissue.mul(fibres);

    const int frames = 300;
    std::vector<cv::Mat> video;
    for (int f = 0; f < frames; ++f)
        video.push_back(frameAt(f, background, tissue, rng));

    ug::input::FtirTracker tracker;
    tracker.setCalibration(ug::input::FtirCalibration(QSizeF(640, 480), QSizeF(400, 300)));
    ug::input::FtirSettings settings;
    settings.backgroundLearnFrames = 1;
    tracker.setSettings(settings);
    tracker.setBackground(frameAt(0, background, cv::Mat::zeros(161, 161, CV_32F), rng));

    std::vector<double> ms;
    qint64 contacts = 0;
    double flowMs = 0.0;
    for (int f = 0; f < frames; ++f) {
        QElapsedTimer t;
        t.start();
        contacts += tracker.process(video[size_t(f)], qint64(f) * 33333).size();
        const double elapsed = double(t.nsecsElapsed()) / 1e6;
        if (f >= 10) { // warm-up: the tracks and DIS buffers exist
            ms.push_back(elapsed);
            flowMs += tracker.lastTimings().flowMs;
        }
    }
    std::sort(ms.begin(), ms.end());
    double sum = 0.0;
    for (double v : ms)
        sum += v;
    const double mean = sum / double(ms.size());
    QTextStream out(stdout);
    out << "BENCH input.ftir.frame_ms " << mean << " ms\n";
    out << "BENCH input.ftir.frame_p95_ms " << ms[size_t(double(ms.size()) * 0.95)] << " ms\n";
    out << "BENCH input.ftir.flow_ms " << flowMs / double(ms.size()) << " ms\n";
    out << "BENCH input.ftir.fps " << 1000.0 / mean << " 1/s\n";
    out << "BENCH input.ftir.contacts_per_frame " << double(contacts) / frames << " 1\n";
    return mean < 33.3 ? 0 : 1;
}

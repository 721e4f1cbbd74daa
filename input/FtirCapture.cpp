#include "FtirCapture.h"

#include <QFileInfo>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>

namespace ug::input {

FtirCapture::FtirCapture() = default;
FtirCapture::~FtirCapture() = default;

bool FtirCapture::openCamera(int index, QSize size, double fps)
{
    close();
    m_capture = std::make_unique<cv::VideoCapture>();
    if (!m_capture->open(index, cv::CAP_V4L2)) {
        m_error = tr("cannot open camera /dev/video%1 (is it connected, and may this user read it?)").arg(index);
        m_capture.reset();
        return false;
    }
    m_capture->set(cv::CAP_PROP_FRAME_WIDTH, size.width());
    m_capture->set(cv::CAP_PROP_FRAME_HEIGHT, size.height());
    m_capture->set(cv::CAP_PROP_FPS, fps);
    const double got = m_capture->get(cv::CAP_PROP_FPS);
    m_fps = got > 0.0 ? got : fps;
    m_isFile = false;
    m_read = 0;
    m_clock.start();
    return true;
}

bool FtirCapture::openFile(const QString& path)
{
    close();
    const QFileInfo info(path);
    if (!info.exists()) {
        m_error = tr("%1: no such file").arg(path);
        return false;
    }
    if (!info.isReadable() || !info.isFile()) {
        m_error = tr("%1: cannot read the file").arg(path);
        return false;
    }
    m_capture = std::make_unique<cv::VideoCapture>();
    const std::string name = QFile::encodeName(path).toStdString();
    // FFmpeg only: the other backends' guesses at a non-video only add noise to the log.
    const cv::utils::logging::LogLevel level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    const bool opened = m_capture->open(name, cv::CAP_FFMPEG);
    cv::utils::logging::setLogLevel(level);
    if (!opened) {
        m_error = tr("%1: not a video OpenCV can read").arg(path);
        m_capture.reset();
        return false;
    }
    const double fps = m_capture->get(cv::CAP_PROP_FPS);
    m_fps = fps > 0.0 && std::isfinite(fps) ? fps : 30.0;
    m_isFile = true;
    m_read = 0;
    return true;
}

void FtirCapture::close()
{
    if (m_capture)
        m_capture->release();
    m_capture.reset();
    m_error.clear();
}

bool FtirCapture::isOpen() const
{
    return m_capture && m_capture->isOpened();
}

bool FtirCapture::read(cv::Mat* frame, qint64* timeUs)
{
    if (!isOpen())
        return false;
    if (!m_capture->read(*frame) || frame->empty()) {
        if (m_read == 0)
            m_error = tr("the video holds no readable frame");
        else if (!m_isFile)
            m_error = tr("the camera stopped delivering frames (was it unplugged?)");
        return false;
    }
    *timeUs = m_isFile ? qint64(std::llround(double(m_read) * 1.0e6 / m_fps)) : m_clock.nsecsElapsed() / 1000;
    ++m_read;
    return true;
}

QSize FtirCapture::frameSize() const
{
    if (!isOpen())
        return {};
    return QSize(int(m_capture->get(cv::CAP_PROP_FRAME_WIDTH)), int(m_capture->get(cv::CAP_PROP_FRAME_HEIGHT)));
}

qint64 FtirCapture::frameCount() const
{
    if (!isOpen() || !m_isFile)
        return -1;
    return qint64(m_capture->get(cv::CAP_PROP_FRAME_COUNT));
}

} // namespace ug::input

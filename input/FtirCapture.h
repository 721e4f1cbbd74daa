#pragma once
// Frames for the FTIR tracker: from a V4L2 camera (live, stamped on a steady clock) or from a
// video file (stamped from the frame index and the file's frame rate, so a file always gives
// the same times and therefore the same contacts).
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSize>
#include <memory>

namespace cv {
class Mat;
class VideoCapture;
}

namespace ug::input {

class FtirCapture
{
    Q_DECLARE_TR_FUNCTIONS(ug::input::FtirCapture)

public:
    FtirCapture();
    ~FtirCapture();
    FtirCapture(const FtirCapture&) = delete;
    FtirCapture& operator=(const FtirCapture&) = delete;

    // /dev/videoN through V4L2, asking for size and rate (the camera may choose others).
    bool openCamera(int index, QSize size = QSize(640, 480), double fps = 30.0);
    bool openFile(const QString& path);
    void close();
    bool isOpen() const;
    bool isFile() const { return m_isFile; }

    // The next frame and its time in microseconds; false at the end or on error.
    bool read(cv::Mat* frame, qint64* timeUs);

    QSize frameSize() const;
    double fps() const { return m_fps; }
    qint64 frameCount() const; // -1 when unknown (a camera)
    qint64 framesRead() const { return m_read; }
    QString errorString() const { return m_error; }

private:
    std::unique_ptr<cv::VideoCapture> m_capture;
    QElapsedTimer m_clock;
    double m_fps = 30.0;
    qint64 m_read = 0;
    bool m_isFile = false;
    QString m_error;
};

} // namespace ug::input

// underglass-cli track: runs the FTIR tracker over a video file and prints its contacts as
// JSON Lines on stdout, in the very form of a session's contact events, so a tracked video
// can be inspected, diffed, or pasted into a session.
#include "CliCommand.h"
#include "CliUtil.h"

#include <input/ContactJson.h>
#include <input/FtirCalibration.h>
#include <input/FtirCapture.h>
#include <input/FtirTracker.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QTextStream>

#include <csignal>

#include <opencv2/core.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace ug::cli {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("cli", s);
}

bool parseCanvas(const QString& text, QSizeF* size)
{
    const QStringList parts = text.split(QLatin1Char('x'));
    bool ok1 = false, ok2 = false;
    double w = 0, h = 0;
    if (parts.size() == 2) {
        w = parts[0].toDouble(&ok1);
        h = parts[1].toDouble(&ok2);
    }
    if (!ok1 || !ok2 || !std::isfinite(w) || !std::isfinite(h) || w <= 0 || h <= 0 || w > 1e4 || h > 1e4)
        return false;
    *size = QSizeF(w, h);
    return true;
}
} // namespace

int runTrack(const QStringList& arguments)
{
    const QString command = QStringLiteral("track");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("Track fingers, brushes and tissue in an FTIR infrared video; print the contacts as JSON Lines."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("VIDEO"), tr("The infrared video (any format OpenCV reads)"));
    const QCommandLineOption calibration(QStringLiteral("calibration"),
                                         tr("Camera-to-canvas calibration (JSON, as saved by Underglass)"),
                                         QStringLiteral("FILE"));
    const QCommandLineOption canvas(QStringLiteral("canvas-mm"),
                                    tr("Canvas size in mm when there is no calibration (default: 1 mm per pixel)"),
                                    QStringLiteral("WxH"));
    const QCommandLineOption noFootprints(QStringLiteral("no-footprints"), tr("Leave the footprint masks out"));
    parser.addOptions({calibration, canvas, noFootprints});
    if (!parser.parse(arguments))
        return usageError(command, parser.errorText());
    if (parser.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << helpText(parser, arguments.value(0));
        return ExitOk;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1)
        return usageError(command, tr("expected exactly one VIDEO"));
    QSizeF canvasMm;
    if (parser.isSet(canvas) && !parseCanvas(parser.value(canvas), &canvasMm))
        return usageError(command,
                          tr("--canvas-mm '%1' is not a positive WxH in millimetres (e.g. 400x300)").arg(parser.value(canvas)));

    input::FtirCapture capture;
    if (!capture.openFile(positional.first()))
        return fail(capture.errorString());
    const QSize frame = capture.frameSize();

    input::FtirCalibration cal(QSizeF(frame), parser.isSet(canvas) ? canvasMm : QSizeF(frame));
    if (parser.isSet(calibration)) {
        if (!cal.loadFile(parser.value(calibration)))
            return fail(cal.errorString());
        if (parser.isSet(canvas) && cal.canvasSizeMm() != canvasMm)
            return usageError(command, tr("the calibration is for a %1 x %2 mm canvas, not %3")
                                           .arg(cal.canvasSizeMm().width())
                                           .arg(cal.canvasSizeMm().height())
                                           .arg(parser.value(canvas)));
        if (cal.cameraSizePx() != QSizeF(frame))
            return fail(tr("%1: the calibration is for a %2 x %3 camera, the video is %4 x %5")
                            .arg(parser.value(calibration))
                            .arg(cal.cameraSizePx().width())
                            .arg(cal.cameraSizePx().height())
                            .arg(frame.width())
                            .arg(frame.height()));
    }

    input::FtirTracker tracker;
    tracker.setCalibration(cal);
    ProgressPrinter::installSignalHandlers();
    // Its output is the contacts on stdout and it writes no file: a reader that goes away
    // (`| head`) ends it, as it ends any filter.
    std::signal(SIGPIPE, SIG_DFL);
    const bool footprints = !parser.isSet(noFootprints);
    const qint64 total = capture.frameCount();
    QTextStream err(stderr);
    std::FILE* out = stdout;
    int writeError = 0; // errno of the first write that failed
    const auto print = [out, footprints, &writeError](const input::Contact& c) {
        if (writeError != 0)
            return;
        QJsonObject o = input::ContactJson::toJson(c);
        if (!footprints)
            o.remove(QStringLiteral("footprint"));
        QByteArray line = QJsonDocument(o).toJson(QJsonDocument::Compact);
        line += '\n';
        errno = 0;
        if (std::fwrite(line.constData(), 1, size_t(line.size()), out) != size_t(line.size()))
            writeError = errno != 0 ? errno : EIO;
    };
    cv::Mat image;
    qint64 t = 0;
    qint64 contacts = 0;
    int lastDecile = -1;
    while (!ProgressPrinter::interrupted() && writeError == 0 && capture.read(&image, &t)) {
        for (const input::Contact& c : tracker.process(image, t)) {
            print(c);
            ++contacts;
        }
        const qint64 n = capture.framesRead();
        if (total > 0) {
            const int decile = int(10 * n / total);
            if (decile != lastDecile) {
                lastDecile = decile;
                err << tr("track: frame %1 of %2 (%3%)").arg(n).arg(total).arg(100 * n / total) << Qt::endl;
            }
        } else if (n % 100 == 0) {
            err << tr("track: frame %1").arg(n) << Qt::endl;
        }
    }
    if (capture.framesRead() == 0)
        return fail(tr("%1: %2").arg(positional.first(), capture.errorString()));
    // End every open contact, so the stream is a complete one (also after Ctrl+C).
    for (const input::Contact& c : tracker.finish(t)) {
        print(c);
        ++contacts;
    }
    errno = 0;
    if (std::fflush(out) != 0 && writeError == 0)
        writeError = errno != 0 ? errno : EIO;
    if (std::ferror(out) && writeError == 0)
        writeError = EIO;
    if (writeError != 0)
        return fail(tr("stdout: cannot write: %1").arg(QString::fromLocal8Bit(std::strerror(writeError))));
    err << tr("track: %1 frames, %2 contact events%3")
               .arg(capture.framesRead())
               .arg(contacts)
               .arg(ProgressPrinter::interrupted() ? tr(" (interrupted)") : QString())
        << Qt::endl;
    // As replay: stopped work is failed work (the contacts on stdout are the first frames' only).
    if (ProgressPrinter::interrupted())
        return fail(
            tr("interrupted; stdout has the contacts of the first %1 frames only").arg(capture.framesRead()));
    return ExitOk;
}

} // namespace ug::cli

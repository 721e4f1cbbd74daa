#include "CameraTableDialog.h"

#include <input/Contact.h>
#include <input/UsbDiscovery.h>
#include <ftir/FtirSource.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QSettings>
#include <QVBoxLayout>

namespace ug::ui {

CameraTableDialog::CameraTableDialog(input::FtirSource* source, input::UsbDiscovery* usb, QWidget* parent)
    : QDialog(parent), m_source(source), m_usb(usb)
{
    setWindowTitle(tr("Camera Table"));
    setObjectName(QStringLiteral("cameraTableDialog"));
    auto* v = new QVBoxLayout(this);

    auto* src = new QGroupBox(tr("Camera"), this);
    auto* sf = new QFormLayout(src);
    m_useCamera = new QRadioButton(tr("Live camera"), src);
    m_useCamera->setObjectName(QStringLiteral("useCamera"));
    m_camera = new QComboBox(src);
    m_camera->setObjectName(QStringLiteral("cameraDevice"));
    sf->addRow(m_useCamera, m_camera);
    m_useFile = new QRadioButton(tr("Recorded video"), src);
    m_useFile->setObjectName(QStringLiteral("useVideoFile"));
    auto* fileRow = new QHBoxLayout;
    m_file = new QLineEdit(src);
    m_file->setObjectName(QStringLiteral("videoFile"));
    m_file->setPlaceholderText(tr("an infrared recording of the table (.mkv, .avi, .mp4)"));
    auto* browse = new QPushButton(tr("Browse…"), src);
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browse);
    sf->addRow(m_useFile, fileRow);
    v->addWidget(src);

    auto* cal = new QGroupBox(tr("Calibration"), this);
    auto* cv = new QVBoxLayout(cal);
    m_calibrationLabel = new QLabel(cal);
    m_calibrationLabel->setObjectName(QStringLiteral("calibrationStatus"));
    m_calibrationLabel->setWordWrap(true);
    cv->addWidget(m_calibrationLabel);
    auto* calRow = new QHBoxLayout;
    m_calibrate = new QPushButton(tr("Calibrate…"), cal);
    m_calibrate->setObjectName(QStringLiteral("calibrate"));
    m_calibrate->setToolTip(tr("Touch the canvas's corners on the glass in turn: top left, top right, bottom right, "
                               "bottom left, holding each still for half a second"));
    auto* load = new QPushButton(tr("Load…"), cal);
    auto* save = new QPushButton(tr("Save…"), cal);
    auto* reset = new QPushButton(tr("Reset"), cal);
    reset->setToolTip(tr("Forget the fit: the whole camera frame maps onto the whole canvas"));
    for (QPushButton* b : {m_calibrate, load, save, reset})
        calRow->addWidget(b);
    cv->addLayout(calRow);
    v->addWidget(cal);

    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("cameraStatus"));
    m_status->setWordWrap(true);
    v->addWidget(m_status);
    auto* buttons = new QDialogButtonBox(this);
    m_start = buttons->addButton(tr("Start"), QDialogButtonBox::ActionRole);
    m_start->setObjectName(QStringLiteral("cameraStart"));
    buttons->addButton(QDialogButtonBox::Close);
    v->addWidget(buttons);

    connect(browse, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Infrared Recording"), m_file->text(),
                                                       tr("Videos (*.mkv *.avi *.mp4 *.mov);;All files (*)"));
        if (!f.isEmpty())
            useVideoFile(f);
    });
    connect(m_start, &QPushButton::clicked, this, [this] {
        if (m_source->isRunning())
            stop();
        else
            start();
    });
    connect(m_calibrate, &QPushButton::clicked, this, &CameraTableDialog::startCalibration);
    connect(load, &QPushButton::clicked, this, &CameraTableDialog::loadCalibration);
    connect(save, &QPushButton::clicked, this, &CameraTableDialog::saveCalibration);
    connect(reset, &QPushButton::clicked, this, &CameraTableDialog::resetCalibration);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::hide);
    connect(m_useCamera, &QRadioButton::toggled, this, &CameraTableDialog::updateUi);
    connect(m_source, &input::InputSource::runningChanged, this, &CameraTableDialog::updateUi);
    connect(m_source, &input::InputSource::errorOccurred, this, [this](const QString& e) {
        setStatus(tr("The camera table stopped: %1").arg(e));
        updateUi();
    });
    connect(m_source, &input::FtirSource::cameraSizeKnown, this, [this](const QSize& s) { m_cameraSize = s; });
    connect(m_source, &input::FtirSource::cameraPointsReady, this, &CameraTableDialog::onCameraPoints);
    connect(m_source, &input::InputSource::contactReady, this, [this](const input::Contact& c) {
        if (c.phase == input::ContactPhase::Down)
            ++m_contacts;
    });
    connect(m_source, &input::FtirSource::finished, this, [this] {
        setStatus(tr("The recording ended after %n touch(es).", nullptr, m_contacts));
        updateUi();
    });
    if (m_usb) {
        connect(m_usb, &input::UsbDiscovery::deviceArrived, this, &CameraTableDialog::refreshDevices);
        connect(m_usb, &input::UsbDiscovery::deviceLeft, this, &CameraTableDialog::refreshDevices);
    }

    const QVariantMap s = m_source->settings();
    m_file->setText(s.value(QStringLiteral("videoFile")).toString());
    (m_file->text().isEmpty() ? m_useCamera : m_useFile)->setChecked(true);
    setStatus(m_source->errorString()); // a setting restoreSettings() refused, or why the last run ended
    refreshDevices();
    updateUi();
}

void CameraTableDialog::setCanvasSizeMm(QSizeF mm)
{
    m_canvasMm = mm;
    input::FtirCalibration c = m_source->calibration();
    if (!c.isFitted() || c.canvasSizeMm() != mm) {
        // A fit belongs to a canvas size; another canvas starts unfitted (and says so).
        m_source->setCalibration(input::FtirCalibration(c.cameraSizePx().isEmpty() ? QSizeF(640, 480) : c.cameraSizePx(), mm));
    }
    updateUi();
}

void CameraTableDialog::refreshDevices()
{
    const int keep = m_source->cameraIndex();
    m_camera->clear();
    // V4L2 nodes: /dev/videoN, with the USB cameras' names next to them where known.
    QStringList names;
    if (m_usb)
        for (const input::UsbDeviceInfo& d : m_usb->devices(input::UsbDeviceInfo::Category::Camera))
            names << d.displayName();
    const QStringList nodes = QDir(QStringLiteral("/dev")).entryList({QStringLiteral("video*")}, QDir::System, QDir::Name);
    for (const QString& n : nodes) {
        bool ok = false;
        const int index = n.mid(5).toInt(&ok);
        if (ok)
            m_camera->addItem(QStringLiteral("/dev/%1").arg(n), index);
    }
    if (m_camera->count() == 0)
        m_camera->addItem(tr("no camera found (/dev/video0)"), 0);
    if (!names.isEmpty())
        m_camera->setToolTip(tr("USB cameras: %1").arg(names.join(QStringLiteral(", "))));
    else if (m_usb)
        m_camera->setToolTip(m_usb->statusMessage());
    const int at = m_camera->findData(keep);
    if (at >= 0)
        m_camera->setCurrentIndex(at);
}

void CameraTableDialog::useVideoFile(const QString& path)
{
    m_file->setText(path);
    m_useFile->setChecked(true);
}

void CameraTableDialog::useCamera(int index)
{
    const int at = m_camera->findData(index);
    if (at >= 0)
        m_camera->setCurrentIndex(at);
    m_useCamera->setChecked(true);
    m_source->setCameraIndex(index);
}

bool CameraTableDialog::start()
{
    if (m_useFile->isChecked()) {
        const QString f = m_file->text().trimmed();
        if (!QFileInfo(f).isFile()) {
            setStatus(tr("'%1' is not a video file").arg(f));
            return false;
        }
        m_source->setVideoFile(f);
    } else {
        m_source->setVideoFile(QString());
        m_source->setCameraIndex(m_camera->currentData().toInt());
    }
    m_contacts = 0;
    if (!m_source->start()) {
        setStatus(tr("The camera table did not start: %1").arg(m_source->errorString()));
        updateUi();
        return false;
    }
    saveSettings(m_source);
    setStatus(m_useFile->isChecked() ? tr("Playing %1 as the table's camera").arg(QFileInfo(m_file->text()).fileName())
                                     : tr("Watching %1").arg(m_camera->currentText()));
    updateUi();
    return true;
}

void CameraTableDialog::stop()
{
    m_source->stop();
    m_calibrator.reset();
    setStatus(tr("Stopped after %n touch(es).", nullptr, m_contacts));
    updateUi();
}

void CameraTableDialog::startCalibration()
{
    if (!m_source->isRunning() && !start())
        return;
    m_calibrator.emplace(m_cameraSize.isEmpty() ? QSizeF(640, 480) : QSizeF(m_cameraSize), m_canvasMm);
    setStatus(tr("Calibrating: touch the top left corner of the canvas on the glass and hold still."));
    updateUi();
}

void CameraTableDialog::onCameraPoints(const QList<QPointF>& points)
{
    if (!m_calibrator)
        return;
    if (!m_calibrator->feed(points))
        return;
    static const char* const kNext[] = {QT_TR_NOOP("Now the top right corner."), QT_TR_NOOP("Now the bottom right corner."),
                                        QT_TR_NOOP("Now the bottom left corner.")};
    const int done = m_calibrator->cornersDone();
    if (done < 4) {
        setStatus(tr("Corner %1 of 4 taken. %2").arg(done).arg(tr(kNext[done - 1])));
        return;
    }
    const input::FtirCalibration c = m_calibrator->calibration();
    m_calibrator.reset();
    if (!c.isFitted()) {
        setStatus(tr("The corners do not make a canvas (%1); calibrate again.").arg(c.errorString()));
    } else {
        m_source->setCalibration(c);
        saveSettings(m_source);
        setStatus(tr("Calibrated: the four corners fit within %1 mm.")
                      .arg(QLocale().toString(c.residualMm(), 'f', 2)));
    }
    updateUi();
}

void CameraTableDialog::loadCalibration()
{
    const QString f = QFileDialog::getOpenFileName(this, tr("Load Calibration"), QString(), tr("Calibrations (*.json)"));
    if (!f.isEmpty())
        loadCalibrationFile(f);
}

bool CameraTableDialog::loadCalibrationFile(const QString& path)
{
    input::FtirCalibration c;
    if (!c.loadFile(path)) {
        setStatus(c.errorString()); // names the file already
        return false;
    }
    m_source->setCalibration(c);
    saveSettings(m_source);
    setStatus(tr("Calibration loaded from %1").arg(QFileInfo(path).fileName()));
    updateUi();
    return true;
}

void CameraTableDialog::saveCalibration()
{
    const QString f = QFileDialog::getSaveFileName(this, tr("Save Calibration"), QStringLiteral("table-calibration.json"),
                                                   tr("Calibrations (*.json)"));
    if (f.isEmpty())
        return;
    const input::FtirCalibration c = m_source->calibration();
    setStatus(c.saveFile(f) ? tr("Calibration saved to %1").arg(QFileInfo(f).fileName()) : c.errorString());
}

void CameraTableDialog::resetCalibration()
{
    m_source->setCalibration(input::FtirCalibration(m_cameraSize.isEmpty() ? QSizeF(640, 480) : QSizeF(m_cameraSize), m_canvasMm));
    saveSettings(m_source);
    updateUi();
}

void CameraTableDialog::setStatus(const QString& text)
{
    m_status->setText(text);
}

QString CameraTableDialog::statusText() const
{
    return m_status->text();
}

void CameraTableDialog::updateUi()
{
    const bool running = m_source->isRunning();
    m_start->setText(running ? tr("Stop") : tr("Start"));
    m_camera->setEnabled(m_useCamera->isChecked() && !running);
    m_file->setEnabled(m_useFile->isChecked() && !running);
    const input::FtirCalibration c = m_source->calibration();
    m_calibrationLabel->setText(
        c.isFitted()
            ? tr("Calibrated from four corners (mean error %1 mm).")
                  .arg(QLocale().toString(c.residualMm(), 'f', 2))
            : tr("Not calibrated: the whole camera frame is mapped onto the whole canvas. Calibrate for a "
                 "table whose camera sees more than the canvas or sees it at an angle."));
    m_calibrate->setEnabled(!isCalibrating());
}

void CameraTableDialog::restoreSettings(input::FtirSource* source)
{
    QSettings q;
    const QVariantMap s = q.value(QStringLiteral("ftir/settings")).toMap();
    if (s.isEmpty())
        return;
    // Said at once (nothing else listens this early) and kept as the source's error, which
    // the dialog shows when it opens.
    const QMetaObject::Connection said =
        QObject::connect(source, &input::InputSource::errorOccurred, source,
                         [](const QString& e) { qWarning("%s", qPrintable(e)); });
    source->setSettings(s, q.fileName());
    QObject::disconnect(said);
}

void CameraTableDialog::saveSettings(const input::FtirSource* source)
{
    QSettings().setValue(QStringLiteral("ftir/settings"), source->settings());
}

} // namespace ug::ui

#pragma once
// Input > Camera Table: the FTIR camera table as an input source. Choose a V4L2 camera (the
// USB cameras discovery lists, and /dev/video*) or a recorded video, start and stop it, and
// calibrate it: touch the canvas's four corners on the glass in turn and hold still; the
// fitted camera-to-canvas homography is kept in the settings and can be saved to and loaded
// from a file (`underglass-cli track --calibration` reads the same file). Not modal: the
// artist paints on the table while it is open. Contacts go to the router like every other
// source's, so they are recorded and replayed the same way.
#include <input/FtirCalibration.h>
#include <input/FtirCornerCalibrator.h>

#include <QDialog>
#include <QSize>
#include <QSizeF>

#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;

namespace ug::input {
class FtirSource;
class UsbDiscovery;
}

namespace ug::ui {

class CameraTableDialog : public QDialog
{
    Q_OBJECT
public:
    CameraTableDialog(input::FtirSource* source, input::UsbDiscovery* usb, QWidget* parent = nullptr);

    // The canvas the table maps onto (the project's size in mm).
    void setCanvasSizeMm(QSizeF mm);
    // Source choice without the widgets (tests, scripts).
    void useVideoFile(const QString& path);
    void useCamera(int index);
    // Load… without the file dialog: false with the reason (naming the file) in the status line.
    bool loadCalibrationFile(const QString& path);
    bool start();   // false with the reason in the status line
    void stop();
    void startCalibration();
    bool isCalibrating() const { return m_calibrator.has_value(); }
    QString statusText() const;

    // The source's settings (device, tracker, calibration) in QSettings group "ftir". What is
    // refused on restore is said naming the settings file (a warning, and the source's error).
    static void restoreSettings(input::FtirSource* source);
    static void saveSettings(const input::FtirSource* source);

private:
    void refreshDevices();
    void updateUi();
    void onCameraPoints(const QList<QPointF>& points);
    void loadCalibration();
    void saveCalibration();
    void resetCalibration();
    void setStatus(const QString& text);

    input::FtirSource* m_source;
    input::UsbDiscovery* m_usb;
    QSizeF m_canvasMm{200, 150};
    QSize m_cameraSize;
    std::optional<input::FtirCornerCalibrator> m_calibrator;
    QRadioButton* m_useCamera;
    QRadioButton* m_useFile;
    QComboBox* m_camera;
    QLineEdit* m_file;
    QLabel* m_calibrationLabel;
    QLabel* m_status;
    QPushButton* m_start;
    QPushButton* m_calibrate;
    int m_contacts = 0;
};

} // namespace ug::ui

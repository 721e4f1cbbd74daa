#pragma once
// Watches the USB bus for cameras and tablets so the application can offer the FTIR source
// when a camera arrives and drop it when it leaves. Uses libusb hotplug where the platform
// supports it, and polls otherwise; either way a rescan is diffed into deviceArrived() /
// deviceLeft(). A scan that fails keeps the devices the last good one found (and says so):
// only a scan that worked and no longer finds a device makes it leave. When there is nothing
// to find, statusMessage() says why in plain words.
#include "UsbScan.h"

#include <QObject>

#include <functional>

class QTimer;

namespace ug::input {

class UsbDiscovery : public QObject
{
    Q_OBJECT

public:
    using Scanner = std::function<UsbScan()>;

    explicit UsbDiscovery(QObject* parent = nullptr);
    ~UsbDiscovery() override;

    // Replaces libusb (tests); must be set before start().
    void setScanner(Scanner scanner);
    void setPollIntervalMs(int ms);
    int pollIntervalMs() const { return m_pollMs; }
    // Tries libusb hotplug when true (the default) and a libusb scanner is in use.
    void setHotplugEnabled(bool enabled) { m_hotplugWanted = enabled; }

    void start();
    void stop();
    bool isWatching() const;
    bool usesHotplug() const { return m_hotplugCtx != nullptr; }

    // Scans now and emits the differences; returns the scan's status.
    UsbScan::Status rescan();

    QList<UsbDeviceInfo> devices() const { return m_devices; }
    QList<UsbDeviceInfo> devices(UsbDeviceInfo::Category category) const;
    UsbScan::Status status() const { return m_status; }
    // Translated whole sentences for the device dialog or the status bar.
    QString statusMessage() const;

Q_SIGNALS:
    void deviceArrived(const ug::input::UsbDeviceInfo& device);
    void deviceLeft(const ug::input::UsbDeviceInfo& device);
    void statusChanged(const QString& message);

private:
    bool startHotplug();
    void stopHotplug();
    void pumpHotplug();

    Scanner m_scanner;
    bool m_customScanner = false;
    bool m_hotplugWanted = true;
    int m_pollMs = 2000;
    QTimer* m_timer = nullptr;
    void* m_hotplugCtx = nullptr; // libusb_context*
    int m_hotplugHandle = 0;
    bool m_dirty = false;
    QList<UsbDeviceInfo> m_devices;
    UsbScan::Status m_status = UsbScan::Status::Ok;
    QString m_problem;
    bool m_scanned = false;
    bool m_scannedOk = false; // a scan has worked: m_devices is what it found
    QString m_lastMessage;

    friend int usbHotplugCallback(void*, void*, int, void*);
};

} // namespace ug::input

#pragma once
// One look at the USB bus: the devices found, or why none could be found. UsbDiscovery diffs
// successive scans into arrive/leave notifications; tests provide scans of their own.
#include "UsbDeviceInfo.h"

#include <QCoreApplication>

namespace ug::input {

struct UsbScan
{
    Q_DECLARE_TR_FUNCTIONS(ug::input::UsbScan)

public:
    enum class Status : quint8 {
        Ok,          // the bus could be read (the list may still hold no camera or tablet)
        Unavailable, // no USB support here (no bus, no libusb backend)
        NoPermission // the bus exists but may not be read by this user
    };
    Status status = Status::Ok;
    QString problem; // for Unavailable / NoPermission: what libusb said
    QList<UsbDeviceInfo> devices;

    // Scans with libusb (every device, classified).
    static UsbScan scanLibusb();
};

} // namespace ug::input

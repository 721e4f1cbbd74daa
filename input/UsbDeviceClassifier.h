#pragma once
// Decides whether a USB device is a camera (for the FTIR source) or a tablet, from its
// descriptors alone: the USB video class, the known vendor-specific infrared cameras, and
// HID devices of the tablet makers or with a pen/tablet name.
#include "UsbDeviceInfo.h"

namespace ug::input {

class UsbDeviceClassifier
{
public:
    static constexpr quint8 kClassHid = 0x03;
    static constexpr quint8 kClassVideo = 0x0e;

    static UsbDeviceInfo::Category classify(const UsbDeviceInfo& device);
    static bool isTabletVendor(quint16 vendorId);
};

} // namespace ug::input

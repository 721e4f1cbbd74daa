#include "UsbDeviceClassifier.h"

#include <algorithm>
#include <array>
#include <utility>

namespace ug::input {

namespace {
// Cameras that do not announce the video class (their driver is vendor-specific).
constexpr std::array<std::pair<quint16, quint16>, 2> kKnownCameras = {{
    {0x1415, 0x2000}, // Sony PlayStation Eye (ov534), the classic 640x480 FTIR camera
    {0x05a9, 0x4519}, // OmniVision webcam (ov519) often rebuilt for infrared
}};

constexpr std::array<quint16, 7> kTabletVendors = {
    0x056a, // Wacom
    0x256c, // Huion / Gaomon
    0x28bd, // XP-Pen / UGEE
    0x0b57, // Hanvon
    0x5543, // UC-Logic
    0x172f, // Waltop
    0x2feb, // Veikk
};
} // namespace

bool UsbDeviceClassifier::isTabletVendor(quint16 vendorId)
{
    return std::find(kTabletVendors.begin(), kTabletVendors.end(), vendorId) != kTabletVendors.end();
}

UsbDeviceInfo::Category UsbDeviceClassifier::classify(const UsbDeviceInfo& d)
{
    const auto hasInterface = [&d](quint8 cls) { return d.deviceClass == cls || d.interfaceClasses.contains(cls); };
    if (hasInterface(kClassVideo))
        return UsbDeviceInfo::Category::Camera;
    for (const auto& [vid, pid] : kKnownCameras)
        if (d.vendorId == vid && d.productId == pid)
            return UsbDeviceInfo::Category::Camera;
    if (hasInterface(kClassHid)) {
        if (isTabletVendor(d.vendorId))
            return UsbDeviceInfo::Category::Tablet;
        const QString name = d.product.toLower();
        if (name.contains(QLatin1String("tablet")) || name.contains(QLatin1String("pen display"))
            || name.contains(QLatin1String("digitizer")) || name.contains(QLatin1String("stylus")))
            return UsbDeviceInfo::Category::Tablet;
    }
    return UsbDeviceInfo::Category::Other;
}

} // namespace ug::input

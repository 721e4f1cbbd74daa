#include "UsbDeviceInfo.h"

#include <QCoreApplication>

namespace ug::input {

QString UsbDeviceInfo::key() const
{
    return QStringLiteral("%1:%2 %3:%4")
        .arg(busNumber, 3, 10, QLatin1Char('0'))
        .arg(address, 3, 10, QLatin1Char('0'))
        .arg(vendorId, 4, 16, QLatin1Char('0'))
        .arg(productId, 4, 16, QLatin1Char('0'));
}

QString UsbDeviceInfo::displayName() const
{
    if (!product.isEmpty())
        return manufacturer.isEmpty() ? product : manufacturer + QLatin1Char(' ') + product;
    return QCoreApplication::translate("ug::input::UsbDeviceInfo", "USB device %1:%2")
        .arg(vendorId, 4, 16, QLatin1Char('0'))
        .arg(productId, 4, 16, QLatin1Char('0'));
}

QString categoryName(UsbDeviceInfo::Category category)
{
    switch (category) {
    case UsbDeviceInfo::Category::Camera:
        return QStringLiteral("camera");
    case UsbDeviceInfo::Category::Tablet:
        return QStringLiteral("tablet");
    case UsbDeviceInfo::Category::Other:
        break;
    }
    return QStringLiteral("other");
}

} // namespace ug::input

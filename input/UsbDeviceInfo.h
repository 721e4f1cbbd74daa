#pragma once
// A connected USB device as discovery reports it: ids, names, classes and what Underglass
// would use it for. Plain data, so classification is tested with synthetic descriptors.
#include <QList>
#include <QMetaType>
#include <QString>

namespace ug::input {

struct UsbDeviceInfo
{
    enum class Category : quint8 { Other, Camera, Tablet };

    quint16 vendorId = 0;
    quint16 productId = 0;
    quint8 busNumber = 0;
    quint8 address = 0;
    quint8 deviceClass = 0;
    QList<quint8> interfaceClasses; // bInterfaceClass of every interface of the active configuration
    QString manufacturer;           // empty when the strings could not be read
    QString product;
    bool permissionDenied = false;  // the device could not be opened to read its strings
    Category category = Category::Other;

    // "bus:address vid:pid", unique while the device stays connected.
    QString key() const;
    // The product name, or a vendor:product description when it could not be read.
    QString displayName() const;
    bool operator==(const UsbDeviceInfo& o) const = default;
};

QString categoryName(UsbDeviceInfo::Category category);

} // namespace ug::input

Q_DECLARE_METATYPE(ug::input::UsbDeviceInfo)

#include "UsbScan.h"

#include "UsbDeviceClassifier.h"

#include <QFileInfo>

#include <libusb.h>

namespace ug::input {

namespace {
QString readString(libusb_device_handle* handle, quint8 index)
{
    if (!handle || index == 0)
        return {};
    unsigned char buffer[256];
    const int n = libusb_get_string_descriptor_ascii(handle, index, buffer, sizeof buffer);
    if (n <= 0)
        return {};
    return QString::fromLatin1(reinterpret_cast<const char*>(buffer), n).trimmed();
}
} // namespace

UsbScan UsbScan::scanLibusb()
{
    UsbScan scan;
    libusb_context* ctx = nullptr;
    const int rc = libusb_init(&ctx);
    if (rc != LIBUSB_SUCCESS) {
        scan.status = rc == LIBUSB_ERROR_ACCESS ? Status::NoPermission : Status::Unavailable;
        scan.problem = QString::fromLatin1(libusb_strerror(libusb_error(rc)));
        return scan;
    }
    libusb_device** list = nullptr;
    const ssize_t count = libusb_get_device_list(ctx, &list);
    if (count < 0) {
        scan.status = count == LIBUSB_ERROR_ACCESS ? Status::NoPermission : Status::Unavailable;
        scan.problem = QString::fromLatin1(libusb_strerror(libusb_error(int(count))));
        libusb_exit(ctx);
        return scan;
    }
    for (ssize_t i = 0; i < count; ++i) {
        libusb_device* dev = list[i];
        libusb_device_descriptor desc{};
        if (libusb_get_device_descriptor(dev, &desc) != LIBUSB_SUCCESS)
            continue;
        UsbDeviceInfo info;
        info.vendorId = desc.idVendor;
        info.productId = desc.idProduct;
        info.busNumber = libusb_get_bus_number(dev);
        info.address = libusb_get_device_address(dev);
        info.deviceClass = desc.bDeviceClass;
        libusb_config_descriptor* config = nullptr;
        if (libusb_get_active_config_descriptor(dev, &config) == LIBUSB_SUCCESS
            || libusb_get_config_descriptor(dev, 0, &config) == LIBUSB_SUCCESS) {
            for (int k = 0; k < config->bNumInterfaces; ++k)
                for (int a = 0; a < config->interface[k].num_altsetting; ++a)
                    if (!info.interfaceClasses.contains(config->interface[k].altsetting[a].bInterfaceClass))
                        info.interfaceClasses.append(config->interface[k].altsetting[a].bInterfaceClass);
            libusb_free_config_descriptor(config);
        }
        libusb_device_handle* handle = nullptr;
        const int open = libusb_open(dev, &handle);
        if (open == LIBUSB_SUCCESS) {
            info.manufacturer = readString(handle, desc.iManufacturer);
            info.product = readString(handle, desc.iProduct);
            libusb_close(handle);
        } else if (open == LIBUSB_ERROR_ACCESS) {
            info.permissionDenied = true;
        }
        info.category = UsbDeviceClassifier::classify(info);
        scan.devices.append(info);
    }
    libusb_free_device_list(list, 1);
    libusb_exit(ctx);
#ifdef Q_OS_LINUX
    // libusb reports an empty bus when it cannot see one at all (containers, sandboxes) or may
    // not read it: say so, rather than "nothing connected".
    if (scan.devices.isEmpty()) {
        const QFileInfo bus(QStringLiteral("/dev/bus/usb"));
        if (!bus.exists()) {
            scan.status = Status::Unavailable;
            scan.problem = tr("there is no USB bus here: /dev/bus/usb does not exist");
        } else if (!bus.isReadable() || !bus.isExecutable()) {
            scan.status = Status::NoPermission;
            scan.problem = tr("/dev/bus/usb may not be read by this user");
        }
    }
#endif
    return scan;
}

} // namespace ug::input

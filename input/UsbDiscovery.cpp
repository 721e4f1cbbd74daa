#include "UsbDiscovery.h"

#include <QSet>
#include <QTimer>

#include <libusb.h>

namespace ug::input {

int usbHotplugCallback(void* /*ctx*/, void* /*device*/, int /*event*/, void* userData)
{
    // Runs inside libusb_handle_events on our thread: note it, rescan after the pump.
    static_cast<UsbDiscovery*>(userData)->m_dirty = true;
    return 0;
}

namespace {
int LIBUSB_CALL hotplugTrampoline(libusb_context* ctx, libusb_device* dev, libusb_hotplug_event event, void* user)
{
    return usbHotplugCallback(ctx, dev, int(event), user);
}
} // namespace

UsbDiscovery::UsbDiscovery(QObject* parent)
    : QObject(parent)
    , m_scanner(&UsbScan::scanLibusb)
    , m_timer(new QTimer(this))
{
    qRegisterMetaType<ug::input::UsbDeviceInfo>();
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (m_hotplugCtx)
            pumpHotplug();
        else
            rescan();
    });
}

UsbDiscovery::~UsbDiscovery()
{
    stop();
}

void UsbDiscovery::setScanner(Scanner scanner)
{
    m_scanner = std::move(scanner);
    m_customScanner = true;
}

void UsbDiscovery::setPollIntervalMs(int ms)
{
    m_pollMs = std::max(10, ms);
    if (m_timer->isActive() && !m_hotplugCtx)
        m_timer->start(m_pollMs);
}

void UsbDiscovery::start()
{
    rescan();
    if (m_hotplugWanted && !m_customScanner && m_status == UsbScan::Status::Ok && startHotplug()) {
        m_timer->start(100); // pumps libusb's events; scans only when something changed
        return;
    }
    m_timer->start(m_pollMs);
}

void UsbDiscovery::stop()
{
    m_timer->stop();
    stopHotplug();
}

bool UsbDiscovery::isWatching() const
{
    return m_timer->isActive();
}

bool UsbDiscovery::startHotplug()
{
    if (!libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG))
        return false;
    libusb_context* ctx = nullptr;
    if (libusb_init(&ctx) != LIBUSB_SUCCESS)
        return false;
    libusb_hotplug_callback_handle handle = 0;
    const int rc = libusb_hotplug_register_callback(ctx,
        libusb_hotplug_event(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED | LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
        LIBUSB_HOTPLUG_NO_FLAGS, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY,
        &hotplugTrampoline, this, &handle);
    if (rc != LIBUSB_SUCCESS) {
        libusb_exit(ctx);
        return false;
    }
    m_hotplugCtx = ctx;
    m_hotplugHandle = handle;
    return true;
}

void UsbDiscovery::stopHotplug()
{
    if (!m_hotplugCtx)
        return;
    auto* ctx = static_cast<libusb_context*>(m_hotplugCtx);
    libusb_hotplug_deregister_callback(ctx, m_hotplugHandle);
    libusb_exit(ctx);
    m_hotplugCtx = nullptr;
}

void UsbDiscovery::pumpHotplug()
{
    timeval zero{0, 0};
    libusb_handle_events_timeout_completed(static_cast<libusb_context*>(m_hotplugCtx), &zero, nullptr);
    if (m_dirty) {
        m_dirty = false;
        rescan();
    }
}

UsbScan::Status UsbDiscovery::rescan()
{
    const UsbScan scan = m_scanner ? m_scanner() : UsbScan{};
    m_status = scan.status;
    m_problem = scan.problem;
    const QList<UsbDeviceInfo> before = m_devices;
    // A scan that failed (a bus busy for a moment, a permission being changed) says nothing
    // about the devices: they stay listed until a scan that worked no longer finds them.
    if (scan.status == UsbScan::Status::Ok) {
        m_devices = scan.devices;
        m_scannedOk = true;
    }
    const bool first = !m_scanned;
    m_scanned = true;

    QSet<QString> now, was;
    for (const UsbDeviceInfo& d : std::as_const(m_devices))
        now.insert(d.key());
    for (const UsbDeviceInfo& d : before)
        was.insert(d.key());
    for (const UsbDeviceInfo& d : before)
        if (!now.contains(d.key()))
            Q_EMIT deviceLeft(d);
    for (const UsbDeviceInfo& d : std::as_const(m_devices))
        if (!was.contains(d.key()))
            Q_EMIT deviceArrived(d);

    const QString message = statusMessage();
    if (first || message != m_lastMessage) {
        m_lastMessage = message;
        Q_EMIT statusChanged(message);
    }
    return m_status;
}

QList<UsbDeviceInfo> UsbDiscovery::devices(UsbDeviceInfo::Category category) const
{
    QList<UsbDeviceInfo> out;
    for (const UsbDeviceInfo& d : m_devices)
        if (d.category == category)
            out.append(d);
    return out;
}

QString UsbDiscovery::statusMessage() const
{
    // Whole sentences, each translated as one: a translator cannot reorder pieces.
    if (!m_scannedOk) {
        switch (m_status) {
        case UsbScan::Status::Unavailable:
            return tr("USB devices cannot be listed on this system (%1). Cameras and tablets may still work "
                      "through their system drivers.")
                .arg(m_problem);
        case UsbScan::Status::NoPermission:
            return tr("No permission to read the USB devices (%1). Install the Underglass udev rules or ask "
                      "your administrator for access.")
                .arg(m_problem);
        case UsbScan::Status::Ok:
            break;
        }
    }
    QStringList sentences;
    if (m_status != UsbScan::Status::Ok)
        sentences
            << tr("The last USB scan failed (%1); the devices found before stay listed until a scan works "
                  "again.")
                   .arg(m_problem);
    const int cameras = int(devices(UsbDeviceInfo::Category::Camera).size());
    const int tablets = int(devices(UsbDeviceInfo::Category::Tablet).size());
    if (cameras == 0 && tablets == 0)
        sentences << tr("No USB camera or tablet is connected. Connect one and it will appear here.");
    else if (tablets == 0)
        sentences << tr("%n USB camera(s) connected, no tablet.", nullptr, cameras);
    else if (cameras == 0)
        sentences << tr("%n USB tablet(s) connected, no camera.", nullptr, tablets);
    else
        sentences << tr("%n USB camera(s) connected.", nullptr, cameras)
                  << tr("%n USB tablet(s) connected.", nullptr, tablets);
    QStringList denied;
    for (const UsbDeviceInfo& d : m_devices)
        if (d.permissionDenied && d.category != UsbDeviceInfo::Category::Other)
            denied << d.displayName();
    if (!denied.isEmpty())
        sentences << tr("No permission to open %1; install the Underglass udev rules.")
                         .arg(denied.join(QStringLiteral(", ")));
    return sentences.join(QLatin1Char(' '));
}

} // namespace ug::input

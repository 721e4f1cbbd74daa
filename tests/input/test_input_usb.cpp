// USB discovery: classification from synthetic descriptors, arrive/leave notifications from
// successive scans, the clear messages for no devices / no permission / no USB, and the real
// libusb scan of this machine producing one of those messages instead of failing.
#include <input/UsbDeviceClassifier.h>
#include <input/UsbDiscovery.h>

#include <QSignalSpy>
#include <QTranslator>
#include <QtTest>

using namespace ug::input;

namespace {
UsbDeviceInfo device(quint16 vid, quint16 pid, quint8 cls, QList<quint8> interfaces, const char* product = "",
                     quint8 address = 1)
{
    UsbDeviceInfo d;
    d.vendorId = vid;
    d.productId = pid;
    d.deviceClass = cls;
    d.interfaceClasses = interfaces;
    d.product = QString::fromLatin1(product);
    d.busNumber = 1;
    d.address = address;
    d.category = UsbDeviceClassifier::classify(d);
    return d;
}

// Translates every UsbDiscovery text as «text», noting what it was asked for: a status made of
// whole translated sentences is then nothing but «...» parts.
class MarkingTranslator final : public QTranslator
{
public:
    bool isEmpty() const override { return false; }
    QString translate(const char* context, const char* source, const char* disambiguation,
                      int n) const override
    {
        Q_UNUSED(disambiguation)
        Q_UNUSED(n)
        if (qstrcmp(context, "ug::input::UsbDiscovery") != 0)
            return {};
        asked << QString::fromUtf8(source);
        return QStringLiteral("\u00ab%1\u00bb").arg(QString::fromUtf8(source));
    }
    mutable QStringList asked;
};
} // namespace

class TestInputUsb : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void classify_data()
    {
        QTest::addColumn<UsbDeviceInfo>("device");
        QTest::addColumn<QString>("expected");
        // A UVC webcam: composite device (0xEF) with a video interface.
        QTest::newRow("uvc webcam") << device(0x046d, 0x0825, 0xef, {0x0e, 0x0e, 0x01}) << QStringLiteral("camera");
        QTest::newRow("video class device") << device(0x1234, 0x0001, 0x0e, {}) << QStringLiteral("camera");
        // The PlayStation Eye announces a vendor class but is the classic FTIR camera.
        QTest::newRow("ps3 eye") << device(0x1415, 0x2000, 0x00, {0xff, 0x01}) << QStringLiteral("camera");
        QTest::newRow("wacom intuos") << device(0x056a, 0x0374, 0x00, {0x03, 0x03}) << QStringLiteral("tablet");
        QTest::newRow("huion") << device(0x256c, 0x006d, 0x00, {0x03}) << QStringLiteral("tablet");
        QTest::newRow("unknown pen display") << device(0x9999, 0x0001, 0x00, {0x03}, "Pen Display 13")
                                             << QStringLiteral("tablet");
        QTest::newRow("keyboard") << device(0x04d9, 0x0006, 0x00, {0x03}, "USB Keyboard") << QStringLiteral("other");
        // A Wacom-made device without HID is not a tablet (e.g. a firmware updater).
        QTest::newRow("wacom non-hid") << device(0x056a, 0x0001, 0xff, {0xff}) << QStringLiteral("other");
        QTest::newRow("hub") << device(0x1d6b, 0x0002, 0x09, {0x09}) << QStringLiteral("other");
    }

    void classify()
    {
        QFETCH(UsbDeviceInfo, device);
        QFETCH(QString, expected);
        QCOMPARE(categoryName(UsbDeviceClassifier::classify(device)), expected);
    }

    void arriveAndLeave()
    {
        UsbScan scan;
        scan.devices = {device(0x1d6b, 0x0002, 0x09, {0x09}, "hub", 1)};
        UsbDiscovery discovery;
        discovery.setScanner([&scan] { return scan; });
        QSignalSpy arrived(&discovery, &UsbDiscovery::deviceArrived);
        QSignalSpy left(&discovery, &UsbDiscovery::deviceLeft);
        QSignalSpy status(&discovery, &UsbDiscovery::statusChanged);
        discovery.setPollIntervalMs(20);
        discovery.start();
        QVERIFY(!discovery.usesHotplug()); // a custom scanner is polled
        QCOMPARE(arrived.size(), 1);
        QCOMPARE(discovery.statusMessage(),
                 QStringLiteral("No USB camera or tablet is connected. Connect one and it will appear here."));

        // A camera is plugged in: the poll notices it.
        scan.devices.append(device(0x1415, 0x2000, 0x00, {0xff}, "", 5));
        QTRY_COMPARE(arrived.size(), 2);
        const UsbDeviceInfo cam = arrived.last().at(0).value<UsbDeviceInfo>();
        QCOMPARE(cam.category, UsbDeviceInfo::Category::Camera);
        QCOMPARE(cam.displayName(), QStringLiteral("USB device 1415:2000"));
        QCOMPARE(discovery.devices(UsbDeviceInfo::Category::Camera).size(), 1);
        QCOMPARE(discovery.statusMessage(), QStringLiteral("1 USB camera(s) connected, no tablet."));
        QCOMPARE(left.size(), 0);

        // A tablet the user may not open.
        UsbDeviceInfo wacom = device(0x056a, 0x0374, 0x00, {0x03}, "", 6);
        wacom.permissionDenied = true;
        scan.devices.append(wacom);
        QCOMPARE(discovery.rescan(), UsbScan::Status::Ok);
        QCOMPARE(
            discovery.statusMessage(),
            QStringLiteral("1 USB camera(s) connected. 1 USB tablet(s) connected. No permission to open USB "
                           "device 056a:0374; install the Underglass udev rules."));

        // Unplugged: it leaves, once.
        scan.devices.removeAt(1);
        QTRY_COMPARE(left.size(), 1);
        QCOMPARE(left.last().at(0).value<UsbDeviceInfo>().key(), cam.key());
        QVERIFY(discovery.devices(UsbDeviceInfo::Category::Camera).isEmpty());
        discovery.rescan();
        QCOMPARE(left.size(), 1);
        QVERIFY(status.size() >= 3);
        discovery.stop();
        QVERIFY(!discovery.isWatching());
    }

    // A scan that fails for a moment keeps the devices found before (nothing leaves, and
    // nothing arrives again after), and says the scan failed; only a scan that works and no
    // longer lists a device makes it leave.
    void failedScanKeepsTheDevices()
    {
        UsbScan scan;
        scan.devices = {device(0x1415, 0x2000, 0x00, {0xff}, "", 5),
                        device(0x056a, 0x0374, 0x00, {0x03}, "", 6)};
        UsbDiscovery discovery;
        discovery.setScanner([&scan] { return scan; });
        QSignalSpy arrived(&discovery, &UsbDiscovery::deviceArrived);
        QSignalSpy left(&discovery, &UsbDiscovery::deviceLeft);
        QSignalSpy status(&discovery, &UsbDiscovery::statusChanged);
        QCOMPARE(discovery.rescan(), UsbScan::Status::Ok);
        QCOMPARE(arrived.size(), 2);

        UsbScan failed;
        failed.status = UsbScan::Status::NoPermission;
        failed.problem = QStringLiteral("Resource busy");
        std::swap(scan, failed);
        QCOMPARE(discovery.rescan(), UsbScan::Status::NoPermission);
        QCOMPARE(left.size(), 0);
        QCOMPARE(discovery.devices().size(), 2);
        QCOMPARE(discovery.devices(UsbDeviceInfo::Category::Camera).size(), 1);
        const QString said =
            QStringLiteral("The last USB scan failed (Resource busy); the devices found before stay "
                           "listed until a scan works again. 1 USB camera(s) connected. 1 USB "
                           "tablet(s) connected.");
        QCOMPARE(discovery.statusMessage(), said);
        QCOMPARE(status.last().at(0).toString(), said);

        // The bus is back, without the tablet: the tablet leaves, the camera stays, once.
        std::swap(scan, failed);
        scan.devices.removeAt(1);
        QCOMPARE(discovery.rescan(), UsbScan::Status::Ok);
        QCOMPARE(left.size(), 1);
        QCOMPARE(left.last().at(0).value<UsbDeviceInfo>().category, UsbDeviceInfo::Category::Tablet);
        QCOMPARE(arrived.size(), 2);
        QCOMPARE(discovery.statusMessage(), QStringLiteral("1 USB camera(s) connected, no tablet."));
    }

    // Each status is whole sentences, each translated as one (with its count as a plural):
    // never a sentence glued from translated pieces a translator could not reorder.
    void statusIsWholeTranslatedSentences()
    {
        MarkingTranslator translator;
        QCoreApplication::installTranslator(&translator);
        UsbScan scan;
        UsbDiscovery discovery;
        discovery.setScanner([&scan] { return scan; });
        UsbDeviceInfo denied = device(0x056a, 0x0374, 0x00, {0x03}, "", 6);
        denied.permissionDenied = true;
        const QList<QList<UsbDeviceInfo>> buses = {
            {},
            {device(0x1415, 0x2000, 0x00, {0xff}, "", 5)},
            {device(0x1415, 0x2000, 0x00, {0xff}, "", 5), device(0x046d, 0x0825, 0xef, {0x0e}, "", 7)},
            {device(0x256c, 0x006d, 0x00, {0x03}, "", 8)},
            {device(0x1415, 0x2000, 0x00, {0xff}, "", 5), denied},
        };
        QStringList messages;
        for (const QList<UsbDeviceInfo>& bus : buses) {
            scan.status = UsbScan::Status::Ok;
            scan.devices = bus;
            discovery.rescan();
            messages << discovery.statusMessage();
        }
        scan.status = UsbScan::Status::Unavailable;
        scan.problem = QStringLiteral("busy");
        discovery.rescan();
        messages << discovery.statusMessage();
        QCoreApplication::removeTranslator(&translator);

        static const QRegularExpression wholeSentences(
            QStringLiteral("^\u00ab[^\u00ab\u00bb]+\u00bb( \u00ab[^\u00ab\u00bb]+\u00bb)*$"));
        for (const QString& m : std::as_const(messages))
            QVERIFY2(wholeSentences.match(m).hasMatch(), qPrintable(m));
        for (const QString& source : std::as_const(translator.asked))
            QVERIFY2(source.endsWith(QLatin1Char('.')), qPrintable(source));
        QCOMPARE(messages.at(2), QStringLiteral("\u00ab2 USB camera(s) connected, no tablet.\u00bb"));
        QCOMPARE(messages.at(3), QStringLiteral("\u00ab1 USB tablet(s) connected, no camera.\u00bb"));
    }

    void messagesWhenNothingCanBeFound()
    {
        UsbScan scan;
        scan.status = UsbScan::Status::NoPermission;
        scan.problem = QStringLiteral("Access denied (insufficient permissions)");
        UsbDiscovery discovery;
        discovery.setScanner([&scan] { return scan; });
        QCOMPARE(discovery.rescan(), UsbScan::Status::NoPermission);
        QCOMPARE(discovery.statusMessage(),
                 QStringLiteral("No permission to read the USB devices (Access denied (insufficient permissions)). "
                                "Install the Underglass udev rules or ask your administrator for access."));
        QVERIFY(discovery.devices().isEmpty());
        scan.status = UsbScan::Status::Unavailable;
        scan.problem = QStringLiteral("Other error");
        discovery.rescan();
        QCOMPARE(discovery.statusMessage(),
                 QStringLiteral("USB devices cannot be listed on this system (Other error). Cameras and tablets may "
                                "still work through their system drivers."));
    }

    void realBusGivesAClearAnswer()
    {
        // Whatever this machine has (a sandbox usually has no USB bus at all), libusb's scan
        // must come back with a status and a sentence, never crash or hang.
        const UsbScan scan = UsbScan::scanLibusb();
        UsbDiscovery discovery;
        discovery.start();
        QCOMPARE(discovery.status(), scan.status);
        const QString message = discovery.statusMessage();
        qInfo("USB here: %s", qPrintable(message));
        QVERIFY(!message.isEmpty());
        if (scan.status != UsbScan::Status::Ok)
            QVERIFY(!scan.problem.isEmpty());
        if (discovery.devices(UsbDeviceInfo::Category::Camera).isEmpty()
            && discovery.devices(UsbDeviceInfo::Category::Tablet).isEmpty())
            QVERIFY(message.startsWith(QStringLiteral("No ")) || message.startsWith(QStringLiteral("USB devices cannot")));
#ifdef Q_OS_LINUX
        if (!QFileInfo::exists(QStringLiteral("/dev/bus/usb"))) {
            QCOMPARE(scan.status, UsbScan::Status::Unavailable);
            QCOMPARE(message, QStringLiteral("USB devices cannot be listed on this system (there is no USB bus here: "
                                             "/dev/bus/usb does not exist). Cameras and tablets may still work "
                                             "through their system drivers."));
        }
#endif
        discovery.stop();
    }
};

QTEST_GUILESS_MAIN(TestInputUsb)
#include "test_input_usb.moc"

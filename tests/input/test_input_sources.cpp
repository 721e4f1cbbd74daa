// The input plugins as the application meets them: discovered from metadata, created by
// id, and fed synthesized Qt events (mouse, tablet, touch) that must become the right
// contacts in canvas millimetres. Also the tool mapping that decides what a contact does.
#include <input/InputRegistry.h>
#include <input/InputSource.h>
#include <input/ToolMapper.h>
#include <touch/TouchSource.h>

#include <QGuiApplication>
#include <QMouseEvent>
#include <QPointingDevice>
#include <QSignalSpy>
#include <QTabletEvent>
#include <QTouchEvent>
#include <QWindow>
#include <QtTest>

#include <memory>

using namespace ug::input;

namespace {
// Widget px -> canvas mm: 0.5 mm per pixel, the canvas origin 20 px right and 10 px down.
QTransform view()
{
    QTransform t;
    t.scale(0.5, 0.5);
    t.translate(-20, -10);
    return t;
}

QList<Contact> contacts(const QSignalSpy& spy)
{
    QList<Contact> out;
    for (const QList<QVariant>& args : spy)
        out.append(args.at(0).value<Contact>());
    return out;
}

std::unique_ptr<InputSource> make(InputRegistry& registry, const QString& id)
{
    std::unique_ptr<InputSource> s(registry.create(id));
    if (s)
        s->setViewTransform(view());
    return s;
}
} // namespace

class TestInputSources : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void registryReadsMetadataBeforeLoading()
    {
        InputRegistry registry;
        QStringList ids;
        for (const InputSourceInfo& info : registry.available()) {
            ids << info.id;
            QCOMPARE(info.apiVersion, 1);
            QVERIFY(info.fileName.isEmpty()); // linked statically
            QVERIFY(!info.name.isEmpty());
        }
        ids.sort();
        QCOMPARE(ids, QStringList({QStringLiteral("ftir"), QStringLiteral("mouse"), QStringLiteral("tablet"),
                                   QStringLiteral("touch")}));
        QCOMPARE(registry.info(QStringLiteral("ftir")).kind, QStringLiteral("camera"));
        QCOMPARE(registry.info(QStringLiteral("touch")).kind, QStringLiteral("pointer"));
        QVERIFY(registry.rejected().isEmpty());
        for (const QString& id : std::as_const(ids)) {
            std::unique_ptr<InputSource> s(registry.create(id));
            QVERIFY2(s, qPrintable(registry.errorString()));
            QCOMPARE(s->id(), id);
        }
        QVERIFY(!registry.create(QStringLiteral("theremin")));
        QCOMPARE(registry.errorString(), QStringLiteral("no input source 'theremin' is installed"));
    }

    void mouse()
    {
        InputRegistry registry;
        auto source = make(registry, QStringLiteral("mouse"));
        QSignalSpy spy(source.get(), &InputSource::contactReady);
        QObject canvas; // attach() works on any QObject that receives the events
        source->attach(&canvas);
        const auto send = [&canvas](QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
                                    ulong ts) {
            QMouseEvent e(type, pos, pos, pos, button, buttons, Qt::NoModifier);
            e.setTimestamp(ts);
            return QCoreApplication::sendEvent(&canvas, &e);
        };
        QVERIFY(!send(QEvent::MouseMove, QPointF(30, 30), Qt::NoButton, Qt::NoButton, 5)); // hover: not ours
        QVERIFY(send(QEvent::MouseButtonPress, QPointF(40, 30), Qt::LeftButton, Qt::LeftButton, 10));
        QVERIFY(send(QEvent::MouseMove, QPointF(60, 30), Qt::NoButton, Qt::LeftButton, 20));
        QVERIFY(send(QEvent::MouseButtonRelease, QPointF(60, 50), Qt::LeftButton, Qt::NoButton, 30));
        QVERIFY(!send(QEvent::MouseButtonPress, QPointF(40, 30), Qt::RightButton, Qt::RightButton, 40));
        QVERIFY(send(QEvent::MouseButtonPress, QPointF(20, 10), Qt::LeftButton, Qt::LeftButton, 50));
        // Mouse events Qt synthesizes from touch are not counted twice.
        QMouseEvent synth(QEvent::MouseMove, QPointF(80, 80), QPointF(80, 80), QPointF(80, 80), Qt::NoButton,
                          Qt::LeftButton, Qt::NoModifier, Qt::MouseEventSynthesizedBySystem);
        QVERIFY(!source->handleEvent(&synth));

        const QList<Contact> c = contacts(spy);
        QCOMPARE(c.size(), 4);
        QCOMPARE(c[0].phase, ContactPhase::Down);
        QCOMPARE(c[1].phase, ContactPhase::Move);
        QCOMPARE(c[2].phase, ContactPhase::Up);
        QCOMPARE(c[0].positionMm, QPointF(10, 10));
        QCOMPARE(c[1].positionMm, QPointF(20, 10));
        QCOMPARE(c[2].positionMm, QPointF(20, 20));
        QCOMPARE(c[0].timeUs, qint64(10000));
        QCOMPARE(c[1].velocityMmPerS, QPointF(1000, 0)); // 10 mm in 10 ms
        QCOMPARE(c[0].id, c[2].id);
        QVERIFY(c[3].id != c[0].id); // a new press is a new contact
        QCOMPARE(c[3].positionMm, QPointF(0, 0));
        QCOMPARE(c[0].tool, ToolHint::Mouse);
        QCOMPARE(c[0].pressure, 1.0);
        source->detach();
        QVERIFY(!send(QEvent::MouseButtonRelease, QPointF(0, 0), Qt::LeftButton, Qt::NoButton, 60));
    }

    // A release that never reaches the canvas (a popup took the grab mid-stroke) ends that
    // contact where it was last seen; the next press is a stroke of its own, not a line from
    // the old one.
    void mouseReleaseLostMidStroke()
    {
        InputRegistry registry;
        auto mouse = make(registry, QStringLiteral("mouse"));
        QSignalSpy spy(mouse.get(), &InputSource::contactReady);
        const auto send = [&mouse](QEvent::Type type, QPointF pos, Qt::MouseButton button,
                                   Qt::MouseButtons buttons, ulong ts) {
            QMouseEvent e(type, pos, pos, pos, button, buttons, Qt::NoModifier);
            e.setTimestamp(ts);
            return mouse->handleEvent(&e);
        };
        QVERIFY(send(QEvent::MouseButtonPress, QPointF(40, 30), Qt::LeftButton, Qt::LeftButton, 10));
        QVERIFY(send(QEvent::MouseMove, QPointF(60, 30), Qt::NoButton, Qt::LeftButton, 20));
        QVERIFY(send(QEvent::MouseButtonPress, QPointF(100, 30), Qt::LeftButton, Qt::LeftButton, 40));
        QVERIFY(send(QEvent::MouseButtonDblClick, QPointF(100, 30), Qt::LeftButton, Qt::LeftButton, 41));
        QVERIFY(!send(QEvent::MouseMove, QPointF(120, 30), Qt::NoButton, Qt::NoButton, 50)); // a hover
        QList<Contact> c = contacts(spy);
        QCOMPARE(c.size(), 5);
        QCOMPARE(c[2].phase, ContactPhase::Up);
        QCOMPARE(c[2].id, c[0].id);
        QCOMPARE(c[2].positionMm, QPointF(20, 10));
        QCOMPARE(c[3].phase, ContactPhase::Down);
        QVERIFY(c[3].id != c[0].id);
        QCOMPARE(c[3].positionMm, QPointF(40, 10));
        QCOMPARE(c[4].phase, ContactPhase::Up);
        QCOMPARE(c[4].id, c[3].id);
        QCOMPARE(c[4].positionMm, QPointF(40, 10));
    }

    void tabletReleaseLostMidStroke()
    {
        InputRegistry registry;
        auto tablet = make(registry, QStringLiteral("tablet"));
        QSignalSpy tspy(tablet.get(), &InputSource::contactReady);
        const QPointingDevice pen(
            QStringLiteral("pen"), 12, QInputDevice::DeviceType::Stylus, QPointingDevice::PointerType::Pen,
            QInputDevice::Capability::Position | QInputDevice::Capability::Pressure, 1, 2);
        const auto pen_ = [&tablet, &pen](QEvent::Type type, QPointF pos, qreal pressure) {
            QTabletEvent e(type, &pen, pos, pos, pressure, 0.0f, 0.0f, 0.0f, 0.0, 0.0f, Qt::NoModifier,
                           type == QEvent::TabletMove ? Qt::NoButton : Qt::LeftButton, Qt::LeftButton);
            return tablet->handleEvent(&e);
        };
        QVERIFY(pen_(QEvent::TabletPress, QPointF(40, 30), 0.5));
        QVERIFY(pen_(QEvent::TabletMove, QPointF(60, 30), 0.6));
        QVERIFY(pen_(QEvent::TabletPress, QPointF(100, 30), 0.4));
        const QList<Contact> c = contacts(tspy);
        QCOMPARE(c.size(), 4);
        QCOMPARE(c[2].phase, ContactPhase::Up);
        QCOMPARE(c[2].id, c[0].id);
        QCOMPARE(c[2].positionMm, QPointF(20, 10));
        QCOMPARE(c[2].pressure, 0.0);
        QCOMPARE(c[3].phase, ContactPhase::Down);
        QVERIFY(c[3].id != c[0].id);
        QCOMPARE(c[3].positionMm, QPointF(40, 10));
        QCOMPARE(c[3].pressure, 0.4);
    }

    void tablet()
    {
        InputRegistry registry;
        auto source = make(registry, QStringLiteral("tablet"));
        QSignalSpy spy(source.get(), &InputSource::contactReady);
        const auto caps = QInputDevice::Capability::Position | QInputDevice::Capability::Pressure
            | QInputDevice::Capability::XTilt | QInputDevice::Capability::YTilt | QInputDevice::Capability::Rotation;
        const QPointingDevice pen(QStringLiteral("pen"), 11, QInputDevice::DeviceType::Stylus,
                                  QPointingDevice::PointerType::Pen, caps, 1, 2);
        const QPointingDevice eraser(QStringLiteral("eraser"), 11, QInputDevice::DeviceType::Stylus,
                                     QPointingDevice::PointerType::Eraser, caps, 1, 2);
        const auto send = [&source](const QPointingDevice* dev, QEvent::Type type, QPointF pos, qreal pressure,
                                    float tx, float ty, qreal rotation) {
            QTabletEvent e(type, dev, pos, pos, pressure, tx, ty, 0.0f, rotation, 0.0f, Qt::NoModifier,
                           type == QEvent::TabletMove ? Qt::NoButton : Qt::LeftButton,
                           type == QEvent::TabletRelease ? Qt::NoButton : Qt::LeftButton);
            return source->handleEvent(&e);
        };
        QVERIFY(!send(&pen, QEvent::TabletMove, QPointF(40, 30), 0.0, 0, 0, 0)); // hovering
        QVERIFY(send(&pen, QEvent::TabletPress, QPointF(40, 30), 0.25, 10.0f, -20.0f, 45.0));
        QVERIFY(send(&pen, QEvent::TabletMove, QPointF(42, 30), 0.75, 12.0f, -22.0f, 50.0));
        QVERIFY(send(&pen, QEvent::TabletRelease, QPointF(42, 30), 0.0, 12.0f, -22.0f, 50.0));
        QVERIFY(send(&eraser, QEvent::TabletPress, QPointF(100, 100), 0.5, 0, 0, 0));
        QVERIFY(send(&eraser, QEvent::TabletRelease, QPointF(100, 100), 0.0, 0, 0, 0));

        const QList<Contact> c = contacts(spy);
        QCOMPARE(c.size(), 5);
        QCOMPARE(c[0].phase, ContactPhase::Down);
        QCOMPARE(c[0].positionMm, QPointF(10, 10));
        QCOMPARE(c[0].pressure, 0.25);
        QCOMPARE(c[1].pressure, 0.75);
        QCOMPARE(c[0].tiltXDeg, 10.0);
        QCOMPARE(c[0].tiltYDeg, -20.0);
        QCOMPARE(c[1].rotationDeg, 50.0);
        QVERIFY(c[0].has(Contact::HasPressure) && c[0].has(Contact::HasTilt) && c[0].has(Contact::HasRotation));
        QCOMPARE(c[0].tool, ToolHint::Stylus);
        QCOMPARE(c[2].phase, ContactPhase::Up);
        QCOMPARE(c[3].tool, ToolHint::Eraser); // the pen turned over
        QCOMPARE(c[3].positionMm, QPointF(40, 45));
        QVERIFY(c[3].id != c[0].id);
        // The eraser end erases, whatever tool is active.
        ToolMapper mapper;
        mapper.setActiveTool(ToolHint::Brush);
        QCOMPARE(mapper.resolve(c[0]), ToolHint::Brush);
        QCOMPARE(mapper.resolve(c[3]), ToolHint::Eraser);
        mapper.setEraserEndErases(false);
        QCOMPARE(mapper.resolve(c[3]), ToolHint::Brush);
    }

    void touchSeveralFingersSeveralPeople()
    {
        // Real delivery: touch sequences through the platform into a plain QWindow (offscreen).
        InputRegistry registry;
        auto source = make(registry, QStringLiteral("touch"));
        QSignalSpy spy(source.get(), &InputSource::contactReady);
        QWindow window;
        window.resize(400, 300);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        source->attach(&window);
        QPointingDevice* left = QTest::createTouchDevice();
        QPointingDevice* right = QTest::createTouchDevice();
        QVERIFY(left->systemId() != right->systemId());
        // Two fingers on one table, one on the other, both tables using point id 0.
        QTest::touchEvent(&window, left).press(0, QPoint(40, 30)).press(1, QPoint(60, 30));
        QTest::touchEvent(&window, right).press(0, QPoint(220, 210));
        QTest::touchEvent(&window, left).move(0, QPoint(44, 30)).stationary(1);
        QCOMPARE(qobject_cast<TouchSource*>(source.get())->activeContacts(), 3);
        QTest::touchEvent(&window, left).release(0, QPoint(44, 30)).release(1, QPoint(60, 32));
        QTest::touchEvent(&window, right).release(0, QPoint(220, 210));
        QCOMPARE(qobject_cast<TouchSource*>(source.get())->activeContacts(), 0);

        const QList<Contact> c = contacts(spy);
        QCOMPARE(c.size(), 7); // 3 downs, 1 move (the stationary finger says nothing), 3 ups
        QSet<quint32> ids;
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(c[i].phase, ContactPhase::Down);
            ids.insert(c[i].id);
        }
        QCOMPARE(ids.size(), 3);
        QCOMPARE(c[0].positionMm, QPointF(10, 10));
        QCOMPARE(c[1].positionMm, QPointF(20, 10));
        QCOMPARE(c[2].positionMm, QPointF(100, 100));
        QCOMPARE(c[3].phase, ContactPhase::Move);
        QCOMPARE(c[3].id, c[0].id);
        QCOMPARE(c[3].positionMm, QPointF(12, 10));
        QCOMPARE(c[4].phase, ContactPhase::Up);
        QCOMPARE(c[4].id, c[0].id);
        QCOMPARE(c[5].id, c[1].id);
        QCOMPARE(c[5].positionMm, QPointF(20, 11));
        QCOMPARE(c[6].id, c[2].id);
        QCOMPARE(c[6].phase, ContactPhase::Up);
        for (const Contact& k : c) {
            QCOMPARE(k.tool, ToolHint::Finger);
            QVERIFY(k.has(Contact::HasFootprint));
        }
    }

    // Whatever id the window system gives the device (a handle on Windows may not fit in 32
    // bits; some report -1), a cancel ends that device's contacts and only those.
    void touchCancelEndsTheDevicesContacts_data()
    {
        QTest::addColumn<qint64>("systemId");
        QTest::newRow("small") << qint64(31);
        QTest::newRow("negative") << qint64(-1);
        QTest::newRow("beyond 32 bits") << (qint64(1) << 33);
    }

    void touchCancelEndsTheDevicesContacts()
    {
        QFETCH(qint64, systemId);
        InputRegistry registry;
        auto source = make(registry, QStringLiteral("touch"));
        QSignalSpy spy(source.get(), &InputSource::contactReady);
        const QPointingDevice table(QStringLiteral("table"), systemId, QInputDevice::DeviceType::TouchScreen,
                                    QPointingDevice::PointerType::Finger, QInputDevice::Capability::Position,
                                    10, 0);
        QTouchEvent begin(QEvent::TouchBegin, &table, Qt::NoModifier,
                          {QEventPoint(4, QEventPoint::Pressed, QPointF(1, 1), QPointF(1, 1)),
                           QEventPoint(5, QEventPoint::Pressed, QPointF(2, 2), QPointF(2, 2))});
        QVERIFY(source->handleEvent(&begin));
        QTouchEvent cancel(QEvent::TouchCancel, &table, Qt::NoModifier, QList<QEventPoint>());
        QVERIFY(source->handleEvent(&cancel));
        const QList<Contact> c = contacts(spy);
        QCOMPARE(c.size(), 4);
        QCOMPARE(c[2].phase, ContactPhase::Up);
        QCOMPARE(c[3].phase, ContactPhase::Up);
        QCOMPARE(QSet<quint32>({c[2].id, c[3].id}), QSet<quint32>({c[0].id, c[1].id}));
        QCOMPARE(qobject_cast<TouchSource*>(source.get())->activeContacts(), 0);
        // No area reported: the default 9 mm disc around the contact.
        QVERIFY(std::abs(c[0].footprint.areaMm2() - std::numbers::pi * 4.5 * 4.5) < 6.0);
    }

    // A finger that pushes, holds still (no moves come while it does) and then moves on
    // another way moves the other way: the velocity from before the pause is not blended in.
    void velocityForgetsAPause()
    {
        TouchSource source;
        source.setViewTransform(view());
        QSignalSpy spy(&source, &InputSource::contactReady);
        TouchSource::Point p;
        p.deviceId = 7;
        p.phase = ContactPhase::Down;
        p.position = QPointF(20, 10);
        source.handlePoint(p, 0);
        p.phase = ContactPhase::Move;
        p.position = QPointF(40, 10);
        source.handlePoint(p, 10'000);
        p.position = QPointF(60, 10);
        source.handlePoint(p, 20'000);
        p.position = QPointF(60, 12);
        source.handlePoint(p, 1'020'000);
        const QList<Contact> c = contacts(spy);
        QCOMPARE(c.size(), 4);
        QCOMPARE(c[2].velocityMmPerS, QPointF(1000, 0)); // 10 mm in 10 ms
        QCOMPARE(c[3].velocityMmPerS, QPointF(0, 1));    // 1 mm in the second after the pause
    }

    // A mask holds 255 cells a side: a palm on a fine canvas gets coarser cells, not a square
    // cut from its middle; a finger keeps the canvas's cells.
    void largeEllipseIsNotCropped()
    {
        const Footprint palm = Footprint::ellipse(QPointF(200, 150), 60.0, 40.0, 0.0, 0.1);
        QVERIFY(palm.width() <= 255 && palm.height() <= 255);
        const double area = std::numbers::pi * 30.0 * 20.0;
        QVERIFY2(std::abs(palm.areaMm2() - area) < 0.02 * area, qPrintable(QString::number(palm.areaMm2())));
        QCOMPARE(Footprint::ellipse(QPointF(200, 150), 9.0, 9.0, 0.0, 0.1).cellMm(), 0.1);
    }

    void touchEllipseBecomesFootprint()
    {
        TouchSource source;
        source.setViewTransform(view());
        source.setFootprintCellMm(0.25);
        QSignalSpy spy(&source, &InputSource::contactReady);
        TouchSource::Point p;
        p.deviceId = 5;
        p.pointId = 3;
        p.phase = ContactPhase::Down;
        p.position = QPointF(100, 100);
        p.ellipseDiameters = QSizeF(40, 16); // px: 20 x 8 mm on the canvas
        p.ellipseRotationDeg = 90.0;
        p.pressure = 0.4;
        p.hasPressure = true;
        source.handlePoint(p, 1000);
        p.phase = ContactPhase::Move;
        p.position = QPointF(110, 100);
        p.hasVelocity = true;
        p.velocity = QPointF(200, 0); // px/s
        source.handlePoint(p, 2000);
        const QList<Contact> c = contacts(spy);
        QCOMPARE(c.size(), 2);
        const Footprint& f = c[0].footprint;
        QCOMPARE(f.cellMm(), 0.25);
        QVERIFY2(std::abs(f.areaMm2() - std::numbers::pi * 10 * 4) < 3.0, qPrintable(QString::number(f.areaMm2())));
        // Rotated 90 degrees: long along y. Covered cells along the column through the centre.
        const int cx = int((c[0].positionMm.x() - f.originMm().x()) / f.cellMm());
        const int cy = int((c[0].positionMm.y() - f.originMm().y()) / f.cellMm());
        int along = 0, across = 0;
        for (int i = 0; i < f.height(); ++i)
            along += f.weight(cx, i) >= 128;
        for (int i = 0; i < f.width(); ++i)
            across += f.weight(i, cy) >= 128;
        QVERIFY2(std::abs(along * 0.25 - 20.0) <= 0.5 && std::abs(across * 0.25 - 8.0) <= 0.5,
                 qPrintable(QStringLiteral("%1 x %2").arg(along).arg(across)));
        QCOMPARE(c[0].pressure, 0.4);
        QVERIFY(c[0].has(Contact::HasPressure));
        QCOMPARE(c[1].velocityMmPerS, QPointF(100, 0)); // the device's velocity, in mm/s
        // A large touch is a palm when footprint mapping is on.
        ToolMapper mapper;
        mapper.setActiveTool(ToolHint::Brush);
        QCOMPARE(mapper.resolve(c[0]), ToolHint::Brush);
        mapper.setFootprintMapping(true);
        QCOMPARE(mapper.resolve(c[0]), ToolHint::Finger); // 20 x 8 mm: still a finger's size
        Contact palm = c[0];
        palm.footprint = Footprint::ellipse(palm.positionMm, 60, 45, 0, 1.0);
        QCOMPARE(mapper.resolve(palm), ToolHint::Palm);
        Contact tissue = palm;
        tissue.tool = ToolHint::Tissue; // the FTIR tracker's own verdict wins for camera blobs
        QCOMPARE(mapper.resolve(tissue), ToolHint::Tissue);
    }
};

QTEST_MAIN(TestInputSources)
#include "test_input_sources.moc"

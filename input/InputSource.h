#pragma once
// The one interface every input device hides behind. A source turns whatever its device
// gives (Qt pointer events, camera frames) into Contacts and emits them; nothing else of
// the device leaks out. Pointer sources read Qt events from the widget they are attached to
// and map them to canvas millimetres through the view transform the canvas gives them.
#include "Contact.h"

#include <QObject>
#include <QPointer>
#include <QTransform>
#include <QVariantMap>

class QEvent;

namespace ug::input {

class InputSource : public QObject
{
    Q_OBJECT

public:
    explicit InputSource(QObject* parent = nullptr);
    ~InputSource() override;

    // The plugin id ("mouse", "tablet", "touch", "ftir").
    virtual QString id() const = 0;

    // Devices that run on their own (a camera) start and stop; pointer sources are always live.
    virtual bool start();
    virtual void stop();
    virtual bool isRunning() const { return m_running; }
    // True for a device that reports each contact on every frame it takes, moving or not (a
    // camera): InputRouter does not repeat its contacts when they fall silent. Pointer devices
    // send nothing while held still, so the router repeats theirs.
    virtual bool reportsWhileStill() const { return false; }

    // Feeds one Qt event; true when it was consumed as a contact. attach() routes a
    // widget's or window's events here through an event filter.
    virtual bool handleEvent(QEvent* event);
    void attach(QObject* target);
    void detach();
    QObject* attachedTo() const { return m_target.data(); }

    // Widget logical pixels -> canvas millimetres. The canvas updates it on zoom/pan/rotate.
    void setViewTransform(const QTransform& widgetToCanvasMm) { m_viewTransform = widgetToCanvasMm; }
    const QTransform& viewTransform() const { return m_viewTransform; }
    // Millimetres per footprint cell (the canvas resolution).
    void setFootprintCellMm(double cellMm);
    double footprintCellMm() const { return m_footprintCellMm; }

    // Source-specific settings, QSettings-compatible (device, calibration, thresholds).
    virtual QVariantMap settings() const { return {}; }
    virtual void setSettings(const QVariantMap& settings) { Q_UNUSED(settings) }

    QString errorString() const { return m_error; }

Q_SIGNALS:
    void contactReady(const ug::input::Contact& contact);
    void errorOccurred(const QString& message);
    void runningChanged(bool running);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void setRunning(bool running);
    void setErrorString(const QString& message);
    quint32 allocateId() { return ++m_lastId; }

private:
    QPointer<QObject> m_target;
    QTransform m_viewTransform;
    double m_footprintCellMm = 0.5;
    quint32 m_lastId = 0;
    bool m_running = false;
    QString m_error;
};

} // namespace ug::input

#include "SessionHeader.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace ug::input {

namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("ug::input::SessionHeader", text);
}
constexpr double kMaxCanvasMm = 10000.0; // 10 m of glass
constexpr int kMaxCells = 65536;
} // namespace

QJsonObject SessionHeader::toJson() const
{
    QJsonObject canvas;
    canvas.insert(QStringLiteral("widthMm"), canvasWidthMm);
    canvas.insert(QStringLiteral("heightMm"), canvasHeightMm);
    canvas.insert(QStringLiteral("widthCells"), canvasWidthCells);
    canvas.insert(QStringLiteral("heightCells"), canvasHeightCells);
    QJsonObject o;
    o.insert(QStringLiteral("format"), QLatin1String(kFormatName));
    o.insert(QStringLiteral("version"), version);
    o.insert(QStringLiteral("canvas"), canvas);
    if (!application.isEmpty())
        o.insert(QStringLiteral("application"), application);
    if (!created.isEmpty())
        o.insert(QStringLiteral("created"), created);
    o.insert(QStringLiteral("settings"), settings);
    return o;
}

bool SessionHeader::fromJson(const QJsonObject& o, SessionHeader* out, QString* problem)
{
    if (o.value(QLatin1String("format")).toString() != QLatin1String(kFormatName)) {
        *problem = tr("not an Underglass session (the header has no \"format\": \"%1\")")
                       .arg(QLatin1String(kFormatName));
        return false;
    }
    const QJsonValue v = o.value(QLatin1String("version"));
    const int version = v.toInt(-1);
    if (!v.isDouble() || version < 1 || double(version) != v.toDouble()) {
        *problem = tr("invalid format version '%1'").arg(v.toVariant().toString());
        return false;
    }
    if (version > kFormatVersion) {
        *problem = tr("session format version %1 is newer than this Underglass reads (%2)")
                       .arg(version)
                       .arg(kFormatVersion);
        return false;
    }
    SessionHeader h;
    h.version = version;
    const QJsonObject canvas = o.value(QLatin1String("canvas")).toObject();
    h.canvasWidthMm = canvas.value(QLatin1String("widthMm")).toDouble(-1.0);
    h.canvasHeightMm = canvas.value(QLatin1String("heightMm")).toDouble(-1.0);
    h.canvasWidthCells = canvas.value(QLatin1String("widthCells")).toInt(-1);
    h.canvasHeightCells = canvas.value(QLatin1String("heightCells")).toInt(-1);
    const auto okMm = [](double mm) { return std::isfinite(mm) && mm > 0.0 && mm <= kMaxCanvasMm; };
    if (!okMm(h.canvasWidthMm) || !okMm(h.canvasHeightMm)) {
        *problem = tr("canvas size %1 x %2 mm is absurd").arg(h.canvasWidthMm).arg(h.canvasHeightMm);
        return false;
    }
    if (h.canvasWidthCells < 1 || h.canvasHeightCells < 1 || h.canvasWidthCells > kMaxCells
        || h.canvasHeightCells > kMaxCells) {
        *problem = tr("canvas resolution %1 x %2 cells is absurd").arg(h.canvasWidthCells).arg(h.canvasHeightCells);
        return false;
    }
    const QJsonValue settings = o.value(QLatin1String("settings"));
    if (!settings.isUndefined() && !settings.isObject()) {
        *problem = tr("header field 'settings' is not an object");
        return false;
    }
    h.settings = settings.toObject();
    h.application = o.value(QLatin1String("application")).toString();
    h.created = o.value(QLatin1String("created")).toString();
    *out = h;
    return true;
}

double SessionHeader::marginMm() const
{
    return 0.5 * std::max(canvasWidthMm, canvasHeightMm);
}

} // namespace ug::input

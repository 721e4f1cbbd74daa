#include "SessionHeader.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <utility>

namespace ug::input {

namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("ug::input::SessionHeader", text);
}
constexpr double kMaxCanvasMm = 10000.0; // 10 m of glass
constexpr int kMaxCells = 65536;

// A JSON value as the file has it (compact), for messages; a long one is cut.
QString written(const QJsonValue& v)
{
    const QByteArray list = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
    const QString text = QString::fromUtf8(list.mid(1, list.size() - 2));
    return text.size() > 60 ? text.left(57) + QStringLiteral("...") : text;
}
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
    // Each canvas field is checked on its own, and a bad one quoted as the file has it: a
    // missing or mistyped field never shows up as a substituted default.
    const QJsonValue canvasValue = o.value(QLatin1String("canvas"));
    if (canvasValue.isUndefined()) {
        *problem = tr("the header has no 'canvas'");
        return false;
    }
    if (!canvasValue.isObject()) {
        *problem = tr("header field 'canvas' is %1, not an object").arg(written(canvasValue));
        return false;
    }
    const QJsonObject canvas = canvasValue.toObject();
    for (auto [key, cells] :
         {std::pair{"widthMm", false}, {"heightMm", false}, {"widthCells", true}, {"heightCells", true}}) {
        const QJsonValue v = canvas.value(QLatin1String(key));
        if (v.isUndefined()) {
            *problem = tr("the canvas has no '%1'").arg(QLatin1String(key));
            return false;
        }
        if (!v.isDouble()) {
            *problem = tr("canvas field '%1' is %2, not a number").arg(QLatin1String(key), written(v));
            return false;
        }
        if (cells && v.toDouble() != std::floor(v.toDouble())) {
            *problem = tr("canvas field '%1' is %2, not a whole number").arg(QLatin1String(key), written(v));
            return false;
        }
    }
    const QJsonValue widthMm = canvas.value(QLatin1String("widthMm"));
    const QJsonValue heightMm = canvas.value(QLatin1String("heightMm"));
    const QJsonValue widthCells = canvas.value(QLatin1String("widthCells"));
    const QJsonValue heightCells = canvas.value(QLatin1String("heightCells"));
    const auto okMm = [](double mm) { return std::isfinite(mm) && mm > 0.0 && mm <= kMaxCanvasMm; };
    if (!okMm(widthMm.toDouble()) || !okMm(heightMm.toDouble())) {
        *problem = tr("canvas size %1 x %2 mm is absurd").arg(written(widthMm), written(heightMm));
        return false;
    }
    // Range first (as doubles): only a value an int holds is converted to one.
    const auto okCells = [](double n) { return n >= 1.0 && n <= double(kMaxCells); };
    if (!okCells(widthCells.toDouble()) || !okCells(heightCells.toDouble())) {
        *problem =
            tr("canvas resolution %1 x %2 cells is absurd").arg(written(widthCells), written(heightCells));
        return false;
    }
    h.canvasWidthMm = widthMm.toDouble();
    h.canvasHeightMm = heightMm.toDouble();
    h.canvasWidthCells = int(widthCells.toDouble());
    h.canvasHeightCells = int(heightCells.toDouble());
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

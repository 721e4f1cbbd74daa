#include "ContactJson.h"

#include "SessionHeader.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <QSizeF>

#include <cmath>
#include <limits>
#include <utility>

namespace ug::input {

namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("ug::input::ContactJson", text);
}

constexpr double kMaxSpeedMmPerS = 1.0e5;   // 100 m/s: faster than any hand
constexpr double kMaxAngularRadPerS = 1.0e4;
constexpr int kMaxFootprintCells = 512;

// A value as it was written: the shortest text that reads back as the same double.
QString num(double v)
{
    return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

const char* const kCapNames[] = {"pressure", "tilt", "rotation", "velocity", "footprint", "angularVelocity"};

// Reads a required or optional number; refuses non-numbers and non-finite values.
bool readNumber(const QJsonObject& o, const char* key, bool required, double* out, QString* problem)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) {
        if (required) {
            *problem = tr("missing field '%1'").arg(QLatin1String(key));
            return false;
        }
        return true;
    }
    if (!v.isDouble()) {
        *problem = tr("field '%1' is not a number").arg(QLatin1String(key));
        return false;
    }
    const double d = v.toDouble();
    if (!std::isfinite(d)) {
        *problem = tr("field '%1' is not a finite number").arg(QLatin1String(key));
        return false;
    }
    *out = d;
    return true;
}

bool readInteger(const QJsonObject& o, const char* key, bool required, qint64 min, qint64 max, qint64* out,
                 QString* problem)
{
    double d = 0.0;
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined() && !required)
        return true;
    if (!readNumber(o, key, required, &d, problem))
        return false;
    const qint64 i = v.toInteger(std::numeric_limits<qint64>::min());
    if (i == std::numeric_limits<qint64>::min() || double(i) != std::trunc(d)) {
        *problem = tr("field '%1' is not an integer").arg(QLatin1String(key));
        return false;
    }
    if (i < min || i > max) {
        *problem = tr("field '%1' is out of range (%2)").arg(QLatin1String(key)).arg(i);
        return false;
    }
    *out = i;
    return true;
}
} // namespace

QJsonObject ContactJson::toJson(const Contact& c)
{
    QJsonObject o;
    o.insert(QStringLiteral("event"), QStringLiteral("contact"));
    o.insert(QStringLiteral("t"), c.timeUs);
    if (c.source != 0)
        o.insert(QStringLiteral("source"), qint64(c.source));
    o.insert(QStringLiteral("id"), qint64(c.id));
    o.insert(QStringLiteral("phase"), phaseName(c.phase));
    o.insert(QStringLiteral("x"), c.positionMm.x());
    o.insert(QStringLiteral("y"), c.positionMm.y());
    if (c.velocityMmPerS.x() != 0.0 || c.velocityMmPerS.y() != 0.0) {
        o.insert(QStringLiteral("vx"), c.velocityMmPerS.x());
        o.insert(QStringLiteral("vy"), c.velocityMmPerS.y());
    }
    if (c.angularVelocity != 0.0)
        o.insert(QStringLiteral("w"), c.angularVelocity);
    o.insert(QStringLiteral("pressure"), c.pressure);
    if (c.tiltXDeg != 0.0 || c.tiltYDeg != 0.0) {
        o.insert(QStringLiteral("tiltX"), c.tiltXDeg);
        o.insert(QStringLiteral("tiltY"), c.tiltYDeg);
    }
    if (c.rotationDeg != 0.0)
        o.insert(QStringLiteral("rotation"), c.rotationDeg);
    o.insert(QStringLiteral("tool"), toolHintName(c.tool));
    QJsonArray caps;
    for (int bit = 0; bit < int(std::size(kCapNames)); ++bit)
        if (c.capabilities & (1 << bit))
            caps.append(QString::fromLatin1(kCapNames[bit]));
    o.insert(QStringLiteral("caps"), caps);
    if (!c.footprint.isEmpty()) {
        const Footprint& f = c.footprint;
        QJsonObject fo;
        fo.insert(QStringLiteral("x"), f.originMm().x());
        fo.insert(QStringLiteral("y"), f.originMm().y());
        fo.insert(QStringLiteral("cell"), f.cellMm());
        fo.insert(QStringLiteral("w"), f.width());
        fo.insert(QStringLiteral("h"), f.height());
        fo.insert(QStringLiteral("mask"), QString::fromLatin1(f.weights().toBase64()));
        o.insert(QStringLiteral("footprint"), fo);
    }
    return o;
}

bool ContactJson::fromJson(const QJsonObject& o, Contact* out, QString* problem)
{
    Contact c;
    qint64 i = 0;
    if (!readInteger(o, "t", true, 0, qint64(1) << 53, &i, problem))
        return false;
    c.timeUs = i;
    i = 0;
    if (!readInteger(o, "source", false, 0, 0xffffffffLL, &i, problem))
        return false;
    c.source = quint32(i);
    if (!readInteger(o, "id", true, 0, 0xffffffffLL, &i, problem))
        return false;
    c.id = quint32(i);

    const QJsonValue phase = o.value(QLatin1String("phase"));
    if (!phase.isString()) {
        *problem = tr("missing field 'phase'");
        return false;
    }
    if (!phaseFromName(phase.toString(), &c.phase)) {
        *problem = tr("unknown phase '%1'").arg(phase.toString());
        return false;
    }

    double x = 0, y = 0, vx = 0, vy = 0;
    if (!readNumber(o, "x", true, &x, problem) || !readNumber(o, "y", true, &y, problem)
        || !readNumber(o, "vx", false, &vx, problem) || !readNumber(o, "vy", false, &vy, problem)
        || !readNumber(o, "w", false, &c.angularVelocity, problem)
        || !readNumber(o, "pressure", false, &c.pressure, problem)
        || !readNumber(o, "tiltX", false, &c.tiltXDeg, problem)
        || !readNumber(o, "tiltY", false, &c.tiltYDeg, problem)
        || !readNumber(o, "rotation", false, &c.rotationDeg, problem))
        return false;
    c.positionMm = QPointF(x, y);
    c.velocityMmPerS = QPointF(vx, vy);
    if (!checkValues(c, problem))
        return false;

    const QJsonValue tool = o.value(QLatin1String("tool"));
    if (!tool.isUndefined()) {
        if (!tool.isString() || !toolHintFromName(tool.toString(), &c.tool)) {
            *problem = tr("unknown tool '%1'").arg(tool.toVariant().toString());
            return false;
        }
    }
    const QJsonValue caps = o.value(QLatin1String("caps"));
    if (!caps.isUndefined()) {
        if (!caps.isArray()) {
            *problem = tr("field 'caps' is not an array");
            return false;
        }
        for (const QJsonValue& cap : caps.toArray()) {
            int bit = 0;
            while (bit < int(std::size(kCapNames)) && cap.toString() != QLatin1String(kCapNames[bit]))
                ++bit;
            if (bit == int(std::size(kCapNames))) {
                *problem = tr("unknown capability '%1'").arg(cap.toVariant().toString());
                return false;
            }
            c.capabilities |= quint8(1 << bit);
        }
    }

    const QJsonValue fp = o.value(QLatin1String("footprint"));
    if (!fp.isUndefined()) {
        if (!fp.isObject()) {
            *problem = tr("field 'footprint' is not an object");
            return false;
        }
        const QJsonObject fo = fp.toObject();
        double fx = 0, fy = 0, cell = 0;
        qint64 w = 0, h = 0;
        if (!readNumber(fo, "x", true, &fx, problem) || !readNumber(fo, "y", true, &fy, problem)
            || !readNumber(fo, "cell", true, &cell, problem)
            || !readInteger(fo, "w", true, 1, kMaxFootprintCells, &w, problem)
            || !readInteger(fo, "h", true, 1, kMaxFootprintCells, &h, problem)) {
            *problem = tr("footprint: %1").arg(*problem);
            return false;
        }
        if (!(cell >= kMinFootprintCellMm) || cell > kMaxFootprintCellMm) {
            *problem = tr("footprint: cell size %1 mm is absurd").arg(cell);
            return false;
        }
        const QByteArray::FromBase64Result mask = QByteArray::fromBase64Encoding(
            fo.value(QLatin1String("mask")).toString().toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
        Footprint f(QPointF(fx, fy), cell, int(w), int(h));
        if (!mask || !f.setWeights(*mask)) {
            *problem = tr("footprint: mask does not hold %1 x %2 cells").arg(w).arg(h);
            return false;
        }
        c.footprint = f;
    }
    *out = c;
    return true;
}

bool ContactJson::checkValues(const Contact& c, QString* problem)
{
    const std::pair<const char*, double> values[] = {{"x", c.positionMm.x()},
                                                     {"y", c.positionMm.y()},
                                                     {"vx", c.velocityMmPerS.x()},
                                                     {"vy", c.velocityMmPerS.y()},
                                                     {"w", c.angularVelocity},
                                                     {"pressure", c.pressure},
                                                     {"tiltX", c.tiltXDeg},
                                                     {"tiltY", c.tiltYDeg},
                                                     {"rotation", c.rotationDeg},
                                                     {"footprint x", c.footprint.originMm().x()},
                                                     {"footprint y", c.footprint.originMm().y()},
                                                     {"footprint cell", c.footprint.cellMm()}};
    for (const auto& [key, v] : values) {
        if (!std::isfinite(v)) {
            *problem = tr("field '%1' is not a finite number").arg(QLatin1String(key));
            return false;
        }
    }
    const double vx = c.velocityMmPerS.x(), vy = c.velocityMmPerS.y();
    if (std::hypot(vx, vy) > kMaxSpeedMmPerS) {
        *problem = tr("velocity (%1, %2) mm/s is absurd").arg(vx).arg(vy);
        return false;
    }
    if (std::abs(c.angularVelocity) > kMaxAngularRadPerS) {
        *problem = tr("angular velocity %1 rad/s is absurd").arg(c.angularVelocity);
        return false;
    }
    if (c.pressure < 0.0 || c.pressure > 1.0) {
        *problem = tr("pressure %1 is outside 0..1").arg(c.pressure);
        return false;
    }
    if (std::abs(c.tiltXDeg) > 90.0 || std::abs(c.tiltYDeg) > 90.0) {
        *problem = tr("tilt (%1, %2) is outside -90..90 degrees").arg(c.tiltXDeg).arg(c.tiltYDeg);
        return false;
    }
    const Footprint& f = c.footprint;
    if (!f.isEmpty()) {
        if (f.width() > kMaxFootprintCells || f.height() > kMaxFootprintCells) {
            *problem = tr("footprint: %1 x %2 cells is more than %3 x %3")
                           .arg(f.width())
                           .arg(f.height())
                           .arg(kMaxFootprintCells);
            return false;
        }
        if (!(f.cellMm() >= kMinFootprintCellMm) || f.cellMm() > kMaxFootprintCellMm) {
            *problem = tr("footprint: cell size %1 mm is absurd").arg(f.cellMm());
            return false;
        }
    }
    return true;
}

bool ContactJson::checkPlacement(const Contact& c, const SessionHeader& header, QString* problem)
{
    const double m = header.marginMm();
    const auto outside = [&](QPointF p) {
        return p.x() < -m || p.y() < -m || p.x() > header.canvasWidthMm + m ||
               p.y() > header.canvasHeightMm + m;
    };
    if (outside(c.positionMm)) {
        *problem = tr("position (%1, %2) mm is far outside the %3 x %4 mm canvas")
                       .arg(c.positionMm.x())
                       .arg(c.positionMm.y())
                       .arg(header.canvasWidthMm)
                       .arg(header.canvasHeightMm);
        return false;
    }
    const Footprint& f = c.footprint;
    if (f.isEmpty())
        return true;
    const QPointF from = f.originMm();
    const QSizeF size(f.width() * f.cellMm(), f.height() * f.cellMm());
    const QPointF to = from + QPointF(size.width(), size.height());
    if (outside(from) || outside(to)) {
        *problem = tr("footprint at (%1, %2) mm, %3 x %4 mm, is far outside the %5 x %6 mm canvas")
                       .arg(num(from.x()), num(from.y()), num(size.width()), num(size.height()),
                            num(header.canvasWidthMm), num(header.canvasHeightMm));
        return false;
    }
    // A source's footprint covers its contact; allow as much again as the footprint is large.
    const double reach = std::max(size.width(), size.height());
    const QPointF p = c.positionMm;
    if (p.x() < from.x() - reach || p.y() < from.y() - reach || p.x() > to.x() + reach ||
        p.y() > to.y() + reach) {
        *problem = tr("footprint at (%1, %2) mm, %3 x %4 mm, is not near the contact at (%5, %6) mm")
                       .arg(num(from.x()), num(from.y()), num(size.width()), num(size.height()), num(p.x()),
                            num(p.y()));
        return false;
    }
    return true;
}

bool ContactJson::check(const Contact& c, const SessionHeader& header, QString* problem)
{
    return checkValues(c, problem) && checkPlacement(c, header, problem);
}

bool ContactJson::isFinite(const Contact& c)
{
    const double values[] = {c.positionMm.x(), c.positionMm.y(), c.velocityMmPerS.x(), c.velocityMmPerS.y(),
        c.angularVelocity, c.pressure, c.tiltXDeg, c.tiltYDeg, c.rotationDeg, c.footprint.originMm().x(),
        c.footprint.originMm().y(), c.footprint.cellMm()};
    for (double v : values)
        if (!std::isfinite(v))
            return false;
    return true;
}

} // namespace ug::input

#include "Guide.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace ug::core {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::Guide", s);
}
constexpr double kPi = 3.14159265358979323846;
const char* easingName(GuideKey::Easing e)
{
    switch (e) {
    case GuideKey::Easing::Linear: return "linear";
    case GuideKey::Easing::Ease: return "ease";
    case GuideKey::Easing::Hold: return "hold";
    }
    return "linear";
}
} // namespace

GuideKey Guide::evaluate(double frame) const
{
    if (keys.empty())
        return {};
    if (frame <= keys.front().frame)
        return keys.front();
    if (frame >= keys.back().frame)
        return keys.back();
    auto next = std::upper_bound(keys.begin(), keys.end(), frame, [](double f, const GuideKey& k) { return f < k.frame; });
    const GuideKey& a = *(next - 1);
    const GuideKey& b = *next;
    double t = (frame - a.frame) / double(b.frame - a.frame);
    switch (a.easing) {
    case GuideKey::Easing::Linear: break;
    case GuideKey::Easing::Ease: t = t * t * (3.0 - 2.0 * t); break; // smoothstep: slow in, slow out
    case GuideKey::Easing::Hold: t = 0.0; break;
    }
    GuideKey out;
    out.frame = int(std::floor(frame));
    out.positionMm = a.positionMm + (b.positionMm - a.positionMm) * t;
    out.rotationDeg = a.rotationDeg + (b.rotationDeg - a.rotationDeg) * t;
    // Scale interpolates geometrically, so growing and shrinking feel even.
    out.scale = a.scale * std::pow(b.scale / a.scale, t);
    out.opacity = a.opacity + (b.opacity - a.opacity) * t;
    out.easing = a.easing;
    return out;
}

std::vector<QPointF> Guide::placedOutline(const GuideKey& pose) const
{
    const double r = pose.rotationDeg * kPi / 180.0, c = std::cos(r), s = std::sin(r);
    std::vector<QPointF> out;
    out.reserve(outline.size());
    for (const QPointF& p : outline)
        out.emplace_back(pose.positionMm.x() + pose.scale * (c * p.x() - s * p.y()),
                         pose.positionMm.y() + pose.scale * (s * p.x() + c * p.y()));
    return out;
}

void Guide::setKey(const GuideKey& key)
{
    auto it = std::lower_bound(keys.begin(), keys.end(), key.frame, [](const GuideKey& k, int f) { return k.frame < f; });
    if (it != keys.end() && it->frame == key.frame)
        *it = key;
    else
        keys.insert(it, key);
}

bool Guide::removeKey(int frame)
{
    auto it = std::find_if(keys.begin(), keys.end(), [frame](const GuideKey& k) { return k.frame == frame; });
    if (it == keys.end())
        return false;
    keys.erase(it);
    return true;
}

void Guide::frameInserted(int index)
{
    for (GuideKey& k : keys)
        if (k.frame >= index)
            ++k.frame;
}

void Guide::frameRemoved(int index, int framesLeft)
{
    if (keys.size() == 1 && keys.front().frame == index) {
        // The only pose holds for the whole shot: it stays, on a frame that still exists.
        keys.front().frame = std::max(0, std::min(index, framesLeft - 1));
        return;
    }
    std::erase_if(keys, [index](const GuideKey& k) { return k.frame == index; });
    for (GuideKey& k : keys)
        if (k.frame > index)
            --k.frame;
}

void Guide::frameMoved(int from, int to)
{
    if (from == to)
        return;
    for (GuideKey& k : keys) {
        if (k.frame == from)
            k.frame = to;
        else if (from < to && k.frame > from && k.frame <= to)
            --k.frame;
        else if (from > to && k.frame >= to && k.frame < from)
            ++k.frame;
    }
    std::sort(keys.begin(), keys.end(),
              [](const GuideKey& a, const GuideKey& b) { return a.frame < b.frame; });
}

QString Guide::validate() const
{
    if (outline.size() > 100000)
        return tr("guide '%1' has %2 outline points, at most 100000").arg(name).arg(outline.size());
    for (const QPointF& p : outline)
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || std::abs(p.x()) > 1e6 || std::abs(p.y()) > 1e6)
            return tr("guide '%1' has an outline point outside the canvas range").arg(name);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const GuideKey& k = keys[i];
        if (i > 0 && k.frame <= keys[i - 1].frame)
            return tr("guide '%1': keys must be at increasing frames (%2 after %3)").arg(name).arg(k.frame).arg(keys[i - 1].frame);
        if (k.frame < 0 || k.frame > 1000000)
            return tr("guide '%1': key frame %2 is outside 0..1000000").arg(name).arg(k.frame);
        if (!(k.scale > 0.0 && k.scale <= 1000.0))
            return tr("guide '%1': scale %2 at frame %3 is outside 0..1000").arg(name).arg(k.scale).arg(k.frame);
        if (!(k.opacity >= 0.0 && k.opacity <= 1.0))
            return tr("guide '%1': opacity %2 at frame %3 is outside 0..1").arg(name).arg(k.opacity).arg(k.frame);
        if (!std::isfinite(k.rotationDeg) || !std::isfinite(k.positionMm.x()) || !std::isfinite(k.positionMm.y()))
            return tr("guide '%1': key at frame %2 has a non-finite value").arg(name).arg(k.frame);
    }
    return {};
}

QByteArray guidesToJson(const std::vector<Guide>& guides)
{
    QJsonArray arr;
    for (const Guide& g : guides) {
        QJsonObject o;
        o[QStringLiteral("name")] = g.name;
        o[QStringLiteral("kind")] = g.kind == Guide::Kind::Outline ? QStringLiteral("outline") : QStringLiteral("reference");
        o[QStringLiteral("visible")] = g.visible;
        QJsonArray pts;
        for (const QPointF& p : g.outline)
            pts.append(QJsonArray{p.x(), p.y()});
        o[QStringLiteral("outline")] = pts;
        QJsonArray keys;
        for (const GuideKey& k : g.keys)
            keys.append(QJsonObject{{QStringLiteral("frame"), k.frame},
                                    {QStringLiteral("x"), k.positionMm.x()},
                                    {QStringLiteral("y"), k.positionMm.y()},
                                    {QStringLiteral("rotation"), k.rotationDeg},
                                    {QStringLiteral("scale"), k.scale},
                                    {QStringLiteral("opacity"), k.opacity},
                                    {QStringLiteral("easing"), QLatin1String(easingName(k.easing))}});
        o[QStringLiteral("keys")] = keys;
        arr.append(o);
    }
    return QJsonDocument(arr).toJson(QJsonDocument::Compact);
}

bool guidesFromJson(const QByteArray& json, std::vector<Guide>& out, QString* error)
{
    out.clear();
    if (json.isEmpty())
        return true;
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isArray()) {
        *error = tr("the guides are not a JSON array");
        return false;
    }
    if (doc.array().size() > 1000) {
        *error = tr("more than 1000 guides");
        return false;
    }
    for (const QJsonValue& v : doc.array()) {
        const QJsonObject o = v.toObject();
        Guide g;
        g.name = o.value(QStringLiteral("name")).toString().left(1000);
        const QString kind = o.value(QStringLiteral("kind")).toString();
        if (kind != QLatin1String("outline") && kind != QLatin1String("reference")) {
            *error = tr("guide '%1' has unknown kind '%2'").arg(g.name, kind);
            return false;
        }
        g.kind = kind == QLatin1String("outline") ? Guide::Kind::Outline : Guide::Kind::Reference;
        g.visible = o.value(QStringLiteral("visible")).toBool(true);
        for (const QJsonValue& p : o.value(QStringLiteral("outline")).toArray()) {
            const QJsonArray xy = p.toArray();
            if (xy.size() != 2 || !xy[0].isDouble() || !xy[1].isDouble()) {
                *error = tr("guide '%1' has a malformed outline point").arg(g.name);
                return false;
            }
            g.outline.emplace_back(xy[0].toDouble(), xy[1].toDouble());
        }
        for (const QJsonValue& kv : o.value(QStringLiteral("keys")).toArray()) {
            const QJsonObject k = kv.toObject();
            GuideKey key;
            key.frame = k.value(QStringLiteral("frame")).toInt(-1);
            key.positionMm = {k.value(QStringLiteral("x")).toDouble(), k.value(QStringLiteral("y")).toDouble()};
            key.rotationDeg = k.value(QStringLiteral("rotation")).toDouble();
            key.scale = k.value(QStringLiteral("scale")).toDouble(1.0);
            key.opacity = k.value(QStringLiteral("opacity")).toDouble(1.0);
            const QString e = k.value(QStringLiteral("easing")).toString(QStringLiteral("linear"));
            if (e == QLatin1String("linear"))
                key.easing = GuideKey::Easing::Linear;
            else if (e == QLatin1String("ease"))
                key.easing = GuideKey::Easing::Ease;
            else if (e == QLatin1String("hold"))
                key.easing = GuideKey::Easing::Hold;
            else {
                *error = tr("guide '%1' has unknown easing '%2'").arg(g.name, e);
                return false;
            }
            g.keys.push_back(key);
        }
        if (const QString bad = g.validate(); !bad.isEmpty()) {
            *error = bad;
            return false;
        }
        out.push_back(std::move(g));
    }
    return true;
}

} // namespace ug::core

#include "Palette.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <stdexcept>

static void initPaletteResources()
{
    Q_INIT_RESOURCE(ugcore_pigments);
}

namespace ug::core {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::Palette", s);
}
} // namespace

std::vector<sim::Pigment> Palette::defaultPalette()
{
    initPaletteResources();
    QFile f(QStringLiteral(":/underglass/pigments/curtis.json"));
    if (!f.open(QIODevice::ReadOnly))
        throw std::runtime_error("the built-in Curtis palette resource is missing");
    std::vector<sim::Pigment> out;
    QString error;
    if (!fromJson(f.readAll(), out, error))
        throw std::runtime_error("the built-in Curtis palette is invalid: " + error.toStdString());
    return out;
}

bool Palette::fromJson(const QByteArray& json, std::vector<sim::Pigment>& out, QString& error)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError) {
        error = tr("not valid JSON at offset %1: %2").arg(pe.offset).arg(pe.errorString());
        return false;
    }
    if (!doc.isArray()) {
        error = tr("a palette is a JSON array of pigments");
        return false;
    }
    const QJsonArray arr = doc.array();
    if (arr.size() > 256) {
        error = tr("a palette holds at most 256 pigments, this one %1").arg(arr.size());
        return false;
    }
    std::vector<sim::Pigment> result;
    for (int i = 0; i < arr.size(); ++i) {
        const QJsonObject o = arr[i].toObject();
        sim::Pigment p;
        p.name = o.value(QStringLiteral("name")).toString().toStdString();
        if (p.name.empty()) {
            error = tr("pigment %1 has no name").arg(i + 1);
            return false;
        }
        auto number = [&](const QJsonValue& v, const QString& field, float& dst) {
            const double d = v.toDouble(std::nan(""));
            if (!v.isDouble() || !std::isfinite(d) || d < 0.0 || d > 1e6) {
                error = tr("pigment '%1': %2 must be a number from 0 to 1e6").arg(QString::fromStdString(p.name), field);
                return false;
            }
            dst = float(d);
            return true;
        };
        for (const char* key : {"K", "S"}) {
            const QJsonArray a = o.value(QLatin1String(key)).toArray();
            if (a.size() != 3) {
                error = tr("pigment '%1': %2 must be an array of 3 numbers (r, g, b)")
                            .arg(QString::fromStdString(p.name), QLatin1String(key));
                return false;
            }
            auto& dst = key[0] == 'K' ? p.K : p.S;
            for (int c = 0; c < 3; ++c)
                if (!number(a[c], QLatin1String(key), dst[std::size_t(c)]))
                    return false;
        }
        if (!number(o.value(QStringLiteral("density")), QStringLiteral("density"), p.density) ||
            !number(o.value(QStringLiteral("staining")), QStringLiteral("staining"), p.staining) ||
            !number(o.value(QStringLiteral("granulation")), QStringLiteral("granulation"), p.granulation))
            return false;
        if (!(p.staining >= sim::Pigment::kMinStaining && p.staining <= sim::Pigment::kMaxStaining)) {
            error = tr("pigment '%1': staining must be in [0.01, 100], got %2")
                        .arg(QString::fromStdString(p.name))
                        .arg(o.value(QStringLiteral("staining")).toDouble());
            return false;
        }
        for (const char* field : {"density", "granulation"})
            if (const double v = o.value(QLatin1String(field)).toDouble(); v > 1.0) {
                error = tr("pigment '%1': %2 must be in [0, 1], got %3")
                            .arg(QString::fromStdString(p.name), QLatin1String(field))
                            .arg(v);
                return false;
            }
        result.push_back(std::move(p));
    }
    out = std::move(result);
    return true;
}

QByteArray Palette::toJson(const std::vector<sim::Pigment>& pigments)
{
    QJsonArray arr;
    for (const auto& p : pigments) {
        QJsonObject o;
        o[QStringLiteral("name")] = QString::fromStdString(p.name);
        o[QStringLiteral("K")] = QJsonArray{p.K[0], p.K[1], p.K[2]};
        o[QStringLiteral("S")] = QJsonArray{p.S[0], p.S[1], p.S[2]};
        o[QStringLiteral("density")] = p.density;
        o[QStringLiteral("staining")] = p.staining;
        o[QStringLiteral("granulation")] = p.granulation;
        arr.append(o);
    }
    return QJsonDocument(arr).toJson(QJsonDocument::Indented);
}

} // namespace ug::core

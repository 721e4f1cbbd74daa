#include "VariantValue.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace ug::input {

bool isRealNumber(const QVariant& v)
{
    switch (v.metaType().id()) {
    case QMetaType::Int:
    case QMetaType::UInt:
    case QMetaType::LongLong:
    case QMetaType::ULongLong:
    case QMetaType::Double:
    case QMetaType::Float:
        return std::isfinite(v.toDouble());
    default:
        return false;
    }
}

QString writtenValue(const QVariant& v)
{
    switch (v.metaType().id()) {
    case QMetaType::QString:
        return QLatin1Char('"') + v.toString() + QLatin1Char('"');
    case QMetaType::Bool:
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QMetaType::Double:
    case QMetaType::Float:
        return QString::number(v.toDouble(), 'g', QLocale::FloatingPointShortest);
    case QMetaType::QVariantList:
    case QMetaType::QStringList:
        return QCoreApplication::translate("ug::input::VariantValue", "a list");
    case QMetaType::QVariantMap:
    case QMetaType::QVariantHash:
        return QCoreApplication::translate("ug::input::VariantValue", "an object");
    default:
        return v.isNull() ? QStringLiteral("null") : v.toString();
    }
}

} // namespace ug::input

#pragma once
// Reading a calibration or tracker setting (a QVariant from JSON or QSettings) strictly: what
// counts as a number, and how a refused value is quoted in a message.
#include <QString>
#include <QVariant>

namespace ug::input {

// A real, finite number: JSON's and QSettings' numeric types, not text or a boolean that
// would convert to one.
bool isRealNumber(const QVariant& v);
// The value as it was written, for messages: text quoted, numbers in their shortest form.
QString writtenValue(const QVariant& v);

} // namespace ug::input

#pragma once
// Translated names of the media and substrates, shared by the docks and dialogs.
#include <sim/Medium.h>

#include <QCoreApplication>
#include <QString>

namespace ug::ui {

class MediumNames
{
    Q_DECLARE_TR_FUNCTIONS(ug::ui::MediumNames)
public:
    static QString medium(sim::Medium m);
    static QString substrate(sim::Substrate s);
};

} // namespace ug::ui

#include "MediumNames.h"

namespace ug::ui {

QString MediumNames::medium(sim::Medium m)
{
    switch (m) {
    case sim::Medium::Watercolour: return tr("Watercolour");
    case sim::Medium::Gouache: return tr("Gouache");
    case sim::Medium::Impasto: return tr("Impasto");
    case sim::Medium::Pastel: return tr("Pastel");
    case sim::Medium::Pencil: return tr("Pencil");
    }
    return {};
}

QString MediumNames::substrate(sim::Substrate s)
{
    switch (s) {
    case sim::Substrate::Glass: return tr("Glass over light table");
    case sim::Substrate::HotPress: return tr("Hot-pressed paper");
    case sim::Substrate::ColdPress: return tr("Cold-pressed paper");
    case sim::Substrate::Rough: return tr("Rough paper");
    }
    return {};
}

} // namespace ug::ui

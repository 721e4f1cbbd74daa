#pragma once
// The default palette: the twelve pigments of Curtis et al. 1997, Fig. 5.
//
// The same values ship as resources/pigments/curtis.json for the document layer (sim reads
// no files); a test checks that the two agree.
#include "Pigment.h"

#include <string_view>
#include <vector>

namespace ug::sim {

class CurtisPalette
{
public:
    static const std::vector<Pigment>& pigments();
    // nullptr when the name is not one of the twelve.
    static const Pigment* find(std::string_view name);
};

} // namespace ug::sim

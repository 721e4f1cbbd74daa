#include "BrushPreset.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ug::sim::brush {

namespace {
void range(const BrushPreset& p, const char* field, double v, double lo, double hi)
{
    if (std::isfinite(v) && v >= lo && v <= hi)
        return;
    std::ostringstream s;
    s << "brush preset '" << p.name << "' " << field << " must be in [" << lo << ", " << hi << "], got " << v;
    throw std::invalid_argument(s.str());
}
} // namespace

void BrushPreset::validate() const
{
    if (name.empty() || name.size() > 100) {
        std::ostringstream s;
        s << "brush preset name must have 1 to 100 characters, got " << name.size();
        throw std::invalid_argument(s.str());
    }
    range(*this, "lengthMm", lengthMm, 0.1, 200.0);
    range(*this, "widthMm", widthMm, 0.05, 200.0);
    range(*this, "thicknessMm", thicknessMm, 0.05, 200.0);
    range(*this, "taper", taper, -3.0, 0.98);
    range(*this, "tipShape", tipShape, 0.25, 16.0);
    range(*this, "chisel", chisel, 0.0, 0.95);
    range(*this, "stiffness", stiffness, 0.01, 100.0);
    range(*this, "flatStiffness", flatStiffness, 1.0, 100.0);
    range(*this, "restCurve", restCurve, -1.5, 1.5);
    range(*this, "friction", friction, 0.0, 10.0);
    range(*this, "frictionAnisotropy", frictionAnisotropy, 1.0, 100.0);
    range(*this, "splay", splay, 0.0, 5.0);
    range(*this, "pressDepth", pressDepth, 0.0, 0.9);
    range(*this, "capacity", capacity, 0.0, 1.0);
    range(*this, "streaks", streaks, 0.0, 1.0);
    range(*this, "bristles", bristles, 0, 200);
    range(*this, "segments", segments, 2, 32);
}

std::vector<BrushPreset> BrushPreset::defaults()
{
    std::vector<BrushPreset> out;
    BrushPreset round; // the defaults above: pointed, springy, splays when pressed
    out.push_back(round);

    BrushPreset flat;
    flat.name = "flat";
    flat.lengthMm = 9.0;
    flat.widthMm = 8.0;
    flat.thicknessMm = 1.6;
    flat.taper = 0.05;
    flat.tipShape = 4.0;
    flat.chisel = 0.5;
    flat.stiffness = 1.0;
    flat.flatStiffness = 8.0;
    flat.frictionAnisotropy = 5.0;
    flat.splay = 0.3;
    flat.pressDepth = 0.4;
    out.push_back(flat);

    BrushPreset filbert = flat;
    filbert.name = "filbert";
    filbert.lengthMm = 10.0;
    filbert.widthMm = 7.0;
    filbert.thicknessMm = 2.0;
    filbert.taper = 0.6;
    filbert.tipShape = 2.5;
    filbert.chisel = 0.6;
    filbert.stiffness = 1.2;
    filbert.flatStiffness = 5.0;
    filbert.splay = 0.5;
    out.push_back(filbert);

    BrushPreset fan;
    fan.name = "fan";
    fan.lengthMm = 12.0;
    fan.widthMm = 6.0;
    fan.thicknessMm = 1.0;
    fan.taper = -2.0; // 3x wider at the tip
    fan.tipShape = 1.0;
    fan.chisel = 0.5;
    fan.stiffness = 0.6;
    fan.flatStiffness = 10.0;
    fan.splay = 0.1;
    fan.pressDepth = 0.3;
    fan.capacity = 0.3;
    fan.streaks = 0.7;
    fan.bristles = 14;
    out.push_back(fan);

    BrushPreset rigger;
    rigger.name = "rigger";
    rigger.lengthMm = 25.0;
    rigger.widthMm = 1.5;
    rigger.thicknessMm = 1.5;
    rigger.taper = 0.8;
    rigger.tipShape = 1.2;
    rigger.stiffness = 0.3;
    rigger.friction = 0.3;
    rigger.splay = 0.3;
    rigger.pressDepth = 0.3;
    rigger.capacity = 0.6;
    rigger.segments = 16;
    out.push_back(rigger);

    BrushPreset mop;
    mop.name = "mop";
    mop.lengthMm = 18.0;
    mop.widthMm = 14.0;
    mop.thicknessMm = 14.0;
    mop.taper = 0.7;
    mop.tipShape = 1.2;
    mop.stiffness = 0.4;
    mop.splay = 1.0;
    mop.pressDepth = 0.6;
    mop.capacity = 1.0;
    mop.segments = 12;
    out.push_back(mop);

    BrushPreset knife;
    knife.name = "knife";
    knife.lengthMm = 25.0;
    knife.widthMm = 10.0;
    knife.thicknessMm = 0.5;
    knife.taper = 0.3;
    knife.tipShape = 6.0;
    knife.chisel = 0.8;
    knife.stiffness = 100.0;
    knife.flatStiffness = 1.0;
    knife.restCurve = 0.0;
    knife.friction = 0.0;
    knife.frictionAnisotropy = 1.0;
    knife.splay = 0.0;
    knife.pressDepth = 0.05;
    knife.capacity = 0.05;
    knife.rigid = true;
    out.push_back(knife);
    return out;
}

int BrushPreset::find(const std::vector<BrushPreset>& presets, const std::string& name)
{
    for (std::size_t i = 0; i < presets.size(); ++i)
        if (presets[i].name == name)
            return int(i);
    return -1;
}

} // namespace ug::sim::brush

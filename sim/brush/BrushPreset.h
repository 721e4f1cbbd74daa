#pragma once
// The parameter set of one virtual brush: the tuft's geometry, stiffness, friction and load.
//
// Round, flat, filbert, fan, rigger, mop and palette knife are values of this one struct,
// not separate engines (like the media presets of SimParams). Sizes are those of the brush
// at the default tool size (4 mm); Tuft scales them by settings size / 4. validate() throws
// std::invalid_argument naming the preset, the field and its value.
#include <string>
#include <vector>

namespace ug::sim::brush {

struct BrushPreset
{
    std::string name = "round";
    double lengthMm = 10.0;         // ferrule to tip, at rest
    double widthMm = 4.0;           // across the wide side at the ferrule
    double thicknessMm = 4.0;       // across the thin side (= width for a round brush)
    double taper = 0.85;            // 1: the tip comes to a point, 0: as wide as the root, < 0: flares (fan)
    double tipShape = 3.0;          // exponent of the taper along the length: larger keeps the width longer
    double chisel = 0.0;            // 0..1: how much thinner the tuft gets towards the tip (a flat's chisel edge)
    double stiffness = 1.0;         // bending stiffness (relative; the friction is relative to it)
    double flatStiffness = 1.0;     // bending towards the wide side costs this many times more (flats > 1)
    double restCurve = 0.05;        // rad over the length: the tuft's set, towards its thin side
    double friction = 0.4;          // Coulomb coefficient along the bristles (times the bundle's push on the glass)
    double frictionAnisotropy = 4.0; // friction across the bristles / along them
    double splay = 1.0;             // bundle width growth at full compression
    double pressDepth = 0.5;        // fraction of the length the ferrule sinks at full pressure
    double capacity = 0.5;          // mm^3 of water held per mm^3 of tuft
    double streaks = 0.0;           // 0..1: bristle streaks across the footprint
    int bristles = 0;               // streak count across the bundle (0: none)
    int segments = 10;              // spine segments
    bool rigid = false;             // palette knife: the blade does not bend

    bool operator==(const BrushPreset&) const = default;

    // Throws std::invalid_argument naming the preset, field and value.
    void validate() const;
    // Round, flat, filbert, fan, rigger, mop, knife (in that order).
    static std::vector<BrushPreset> defaults();
    // Index of the preset named `name` in `presets`, -1 when there is none.
    static int find(const std::vector<BrushPreset>& presets, const std::string& name);
};

} // namespace ug::sim::brush

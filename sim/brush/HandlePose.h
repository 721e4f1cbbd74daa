#pragma once
// Where the artist's hand holds the brush: what a tablet sample (or a synthetic pose for
// mouse and touch) says about the handle, in canvas millimetres and radians.
namespace ug::sim::brush {

struct HandlePose
{
    double x = 0.0, y = 0.0; // mm: where the handle's axis meets the glass
    double height = 10.0;    // mm: the ferrule (root of the tuft) above the glass
    double tiltX = 0.0;      // rad, as QTabletEvent: the top of the handle leans towards +x ...
    double tiltY = 0.0;      // ... and towards +y (|tilt| <= 1.3 rad is used)
    double rotation = 0.0;   // rad: direction of a flat brush's wide side on the glass (0: along x)
    bool operator==(const HandlePose&) const = default;
};

} // namespace ug::sim::brush

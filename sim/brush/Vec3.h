#pragma once
// A point or direction of the brush model, canvas millimetres: x right, y down, z up from the glass.
#include <cmath>

namespace ug::sim::brush {

struct Vec3
{
    double x = 0.0, y = 0.0, z = 0.0;

    Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
    Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
    Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
    Vec3& operator+=(const Vec3& o)
    {
        x += o.x;
        y += o.y;
        z += o.z;
        return *this;
    }
    bool operator==(const Vec3&) const = default;
    double dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
    Vec3 cross(const Vec3& o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
    double length() const { return std::sqrt(dot(*this)); }
    // Unit vector, or `fallback` when this one is (nearly) zero.
    Vec3 normalized(const Vec3& fallback = {0.0, 0.0, -1.0}) const
    {
        const double l = length();
        return l > 1e-12 ? *this * (1.0 / l) : fallback;
    }
};

} // namespace ug::sim::brush

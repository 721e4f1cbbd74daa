#pragma once
// A pigment as the simulation sees it: Kubelka-Munk absorption K and scattering S per
// RGB channel (per unit thickness), plus the Curtis behaviour parameters.
#include <array>
#include <string>

namespace ug::sim {

struct Pigment
{
    std::string name;
    std::array<float, 3> K{0.0f, 0.0f, 0.0f};
    std::array<float, 3> S{0.0f, 0.0f, 0.0f};
    float density = 0.05f;     // rho: how fast it settles
    float staining = 1.0f;     // omega: resistance to being lifted
    float granulation = 0.5f;  // gamma: how much it gathers in paper valleys
    bool operator==(const Pigment&) const = default;

    // What LayerSetup::validate accepts (the pigment dialog offers the same staining range).
    static constexpr float kMaxKS = 1.0e6f; // K and S per unit thickness
    static constexpr float kMinStaining = 0.01f, kMaxStaining = 100.0f;
};

} // namespace ug::sim

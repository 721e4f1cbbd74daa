#include "CurtisPalette.h"

namespace ug::sim {

const std::vector<Pigment>& CurtisPalette::pigments()
{
    // name, K rgb, S rgb, density rho, staining omega, granulation gamma (Curtis Fig. 5).
    static const std::vector<Pigment> table = {
        {"Quinacridone Rose", {0.22f, 1.47f, 0.57f}, {0.05f, 0.003f, 0.03f}, 0.02f, 5.5f, 0.81f},
        {"Indian Red", {0.46f, 1.07f, 1.50f}, {1.28f, 0.38f, 0.21f}, 0.05f, 7.0f, 0.40f},
        {"Cadmium Yellow", {0.10f, 0.36f, 3.45f}, {0.97f, 0.65f, 0.007f}, 0.05f, 3.4f, 0.81f},
        {"Hookers Green", {1.62f, 0.61f, 1.64f}, {0.01f, 0.012f, 0.003f}, 0.09f, 1.0f, 0.41f},
        {"Cerulean Blue", {1.52f, 0.32f, 0.25f}, {0.06f, 0.26f, 0.40f}, 0.01f, 1.0f, 0.31f},
        {"Burnt Umber", {0.74f, 1.54f, 2.10f}, {0.09f, 0.09f, 0.004f}, 0.09f, 9.3f, 0.90f},
        {"Cadmium Red", {0.14f, 1.08f, 1.68f}, {0.77f, 0.015f, 0.018f}, 0.02f, 1.0f, 0.63f},
        {"Brilliant Orange", {0.13f, 0.81f, 3.45f}, {0.005f, 0.009f, 0.007f}, 0.01f, 1.0f, 0.14f},
        {"Hansa Yellow", {0.06f, 0.21f, 1.78f}, {0.50f, 0.88f, 0.009f}, 0.06f, 1.0f, 0.08f},
        {"Phthalo Green", {1.55f, 0.47f, 0.63f}, {0.01f, 0.05f, 0.035f}, 0.02f, 1.0f, 0.12f},
        {"French Ultramarine", {0.86f, 0.86f, 0.06f}, {0.005f, 0.005f, 0.09f}, 0.01f, 3.1f, 0.91f},
        {"Interference Lilac", {0.08f, 0.11f, 0.07f}, {1.25f, 0.42f, 1.43f}, 0.06f, 1.0f, 0.08f},
    };
    return table;
}

const Pigment* CurtisPalette::find(std::string_view name)
{
    for (const Pigment& p : pigments())
        if (p.name == name)
            return &p;
    return nullptr;
}

} // namespace ug::sim

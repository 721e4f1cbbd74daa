#pragma once
// Helpers shared by the core suites: small projects with real paint.
#include <core/Palette.h>
#include <core/Project.h>
#include <core/ProjectFill.h>

#include <QUndoStack>

#include <memory>

namespace ug::test {

inline std::unique_ptr<core::Project> makeProject(int w = 128, int h = 96, int frames = 3, int layers = 2,
                                                  bool fill = true, int scenes = 1, int shots = 1)
{
    core::ProjectSettings s;
    s.name = QStringLiteral("test");
    s.geometry = {w, h, w * 0.2, h * 0.2};
    s.palette = core::Palette::defaultPalette();
    auto p = core::Project::create(s, scenes, shots, frames, layers);
    if (fill)
        core::fillProject(*p, 7, 0.25);
    return p;
}

inline bool sameDocument(const core::Project& a, const core::Project& b)
{
    if (a.scenes().size() != b.scenes().size())
        return false;
    for (std::size_t s = 0; s < a.scenes().size(); ++s) {
        const auto& sa = a.scenes()[s];
        const auto& sb = b.scenes()[s];
        if (sa.id != sb.id || sa.name != sb.name || sa.shots.size() != sb.shots.size())
            return false;
        for (std::size_t h = 0; h < sa.shots.size(); ++h) {
            const auto& ha = sa.shots[h];
            const auto& hb = sb.shots[h];
            if (ha.id != hb.id || ha.name != hb.name || ha.layers.size() != hb.layers.size() ||
                ha.frames.size() != hb.frames.size() || !(ha.reference == hb.reference) || !(ha.guides == hb.guides))
                return false;
            for (std::size_t l = 0; l < ha.layers.size(); ++l) {
                const auto& la = ha.layers[l];
                const auto& lb = hb.layers[l];
                if (la.id != lb.id || la.name != lb.name || la.medium != lb.medium || la.visible != lb.visible ||
                    la.locked != lb.locked || la.opacity != lb.opacity || la.dryingSpeed != lb.dryingSpeed ||
                    la.permanentlyWet != lb.permanentlyWet || la.pigmentSlots != lb.pigmentSlots ||
                    la.maskEnabled != lb.maskEnabled || la.maskInverted != lb.maskInverted ||
                    la.mask.isNull() != lb.mask.isNull() || (!la.mask.isNull() && !(la.mask == lb.mask)))
                    return false;
            }
            for (std::size_t f = 0; f < ha.frames.size(); ++f) {
                const auto& fa = ha.frames[f];
                const auto& fb = hb.frames[f];
                if (fa.id != fb.id || fa.hold != fb.hold || fa.isKey != fb.isKey || fa.keyLabel != fb.keyLabel ||
                    fa.recordedInput != fb.recordedInput || fa.canvases.size() != fb.canvases.size())
                    return false;
                for (std::size_t c = 0; c < fa.canvases.size(); ++c)
                    if (!(fa.canvases[c] == fb.canvases[c]))
                        return false;
            }
        }
    }
    const auto& x = a.settings();
    const auto& y = b.settings();
    return x.name == y.name && x.fps == y.fps && x.geometry == y.geometry && x.substrate == y.substrate &&
           x.paperSeed == y.paperSeed && x.dryingSpeed == y.dryingSpeed && x.dryingPaused == y.dryingPaused &&
           x.pigmentSlotsPerLayer == y.pigmentSlotsPerLayer && x.palette == y.palette &&
           x.brushPresets == y.brushPresets && a.nextId() == b.nextId();
}

} // namespace ug::test

#pragma once
// The onion skin's controls: on/off, frames before and after (0..10), opacity of the nearest
// neighbour and its falloff per further frame, past and future tints, every k-th frame or
// keys only, under or over the live frame, and the neighbours' wet areas. A view setting,
// not a document edit: it goes to the OnionSkinCache, not onto the undo stack.
#include <core/OnionSkin.h>

#include <QDockWidget>

class QCheckBox;
class QDoubleSpinBox;
class QPushButton;
class QSpinBox;

namespace ug::ui {

class OnionSkinCache;

class OnionSkinDock : public QDockWidget
{
    Q_OBJECT
public:
    OnionSkinDock(OnionSkinCache* cache, QWidget* parent = nullptr);

private:
    void fromSettings(const core::OnionSkinSettings& s);
    void apply();
    void pickTint(bool past);

    OnionSkinCache* m_cache;
    bool m_updating = false;
    QCheckBox* m_enabled;
    QSpinBox* m_before;
    QSpinBox* m_after;
    QDoubleSpinBox* m_opacity;
    QDoubleSpinBox* m_falloff;
    QSpinBox* m_step;
    QCheckBox* m_keysOnly;
    QCheckBox* m_over;
    QCheckBox* m_wet;
    QPushButton* m_pastTint;
    QPushButton* m_futureTint;
    std::array<float, 3> m_past{}, m_future{};
};

} // namespace ug::ui

#pragma once
// Reusable intermediate paint: a layer of a frame saved as an asset and stamped later into
// another frame or shot. An asset is a tiny .ugproj (one shot, one frame, one layer) in the
// user's data folder, so it is validated like any project and needs no new format.
// Stamping replaces the tiles the asset has paint in (copy-on-write: the planes are
// shared, not copied) and maps the asset's pigments onto the target layer's slots; the
// result is one undoable paint step.
#include <core/Document.h>

#include <QString>
#include <QStringList>

namespace ug::core {
class Project;
}

namespace ug::ui {

class PaintLibrary
{
public:
    // Defaults to <AppDataLocation>/paint-library.
    explicit PaintLibrary(const QString& directory = {});
    QString directory() const { return m_dir; }
    static QString defaultDirectory();

    QStringList assets() const; // names, newest first
    QString pathOf(const QString& name) const;
    bool saveLayer(const core::Project& project, core::Id shotId, core::Id frameId, core::Id layerId,
                   const QString& name, QString* error) const;
    bool remove(const QString& name) const;

    struct Stamp
    {
        sim::CanvasState canvas; // the target canvas with the asset stamped in
        core::Layer layer;       // the target layer, with pigment slots added if needed
        bool layerChanged = false;
    };
    // Builds the stamped canvas for a target layer of a frame; false with *error on a size
    // or pigment-slot mismatch, or a bad asset file.
    bool stamp(const QString& name, const core::Project& project, core::Id shotId, core::Id frameId,
               core::Id layerId, Stamp& out, QString* error) const;

private:
    QString m_dir;
};

} // namespace ug::ui

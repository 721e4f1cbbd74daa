#pragma once
// The project document: settings, palette, scenes/shots/frames/layers, and its undo stack.
//
// Read access is free; mutation functions exist for the undo commands in core/commands
// (views and tools push commands, they never call these directly). Each mutation emits
// the signal that tells views what changed.
#include "Document.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QUndoStack;

namespace ug::core {

struct ShotRef
{
    int scene = -1;
    int shot = -1;
    bool isValid() const { return scene >= 0 && shot >= 0; }
};

class Project : public QObject
{
    Q_OBJECT
public:
    explicit Project(QObject* parent = nullptr);
    ~Project() override;

    // A new project with the given structure. Layers start empty (no paint).
    // Throws std::invalid_argument naming a bad value.
    static std::unique_ptr<Project> create(const ProjectSettings& settings, int scenes, int shotsPerScene,
                                           int framesPerShot, int layersPerShot);
    // About the memory a new project of this structure takes before any paint: each frame's
    // layers hold a table of their tiles' planes even when empty. create() refuses more than
    // kMaxNewProjectBytes, 4 GiB (10^8 shots of one frame took the whole machine).
    static double emptyProjectBytes(const ProjectSettings& settings, int scenes, int shotsPerScene,
                                    int framesPerShot, int layersPerShot);
    static constexpr double kMaxNewProjectBytes = 4.0 * 1024.0 * 1024.0 * 1024.0;
    // The canvas `g` at `scale` times its resolution and the same size in mm (cells rounded to
    // whole numbers): false with the reason, naming the scale and the nearest one that works,
    // when its cells would not be square.
    static bool scaledGeometry(const sim::CanvasGeometry& g, double scale, sim::CanvasGeometry& out,
                               QString* error);

    const ProjectSettings& settings() const { return m_settings; }
    QUndoStack* undoStack() const { return m_undo; }
    // Counts every change through the undo stack: a push, an undo, a redo, and also a command
    // merged into the one on top (a slider drag), which leaves the stack's index where it was.
    // Savers compare it, not the index, to tell whether the document changed meanwhile.
    quint64 revision() const { return m_revision; }

    const std::vector<Scene>& scenes() const { return m_scenes; }
    int sceneCount() const { return int(m_scenes.size()); }
    int shotCount() const;
    int frameCount() const;

    // Lookups by id; nullptr / invalid when there is none.
    const Scene* scene(Id id) const;
    const Shot* shot(Id id) const;
    ShotRef shotRef(Id shotId) const;
    const Layer* layer(Id shotId, Id layerId) const;
    int layerIndex(Id shotId, Id layerId) const;
    int frameIndex(Id shotId, Id frameId) const;
    const Frame* frame(Id shotId, Id frameId) const;
    const sim::CanvasState* canvas(Id shotId, Id frameId, Id layerId) const;

    // A fresh empty canvas for a new layer of this project.
    sim::CanvasState emptyCanvas() const;
    Id allocateId() { return m_nextId++; }
    Id nextId() const { return m_nextId; }

    // Where the project lives on disk (empty until first saved or when opened from memory).
    QString filePath() const { return m_filePath; }
    void setFilePath(const QString& path);
    bool isModified() const;
    // The random id the project file held when this document was loaded from it or last saved
    // there (empty: none, or an older file). A save compares it with the file's to notice another
    // program's save since; not part of the document, so not undoable.
    QString saveSerial() const { return m_saveSerial; }
    void setSaveSerial(const QString& serial) { m_saveSerial = serial; }

    // --- mutation, for undo commands and loading only ----------------------------------
    void setSettings(const ProjectSettings& settings);
    void insertScene(int index, Scene scene);
    Scene takeScene(int index);
    void setSceneName(Id sceneId, const QString& name);
    void insertShot(Id sceneId, int index, Shot shot);
    Shot takeShot(Id shotId);
    void setShotName(Id shotId, const QString& name);
    void setReference(Id shotId, const ReferenceImage& reference);
    void setGuides(Id shotId, const std::vector<Guide>& guides);
    void insertFrame(Id shotId, int index, Frame frame);
    Frame takeFrame(Id shotId, int index);
    void moveFrame(Id shotId, int from, int to);
    void setFrameMeta(Id shotId, Id frameId, int hold, bool isKey, const QString& keyLabel);
    void setRecordedInput(Id shotId, Id frameId, const QByteArray& input);
    // Inserts a layer and its canvas in every frame (canvases.size() == frames).
    void insertLayer(Id shotId, int index, Layer layer, std::vector<sim::CanvasState> canvases);
    std::pair<Layer, std::vector<sim::CanvasState>> takeLayer(Id shotId, int index);
    void moveLayer(Id shotId, int from, int to);
    void setLayer(Id shotId, const Layer& layer); // properties and mask, by layer.id
    void setCanvas(Id shotId, Id frameId, Id layerId, sim::CanvasState canvas);
    // Replaces the whole document (loading).
    void resetDocument(ProjectSettings settings, std::vector<Scene> scenes, Id nextId);

Q_SIGNALS:
    void settingsChanged();
    void structureChanged();                         // scenes or shots added/removed/renamed
    void framesChanged(ug::core::Id shotId);         // frames added/removed/moved/meta
    // A frame's recorded input was stored: nothing anyone shows or simulates changes (a frame
    // reloaded for it would drop a stroke in progress).
    void recordedInputChanged(ug::core::Id shotId, ug::core::Id frameId);
    void layersChanged(ug::core::Id shotId);         // layers added/removed/moved/properties
    void canvasChanged(ug::core::Id shotId, ug::core::Id frameId, ug::core::Id layerId);
    void referenceChanged(ug::core::Id shotId);
    void guidesChanged(ug::core::Id shotId);
    void filePathChanged(const QString& path);

private:
    Scene* sceneMut(Id id);
    Shot* shotMut(Id id);

    ProjectSettings m_settings;
    std::vector<Scene> m_scenes;
    Id m_nextId = 1;
    QUndoStack* m_undo;
    quint64 m_revision = 0;
    QString m_filePath;
    QString m_saveSerial;
};

} // namespace ug::core

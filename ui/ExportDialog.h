#pragma once
// File > Export: a shot as a colour-managed image sequence (core::Exporter) with a preview
// of the current frame as the file will hold it, progress and cancel. The export runs on a
// worker over a snapshot of the document, so the GUI keeps working.
#include <core/Document.h>
#include <core/Exporter.h>

#include <QDialog>
#include <QFutureWatcher>

#include <sim/Compositor.h>

#include <optional>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace ug::core {
class ColorConfig;
class Project;
} // namespace ug::core

namespace ug::ui {

class ExportDialog : public QDialog
{
    Q_OBJECT
public:
    ExportDialog(core::Project* project, core::Id shotId, int frameIndex, std::shared_ptr<const core::ColorConfig> config,
                 QWidget* parent = nullptr);
    ~ExportDialog() override;

    // The options as the dialog sets them (validated by core when exporting).
    core::ExportOptions options() const;
    void setPattern(const QString& pattern);
    // Runs the export with a progress dialog, after asking before it replaces frames that
    // exist; false when it failed or was cancelled, with the reason in lastError() (empty
    // when the user chose not to replace the frames). Public so tests can drive it.
    bool runExport();
    QString lastError() const { return m_lastError; }
    QStringList written() const { return m_written; }
    // Empty until the frame has been rendered (on a worker, so the dialog opens at once).
    QImage previewImage() const;
    bool previewReady() const { return m_frame.has_value(); }

private:
    void updateEnabled();
    void updatePreview();
    void browse();

    core::Project* m_project;
    core::Id m_shotId;
    int m_frameIndex;
    std::shared_ptr<const core::ColorConfig> m_config;
    QComboBox* m_format;
    QComboBox* m_colorSpace;
    QCheckBox* m_useDisplay;
    QComboBox* m_display;
    QComboBox* m_view;
    QSpinBox* m_first;
    QSpinBox* m_last;
    QDoubleSpinBox* m_scale;
    QCheckBox* m_alpha;
    QCheckBox* m_aovs;
    QComboBox* m_depth;
    QComboBox* m_compression;
    QLineEdit* m_pattern;
    QLabel* m_preview;
    QLabel* m_status;
    QStringList m_written;
    QString m_lastError;
    // The frame rendered once, in scene-linear light and scaled down to about the preview's
    // size; an option change only converts it again.
    std::optional<sim::Image> m_frame;
    QFutureWatcher<sim::Image> m_render;
};

} // namespace ug::ui

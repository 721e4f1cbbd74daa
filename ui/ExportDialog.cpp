#include "ExportDialog.h"

#include "FrameRenderer.h"

#include <core/ColorConfig.h>
#include <core/Project.h>
#include <core/ProjectStore.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>

namespace ug::ui {

namespace {
const char* kFormats[] = {"exr", "tiff", "png", "dpx"};

// `pattern` with its file name's extension made `ext`: only a suffix after the frame field
// is an extension ("shot.####" has none, and keeps its field).
QString withExtension(const QString& pattern, const QString& ext)
{
    const qsizetype slash = pattern.lastIndexOf(QLatin1Char('/'));
    const QString name = pattern.mid(slash + 1);
    const auto fields = core::ExportOptions::frameFieldSpans(name);
    const qsizetype fieldEnd = fields.empty() ? 0 : fields.back().second;
    const qsizetype dot = name.lastIndexOf(QLatin1Char('.'));
    const QString stem = dot >= fieldEnd && dot > 0 ? name.left(dot) : name;
    return pattern.left(slash + 1) + stem + QLatin1Char('.') + ext;
}
} // namespace

ExportDialog::ExportDialog(core::Project* project, core::Id shotId, int frameIndex,
                           std::shared_ptr<const core::ColorConfig> config, QWidget* parent)
    : QDialog(parent), m_project(project), m_shotId(shotId), m_frameIndex(frameIndex),
      m_config(config ? std::move(config)
                      : core::ColorConfig::builtin()) // never null: the lists below read it
{
    setWindowTitle(tr("Export Image Sequence"));
    setObjectName(QStringLiteral("exportDialog"));
    const core::Shot* shot = project->shot(shotId);
    const auto [first, last] = core::Exporter::frameRange(*shot);

    m_format = new QComboBox(this);
    m_format->setObjectName(QStringLiteral("format"));
    m_format->addItems({tr("OpenEXR"), tr("TIFF"), tr("PNG"), tr("DPX")});
    m_colorSpace = new QComboBox(this);
    m_colorSpace->setObjectName(QStringLiteral("colorSpace"));
    m_colorSpace->addItem(tr("Default for the format"), QString());
    for (const QString& cs : m_config->colorSpaces())
        m_colorSpace->addItem(cs, cs);
    m_useDisplay = new QCheckBox(tr("Apply a display and view instead"), this);
    m_useDisplay->setObjectName(QStringLiteral("useDisplay"));
    m_display = new QComboBox(this);
    m_display->addItems(m_config->displays());
    m_view = new QComboBox(this);
    auto fillViews = [this] {
        m_view->clear();
        m_view->addItems(m_config->views(m_display->currentText()));
    };
    fillViews();
    m_first = new QSpinBox(this);
    m_first->setObjectName(QStringLiteral("first"));
    m_last = new QSpinBox(this);
    m_last->setObjectName(QStringLiteral("last"));
    for (QSpinBox* s : {m_first, m_last})
        s->setRange(first, last);
    m_first->setValue(first);
    m_last->setValue(last);
    m_scale = new QDoubleSpinBox(this);
    m_scale->setRange(0.05, 8.0);
    m_scale->setSingleStep(0.25);
    m_scale->setValue(1.0);
    m_alpha = new QCheckBox(tr("Paint over a transparent substrate (alpha)"), this);
    m_aovs = new QCheckBox(tr("Add water, height, wetness and pigment channels (EXR)"), this);
    m_depth = new QComboBox(this);
    m_compression = new QComboBox(this);
    m_compression->addItems({QStringLiteral("zip"), QStringLiteral("piz"), QStringLiteral("dwaa"), QStringLiteral("zips"),
                             QStringLiteral("rle"), QStringLiteral("pxr24"), QStringLiteral("b44"), QStringLiteral("none")});
    m_pattern = new QLineEdit(this);
    m_pattern->setObjectName(QStringLiteral("pattern"));
    const QString base = project->filePath().isEmpty() ? QDir::homePath() : QFileInfo(project->filePath()).absolutePath();
    m_pattern->setText(base + QStringLiteral("/") + QString(shot->name).replace(QLatin1Char(' '), QLatin1Char('_')) +
                       QStringLiteral("_####.exr"));
    auto* browseButton = new QPushButton(tr("Browse\u2026"), this);
    auto* patternRow = new QHBoxLayout;
    patternRow->addWidget(m_pattern, 1);
    patternRow->addWidget(browseButton);
    auto* range = new QHBoxLayout;
    range->addWidget(m_first);
    range->addWidget(new QLabel(tr("to"), this));
    range->addWidget(m_last);
    range->addStretch(1);

    auto* form = new QFormLayout;
    form->addRow(tr("Format:"), m_format);
    form->addRow(tr("Bit depth:"), m_depth);
    form->addRow(tr("EXR compression:"), m_compression);
    form->addRow(tr("Colour space:"), m_colorSpace);
    form->addRow(QString(), m_useDisplay);
    form->addRow(tr("Display:"), m_display);
    form->addRow(tr("View:"), m_view);
    form->addRow(tr("Frames:"), range);
    form->addRow(tr("Resolution scale:"), m_scale);
    form->addRow(QString(), m_alpha);
    form->addRow(QString(), m_aovs);
    form->addRow(tr("Files:"), patternRow);

    m_preview = new QLabel(this);
    m_preview->setObjectName(QStringLiteral("preview"));
    m_preview->setMinimumSize(320, 200);
    m_preview->setAlignment(Qt::AlignCenter);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(this);
    buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole)->setObjectName(QStringLiteral("exportButton"));
    buttons->addButton(QDialogButtonBox::Close);
    auto* top = new QHBoxLayout;
    top->addLayout(form, 1);
    top->addWidget(m_preview, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(m_status);
    layout->addWidget(buttons);

    connect(browseButton, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(m_display, &QComboBox::currentTextChanged, this, [this, fillViews] {
        fillViews();
        updatePreview();
    });
    connect(m_format, &QComboBox::currentIndexChanged, this, [this] {
        // Keep the pattern's extension in step with the format.
        m_pattern->setText(
            withExtension(m_pattern->text(), core::ExportOptions::extension(options().format)));
        updateEnabled();
        updatePreview();
    });
    for (QComboBox* c : {m_colorSpace, m_view})
        connect(c, &QComboBox::currentIndexChanged, this, &ExportDialog::updatePreview);
    connect(m_useDisplay, &QCheckBox::toggled, this, [this] {
        updateEnabled();
        updatePreview();
    });
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        if (runExport())
            accept();
        else if (!m_lastError.isEmpty())
            QMessageBox::warning(this, tr("Export"), m_lastError);
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    updateEnabled();
    // Compositing a big frame takes seconds: on a worker, from copies (the planes are shared),
    // scaled down there by whole-pixel box averages to at most twice the preview's size.
    m_preview->setText(tr("Rendering the preview\u2026"));
    connect(&m_render, &QFutureWatcher<sim::Image>::finished, this, [this] {
        m_frame = m_render.result();
        updatePreview();
    });
    const int limit = 2 * std::max(m_preview->minimumWidth(), m_preview->minimumHeight());
    m_render.setFuture(
        QtConcurrent::run([settings = m_project->settings(), shot = *shot, index = m_frameIndex, limit] {
            FrameRenderer renderer(1);
            sim::Image full = renderer.composite(settings, shot, index);
            const int f = std::max(1, (std::max(full.width, full.height) + limit - 1) / std::max(1, limit));
            if (f == 1)
                return full;
            sim::Image small;
            small.width = full.width / f;
            small.height = full.height / f;
            small.channels = full.channels;
            small.pixels.assign(
                std::size_t(small.width) * std::size_t(small.height) * std::size_t(small.channels), 0.0f);
            const float norm = 1.0f / float(f * f);
            for (int y = 0; y < small.height; ++y)
                for (int x = 0; x < small.width; ++x)
                    for (int c = 0; c < small.channels; ++c) {
                        float sum = 0.0f;
                        for (int j = 0; j < f; ++j)
                            for (int i = 0; i < f; ++i)
                                sum += full.at(x * f + i, y * f + j, c);
                        small.pixels[(std::size_t(y) * std::size_t(small.width) + std::size_t(x)) *
                                         std::size_t(small.channels) +
                                     std::size_t(c)] = sum * norm;
                    }
            return small;
        }));
}

ExportDialog::~ExportDialog() = default;

void ExportDialog::updateEnabled()
{
    const bool exr = m_format->currentIndex() == 0;
    m_aovs->setEnabled(exr);
    m_compression->setEnabled(exr);
    m_alpha->setEnabled(m_format->currentIndex() != 3);
    m_colorSpace->setEnabled(!m_useDisplay->isChecked());
    m_display->setEnabled(m_useDisplay->isChecked());
    m_view->setEnabled(m_useDisplay->isChecked());
    const QString keep = m_depth->currentText();
    m_depth->clear();
    switch (m_format->currentIndex()) {
    case 0: m_depth->addItem(tr("16-bit half"), 16), m_depth->addItem(tr("32-bit float"), 32); break;
    case 1: m_depth->addItem(tr("16-bit"), 16), m_depth->addItem(tr("8-bit"), 8), m_depth->addItem(tr("32-bit float"), 32); break;
    case 2: m_depth->addItem(tr("8-bit"), 8), m_depth->addItem(tr("16-bit"), 16); break;
    default: m_depth->addItem(tr("10-bit"), 10), m_depth->addItem(tr("16-bit"), 16); break;
    }
    const int i = m_depth->findText(keep);
    if (i >= 0)
        m_depth->setCurrentIndex(i);
}

core::ExportOptions ExportDialog::options() const
{
    core::ExportOptions o;
    core::ExportOptions::formatFromName(QLatin1String(kFormats[std::max(0, m_format->currentIndex())]), o.format);
    o.pattern = m_pattern->text();
    if (const core::Shot* shot = m_project->shot(m_shotId))
        o.shot = shot->name;
    o.first = m_first->value();
    o.last = m_last->value();
    if (m_useDisplay->isChecked()) {
        o.display = m_display->currentText();
        o.view = m_view->currentText();
    } else {
        o.colorSpace = m_colorSpace->currentData().toString();
    }
    o.scale = m_scale->value();
    o.alpha = m_alpha->isEnabled() && m_alpha->isChecked();
    o.aovs = m_aovs->isEnabled() && m_aovs->isChecked();
    o.bits = m_depth->currentData().toInt();
    o.exrHalf = o.bits != 32;
    o.exrCompression = m_compression->currentText();
    return o;
}

void ExportDialog::setPattern(const QString& pattern)
{
    m_pattern->setText(pattern);
}

void ExportDialog::browse()
{
    const QString ext = core::ExportOptions::extension(options().format);
    QString file = QFileDialog::getSaveFileName(this, tr("Export to"), m_pattern->text(), tr("Image sequence (*.%1)").arg(ext));
    if (file.isEmpty())
        return;
    // A chosen name without a frame field becomes a numbered pattern: name_####.ext
    if (core::ExportOptions::frameFieldSpans(QFileInfo(file).fileName()).empty()) {
        const QFileInfo fi(file);
        file = fi.absolutePath() + QLatin1Char('/') + fi.completeBaseName() + QStringLiteral("_####.") + ext;
    }
    m_pattern->setText(file);
}

QImage ExportDialog::previewImage() const
{
    return m_preview->pixmap().toImage();
}

void ExportDialog::updatePreview()
{
    if (!m_frame)
        return; // comes with the render
    sim::Image img = *m_frame;
    const core::ExportOptions o = options();
    // What the file will hold, shown on this monitor: display-referred outputs as they
    // are, scene-referred ones through the default view.
    QImage shown;
    const QString space = o.effectiveColorSpace(*m_config);
    const bool encoded = !o.display.isEmpty() || space == QLatin1String("sRGB Encoded Rec.709") ||
                         space == QLatin1String("Gamma 2.4 Rec.709");
    QString err;
    bool ok = true;
    if (!o.display.isEmpty()) {
        std::vector<float> rgba(std::size_t(img.width) * std::size_t(img.height) * 4, 1.0f);
        for (std::size_t i = 0; i < std::size_t(img.width) * std::size_t(img.height); ++i)
            for (int c = 0; c < 3; ++c)
                rgba[i * 4 + std::size_t(c)] = img.pixels[i * 3 + std::size_t(c)];
        ok = m_config->applyDisplay(rgba.data(), img.width, img.height, o.display, o.view, &err);
        for (std::size_t i = 0; i < std::size_t(img.width) * std::size_t(img.height); ++i)
            for (int c = 0; c < 3; ++c)
                img.pixels[i * 3 + std::size_t(c)] = rgba[i * 4 + std::size_t(c)];
    } else if (encoded) {
        ok = m_config->fromSource(img.pixels.data(), img.width, img.height, 3, space, &err);
    }
    if (!ok) {
        m_status->setText(err);
        return;
    }
    if (encoded) {
        shown = QImage(img.width, img.height, QImage::Format_RGB888);
        for (int y = 0; y < img.height; ++y) {
            uchar* line = shown.scanLine(y);
            for (int x = 0; x < img.width; ++x)
                for (int c = 0; c < 3; ++c)
                    line[x * 3 + c] = uchar(std::clamp(img.at(x, y, c), 0.0f, 1.0f) * 255.0f + 0.5f);
        }
    } else {
        const QString display = m_config->defaultDisplay();
        shown = FrameRenderer::toDisplay(img, m_config.get(), display, m_config->defaultView(display));
    }
    m_preview->setPixmap(QPixmap::fromImage(shown.scaled(m_preview->minimumSize(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
    const int frames = o.last - o.first + 1;
    m_status->setText(tr("%n frame(s) in %1, from frame %2 to %3", nullptr, frames)
                          .arg(encoded ? (o.display.isEmpty() ? space : o.display + QStringLiteral(" / ") + o.view) : space)
                          .arg(o.first)
                          .arg(o.last));
}

bool ExportDialog::runExport()
{
    const core::ExportOptions o = options();
    for (const QString& problem : {o.validate(*m_config), o.checkOutputFolder()})
        if (!problem.isEmpty()) {
            m_lastError = problem;
            return false;
        }
    // Frames already there are replaced only when the user says so, as Save As asks.
    if (const QString existing = o.firstExistingFile(o.first, o.last); !existing.isEmpty()) {
        int count = 0;
        for (int n = o.first; n <= o.last; ++n)
            count += QFileInfo::exists(o.fileName(n)) ? 1 : 0;
        const auto answer = QMessageBox::question(
            this, tr("Export"),
            tr("%n of the frames to export already exist, the first %1. Replace them?", nullptr, count)
                .arg(QFileInfo(existing).fileName()),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes) {
            m_lastError.clear(); // the user's choice: nothing to warn about
            return false;
        }
    }
    const int total = o.last - o.first + 1;
    QProgressDialog progress(tr("Exporting %n frame(s)\u2026", nullptr, total), tr("Cancel"), 0, total, this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    progress.setObjectName(QStringLiteral("exportProgress"));
    std::atomic<int> done{0};
    std::atomic<bool> cancel{false};
    // A copy of the document for the worker: planes are shared, nothing is duplicated.
    const core::DocumentSnapshot snap = core::ProjectStore::snapshot(*m_project);
    const core::Id shotId = m_shotId;
    const auto config = m_config;
    QFutureWatcher<core::Exporter::Result> watcher;
    QEventLoop loop;
    connect(&watcher, &QFutureWatcher<core::Exporter::Result>::finished, &loop, &QEventLoop::quit);
    watcher.setFuture(QtConcurrent::run([snap, shotId, o, config, &done, &cancel] {
        core::Project copy;
        copy.resetDocument(snap.settings, snap.scenes, snap.nextId);
        return core::Exporter::exportShot(copy, shotId, o, config, [&](int d, int) {
            done = d;
            return !cancel.load();
        });
    }));
    QTimer tick;
    connect(&tick, &QTimer::timeout, this, [&] {
        progress.setValue(done.load());
        if (progress.wasCanceled())
            cancel = true;
    });
    tick.start(50);
    loop.exec();
    tick.stop();
    progress.setValue(total);
    const core::Exporter::Result r = watcher.result();
    m_written = r.written;
    if (!r.ok) {
        m_lastError = r.cancelled ? tr("Export cancelled: %n frame(s) written, each one whole.", nullptr, int(r.written.size()))
                                  : r.error;
        return false;
    }
    m_status->setText(tr("%n frame(s) written: %1 \u2026 %2", nullptr, int(r.written.size()))
                          .arg(r.written.isEmpty() ? QString() : r.written.first(), r.written.isEmpty() ? QString() : r.written.last()));
    return true;
}

} // namespace ug::ui

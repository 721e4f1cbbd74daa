#include "ToolsDock.h"

#include "FootprintPreview.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <QFormLayout>
#include <QGridLayout>
#include <QSettings>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ug::ui {

namespace {
QSlider* unitSlider(QWidget* parent, const QString& name)
{
    auto* s = new QSlider(Qt::Horizontal, parent);
    s->setObjectName(name);
    s->setRange(0, 100);
    return s;
}
} // namespace

ToolsDock::ToolsDock(QWidget* parent) : QDockWidget(tr("Tools"), parent)
{
    setObjectName(QStringLiteral("ToolsDock"));
    for (int t = 0; t < core::kToolCount; ++t)
        m_settings[std::size_t(t)] = core::ToolSettings::defaultsFor(core::ToolId(t));

    auto* w = new QWidget(this);
    auto* v = new QVBoxLayout(w);
    v->setContentsMargins(4, 4, 4, 4);
    auto* grid = new QGridLayout;
    grid->setSpacing(2);
    m_group = new QButtonGroup(this);
    m_group->setExclusive(true);
    // The painting tools; the mask tools live here too but are reached from the layers dock.
    for (int t = 0; t < core::kToolCount; ++t) {
        auto* b = new QToolButton(w);
        b->setObjectName(QStringLiteral("tool-%1").arg(QLatin1String(core::toolKey(core::ToolId(t)))));
        b->setText(core::toolName(core::ToolId(t)));
        b->setCheckable(true);
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        m_group->addButton(b, t);
        grid->addWidget(b, t / 2, t % 2);
    }
    m_group->button(0)->setChecked(true);
    connect(m_group, &QButtonGroup::idClicked, this, [this](int id) { setActiveTool(core::ToolId(id)); });
    v->addLayout(grid);

    auto* form = new QFormLayout;
    m_size = new QDoubleSpinBox(w);
    m_size->setObjectName(QStringLiteral("toolSize"));
    m_size->setRange(0.1, 200.0);
    m_size->setDecimals(1);
    m_size->setSuffix(tr(" mm"));
    form->addRow(tr("Size"), m_size);
    m_response = new QDoubleSpinBox(w);
    m_response->setObjectName(QStringLiteral("toolPressureResponse"));
    m_response->setRange(0.1, 10.0);
    m_response->setSingleStep(0.1);
    m_response->setToolTip(tr("Below 1 the tool responds to a light touch, above 1 it needs a firm one"));
    form->addRow(tr("Pressure response"), m_response);
    m_load = unitSlider(w, QStringLiteral("toolLoad"));
    m_load->setToolTip(tr("How much pigment the tool carries"));
    form->addRow(tr("Load"), m_load);
    m_water = unitSlider(w, QStringLiteral("toolWater"));
    form->addRow(tr("Water"), m_water);
    m_hardness = unitSlider(w, QStringLiteral("toolHardness"));
    form->addRow(tr("Hardness"), m_hardness);
    m_strength = unitSlider(w, QStringLiteral("toolStrength"));
    form->addRow(tr("Strength"), m_strength);
    v->addLayout(form);

    // The brush itself (shown while the Brush tool is active).
    m_brushBox = new QGroupBox(tr("Brush"), w);
    m_brushBox->setObjectName(QStringLiteral("brushBox"));
    auto* bv = new QVBoxLayout(m_brushBox);
    bv->setContentsMargins(4, 4, 4, 4);
    auto* row = new QHBoxLayout;
    m_brushPreset = new QComboBox(m_brushBox);
    m_brushPreset->setObjectName(QStringLiteral("brushPreset"));
    m_brushPreset->setToolTip(tr("The virtual brush: its tuft's shape, stiffness and friction"));
    row->addWidget(m_brushPreset, 1);
    auto* edit = new QPushButton(tr("Edit…"), m_brushBox);
    edit->setObjectName(QStringLiteral("editBrushes"));
    edit->setToolTip(tr("Edit the project's brushes"));
    row->addWidget(edit);
    bv->addLayout(row);
    m_keepLoad = new QCheckBox(tr("Keep paint between strokes"), m_brushBox);
    m_keepLoad->setObjectName(QStringLiteral("keepBrushLoad"));
    m_keepLoad->setToolTip(tr("On: the brush carries what is left on it, and what it picked up, into the next "
                              "stroke until you reload or clean it. Off: every stroke starts freshly loaded."));
    bv->addWidget(m_keepLoad);
    auto* row2 = new QHBoxLayout;
    auto* reload = new QPushButton(tr("Reload"), m_brushBox);
    reload->setObjectName(QStringLiteral("reloadBrush"));
    reload->setToolTip(tr("Dip the brush in the palette: the next stroke starts with the tool's load and water"));
    auto* clean = new QPushButton(tr("Clean"), m_brushBox);
    clean->setObjectName(QStringLiteral("cleanBrush"));
    clean->setToolTip(tr("Rinse the brush: the next stroke starts with water only, and picks pigment up from the canvas"));
    row2->addWidget(reload);
    row2->addWidget(clean);
    bv->addLayout(row2);
    v->addWidget(m_brushBox);
    // Mouse-only, like the tool buttons: the keyboard stays with the canvas (Space flips,
    // [ and ] size the brush), so a click here must not take it.
    for (QWidget* c : {static_cast<QWidget*>(m_brushPreset), static_cast<QWidget*>(edit), static_cast<QWidget*>(m_keepLoad),
                       static_cast<QWidget*>(reload), static_cast<QWidget*>(clean)})
        c->setFocusPolicy(Qt::NoFocus);
    connect(m_brushPreset, &QComboBox::activated, this, &ToolsDock::setActiveBrush);
    connect(edit, &QPushButton::clicked, this, &ToolsDock::editBrushesRequested);
    connect(m_keepLoad, &QCheckBox::toggled, this, &ToolsDock::setKeepBrushLoad);
    connect(reload, &QPushButton::clicked, this, &ToolsDock::reloadBrushRequested);
    connect(clean, &QPushButton::clicked, this, &ToolsDock::cleanBrushRequested);
    setBrushPresets({});

    m_preview = new FootprintPreview(w);
    v->addWidget(m_preview);
    v->addStretch(1);
    setWidget(w);

    connect(m_size, &QDoubleSpinBox::valueChanged, this, &ToolsDock::readControls);
    connect(m_response, &QDoubleSpinBox::valueChanged, this, &ToolsDock::readControls);
    for (QSlider* s : {m_load, m_water, m_hardness, m_strength})
        connect(s, &QSlider::valueChanged, this, &ToolsDock::readControls);
    showSettings();
}

void ToolsDock::setActiveTool(core::ToolId tool)
{
    if (QAbstractButton* b = m_group->button(int(tool)))
        b->setChecked(true);
    if (tool == m_active)
        return;
    m_active = tool;
    showSettings();
    Q_EMIT activeToolChanged(tool);
}

void ToolsDock::setSettings(core::ToolId tool, const core::ToolSettings& settings)
{
    if (!settings.validate().isEmpty())
        return;
    m_settings[std::size_t(tool)] = settings;
    if (tool == m_active)
        showSettings();
    Q_EMIT settingsChanged(tool, settings);
}

void ToolsDock::setPigment(int paletteIndex)
{
    for (int t = 0; t < core::kToolCount; ++t) {
        core::ToolSettings s = m_settings[std::size_t(t)];
        if (s.pigment == paletteIndex)
            continue;
        s.pigment = paletteIndex;
        setSettings(core::ToolId(t), s);
    }
}

void ToolsDock::scaleSize(double factor)
{
    core::ToolSettings s = settings(m_active);
    s.sizeMm = std::clamp(s.sizeMm * factor, 0.1, 200.0);
    setSettings(m_active, s);
}

QString ToolsDock::brushDisplayName(const QString& name)
{
    static const std::pair<const char*, const char*> kBuiltIn[] = {
        {"round", QT_TR_NOOP("Round")},   {"flat", QT_TR_NOOP("Flat")},   {"filbert", QT_TR_NOOP("Filbert")},
        {"fan", QT_TR_NOOP("Fan")},       {"rigger", QT_TR_NOOP("Rigger")}, {"mop", QT_TR_NOOP("Mop")},
        {"knife", QT_TR_NOOP("Palette knife")}};
    for (const auto& [key, text] : kBuiltIn)
        if (name == QLatin1String(key))
            return tr(text);
    return name;
}

void ToolsDock::setBrushPresets(const QStringList& names)
{
    m_updating = true;
    m_brushPreset->clear();
    if (names.isEmpty())
        m_brushPreset->addItem(brushDisplayName(QStringLiteral("round")));
    else
        m_brushPreset->addItems(names);
    m_updating = false;
    const int keep = std::clamp(m_brush, 0, m_brushPreset->count() - 1);
    m_brushPreset->setCurrentIndex(keep);
    if (keep != m_brush) {
        m_brush = keep;
        Q_EMIT activeBrushChanged(keep);
    }
}

void ToolsDock::setActiveBrush(int index)
{
    if (index < 0 || index >= m_brushPreset->count())
        return;
    m_brushPreset->setCurrentIndex(index);
    if (index == m_brush)
        return;
    m_brush = index;
    Q_EMIT activeBrushChanged(index);
}

void ToolsDock::setKeepBrushLoad(bool on)
{
    if (m_keepLoad->isChecked() != on)
        m_keepLoad->setChecked(on); // comes back here through toggled()
    if (on == m_keep)
        return;
    m_keep = on;
    Q_EMIT keepBrushLoadChanged(on);
}

void ToolsDock::showSettings()
{
    m_brushBox->setVisible(m_active == core::ToolId::Brush);
    const core::ToolSettings& s = m_settings[std::size_t(m_active)];
    m_updating = true;
    m_size->setValue(s.sizeMm);
    m_response->setValue(s.pressureResponse);
    m_load->setValue(int(std::lround(s.load * 100)));
    m_water->setValue(int(std::lround(s.water * 100)));
    m_hardness->setValue(int(std::lround(s.hardness * 100)));
    m_strength->setValue(int(std::lround(s.strength * 100)));
    m_updating = false;
    m_preview->setTool(m_active, s);
}

void ToolsDock::readControls()
{
    if (m_updating)
        return;
    core::ToolSettings s = m_settings[std::size_t(m_active)];
    s.sizeMm = m_size->value();
    s.pressureResponse = m_response->value();
    s.load = m_load->value() / 100.0;
    s.water = m_water->value() / 100.0;
    s.hardness = m_hardness->value() / 100.0;
    s.strength = m_strength->value() / 100.0;
    if (s == m_settings[std::size_t(m_active)])
        return;
    m_settings[std::size_t(m_active)] = s;
    m_preview->setTool(m_active, s);
    Q_EMIT settingsChanged(m_active, s);
}

void ToolsDock::saveSettings() const
{
    QSettings q;
    q.beginGroup(QStringLiteral("tools"));
    q.setValue(QStringLiteral("active"), QLatin1String(core::toolKey(m_active)));
    q.setValue(QStringLiteral("brushPreset"), m_brush);
    q.setValue(QStringLiteral("keepBrushLoad"), m_keep);
    for (int t = 0; t < core::kToolCount; ++t) {
        const core::ToolSettings& s = m_settings[std::size_t(t)];
        q.beginGroup(QLatin1String(core::toolKey(core::ToolId(t))));
        q.setValue(QStringLiteral("size"), s.sizeMm);
        q.setValue(QStringLiteral("pressureResponse"), s.pressureResponse);
        q.setValue(QStringLiteral("load"), s.load);
        q.setValue(QStringLiteral("water"), s.water);
        q.setValue(QStringLiteral("hardness"), s.hardness);
        q.setValue(QStringLiteral("strength"), s.strength);
        q.endGroup();
    }
    q.endGroup();
}

void ToolsDock::restoreSettings()
{
    QSettings q;
    q.beginGroup(QStringLiteral("tools"));
    for (int t = 0; t < core::kToolCount; ++t) {
        core::ToolSettings s = m_settings[std::size_t(t)];
        q.beginGroup(QLatin1String(core::toolKey(core::ToolId(t))));
        s.sizeMm = q.value(QStringLiteral("size"), s.sizeMm).toDouble();
        s.pressureResponse = q.value(QStringLiteral("pressureResponse"), s.pressureResponse).toDouble();
        s.load = q.value(QStringLiteral("load"), s.load).toDouble();
        s.water = q.value(QStringLiteral("water"), s.water).toDouble();
        s.hardness = q.value(QStringLiteral("hardness"), s.hardness).toDouble();
        s.strength = q.value(QStringLiteral("strength"), s.strength).toDouble();
        q.endGroup();
        if (s.validate().isEmpty())
            setSettings(core::ToolId(t), s);
    }
    core::ToolId active;
    if (core::toolFromKey(q.value(QStringLiteral("active")).toString(), active))
        setActiveTool(active);
    setActiveBrush(q.value(QStringLiteral("brushPreset"), 0).toInt());
    setKeepBrushLoad(q.value(QStringLiteral("keepBrushLoad"), false).toBool());
    q.endGroup();
}

} // namespace ug::ui

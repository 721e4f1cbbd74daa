#include "BrushPresetDialog.h"

#include "ToolsDock.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <set>
#include <stdexcept>

namespace ug::ui {

using BP = sim::brush::BrushPreset;

BrushPresetDialog::BrushPresetDialog(const std::vector<BP>& presets, QWidget* parent)
    : QDialog(parent), m_presets(presets.empty() ? BP::defaults() : presets)
{
    setWindowTitle(tr("Brushes"));
    setObjectName(QStringLiteral("brushPresetDialog"));
    auto* top = new QHBoxLayout;
    auto* left = new QVBoxLayout;
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("brushList"));
    left->addWidget(m_list, 1);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("New"), this);
    add->setObjectName(QStringLiteral("addBrush"));
    add->setToolTip(tr("A new brush, copied from the selected one"));
    auto* remove = new QPushButton(tr("Remove"), this);
    remove->setObjectName(QStringLiteral("removeBrush"));
    auto* defaults = new QPushButton(tr("Defaults"), this);
    defaults->setObjectName(QStringLiteral("defaultBrushes"));
    defaults->setToolTip(tr("Round, flat, filbert, fan, rigger, mop and palette knife as shipped"));
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addWidget(defaults);
    left->addLayout(buttons);
    top->addLayout(left);

    auto* form = new QFormLayout;
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("brushName"));
    m_name->setMaxLength(100);
    form->addRow(tr("Name"), m_name);
    struct Spec
    {
        double BP::*member;
        const char* label;
        const char* tip;
        double lo, hi, step;
        int decimals;
        const char* suffix;
        const char* object;
    };
    // The ranges are BrushPreset::validate()'s.
    const Spec specs[] = {
        {&BP::lengthMm, QT_TR_NOOP("Length"), QT_TR_NOOP("Ferrule to tip, at rest, at the default 4 mm size"), 0.1, 200, 0.5, 2, " mm", "brushLength"},
        {&BP::widthMm, QT_TR_NOOP("Width"), QT_TR_NOOP("Across the wide side at the ferrule"), 0.05, 200, 0.5, 2, " mm", "brushWidth"},
        {&BP::thicknessMm, QT_TR_NOOP("Thickness"), QT_TR_NOOP("Across the thin side (the width, for a round brush)"), 0.05, 200, 0.5, 2, " mm", "brushThickness"},
        {&BP::taper, QT_TR_NOOP("Taper"), QT_TR_NOOP("1 comes to a point, 0 stays as wide as the root, below 0 flares like a fan"), -3.0, 0.98, 0.05, 2, "", "brushTaper"},
        {&BP::tipShape, QT_TR_NOOP("Tip shape"), QT_TR_NOOP("Larger keeps the width further towards the tip"), 0.25, 16, 0.25, 2, "", "brushTipShape"},
        {&BP::chisel, QT_TR_NOOP("Chisel"), QT_TR_NOOP("How much thinner the tuft gets towards the tip (a flat's edge)"), 0.0, 0.95, 0.05, 2, "", "brushChisel"},
        {&BP::stiffness, QT_TR_NOOP("Stiffness"), QT_TR_NOOP("Bending stiffness; friction is relative to it"), 0.01, 100, 0.1, 2, "", "brushStiffness"},
        {&BP::flatStiffness, QT_TR_NOOP("Flat stiffness"), QT_TR_NOOP("How many times harder it bends towards its wide side"), 1.0, 100, 0.5, 2, "", "brushFlatStiffness"},
        {&BP::restCurve, QT_TR_NOOP("Rest curve"), QT_TR_NOOP("The tuft's set over its length, in radians"), -1.5, 1.5, 0.01, 3, " rad", "brushRestCurve"},
        {&BP::friction, QT_TR_NOOP("Friction"), QT_TR_NOOP("Along the bristles: how much the tuft drags"), 0.0, 10, 0.05, 2, "", "brushFriction"},
        {&BP::frictionAnisotropy, QT_TR_NOOP("Friction across"), QT_TR_NOOP("Friction across the bristles, times the friction along them"), 1.0, 100, 0.5, 2, "×", "brushAnisotropy"},
        {&BP::splay, QT_TR_NOOP("Splay"), QT_TR_NOOP("How much wider the bundle gets when pressed flat"), 0.0, 5, 0.1, 2, "", "brushSplay"},
        {&BP::pressDepth, QT_TR_NOOP("Press depth"), QT_TR_NOOP("The part of the length the ferrule sinks at full pressure"), 0.0, 0.9, 0.05, 2, "", "brushPressDepth"},
        {&BP::capacity, QT_TR_NOOP("Capacity"), QT_TR_NOOP("Water held per volume of tuft"), 0.0, 1.0, 0.05, 2, "", "brushCapacity"},
        {&BP::streaks, QT_TR_NOOP("Streaks"), QT_TR_NOOP("How strongly single bristles show in the stroke"), 0.0, 1.0, 0.05, 2, "", "brushStreaks"},
    };
    for (const Spec& sp : specs) {
        auto* box = new QDoubleSpinBox(this);
        box->setObjectName(QLatin1String(sp.object));
        box->setRange(sp.lo, sp.hi);
        box->setSingleStep(sp.step);
        box->setDecimals(sp.decimals);
        box->setSuffix(QString::fromUtf8(sp.suffix));
        box->setToolTip(tr(sp.tip));
        form->addRow(tr(sp.label), box);
        m_reals.push_back({sp.member, box});
        connect(box, &QDoubleSpinBox::valueChanged, this, &BrushPresetDialog::readControls);
    }
    m_bristles = new QSpinBox(this);
    m_bristles->setObjectName(QStringLiteral("brushBristles"));
    m_bristles->setRange(0, 200);
    m_bristles->setToolTip(tr("Streaks across the bundle (0: none)"));
    form->addRow(tr("Bristle streaks"), m_bristles);
    m_segments = new QSpinBox(this);
    m_segments->setObjectName(QStringLiteral("brushSegments"));
    m_segments->setRange(2, 32);
    m_segments->setToolTip(tr("Spine segments of the simulated tuft: more bend more smoothly and cost more"));
    form->addRow(tr("Segments"), m_segments);
    m_rigid = new QCheckBox(tr("Rigid (a palette knife's blade)"), this);
    m_rigid->setObjectName(QStringLiteral("brushRigid"));
    form->addRow(QString(), m_rigid);
    top->addLayout(form, 1);

    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto* v = new QVBoxLayout(this);
    v->addLayout(top);
    v->addWidget(box);

    connect(m_name, &QLineEdit::textEdited, this, &BrushPresetDialog::readControls);
    connect(m_bristles, &QSpinBox::valueChanged, this, &BrushPresetDialog::readControls);
    connect(m_segments, &QSpinBox::valueChanged, this, &BrushPresetDialog::readControls);
    connect(m_rigid, &QCheckBox::toggled, this, &BrushPresetDialog::readControls);
    connect(m_list, &QListWidget::currentRowChanged, this, &BrushPresetDialog::selectPreset);
    connect(add, &QPushButton::clicked, this, &BrushPresetDialog::addPreset);
    connect(remove, &QPushButton::clicked, this, &BrushPresetDialog::removePreset);
    connect(defaults, &QPushButton::clicked, this, &BrushPresetDialog::restoreDefaults);
    connect(box, &QDialogButtonBox::accepted, this, &BrushPresetDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &BrushPresetDialog::reject);
    refreshList();
    selectPreset(0);
}

void BrushPresetDialog::refreshList()
{
    m_updating = true;
    m_list->clear();
    for (const BP& p : m_presets)
        m_list->addItem(ToolsDock::brushDisplayName(QString::fromStdString(p.name)));
    m_list->setCurrentRow(m_current);
    m_updating = false;
}

void BrushPresetDialog::selectPreset(int index)
{
    if (m_updating || index < 0 || index >= int(m_presets.size()))
        return;
    m_current = index;
    if (m_list->currentRow() != index) {
        m_updating = true;
        m_list->setCurrentRow(index);
        m_updating = false;
    }
    showPreset();
}

void BrushPresetDialog::showPreset()
{
    const BP& p = m_presets[std::size_t(m_current)];
    m_updating = true;
    m_name->setText(QString::fromStdString(p.name));
    for (const RealField& f : m_reals)
        f.box->setValue(p.*f.member);
    m_bristles->setValue(p.bristles);
    m_segments->setValue(p.segments);
    m_rigid->setChecked(p.rigid);
    m_updating = false;
}

void BrushPresetDialog::readControls()
{
    if (m_updating)
        return;
    BP& p = m_presets[std::size_t(m_current)];
    p.name = m_name->text().trimmed().toStdString();
    for (const RealField& f : m_reals)
        p.*f.member = f.box->value();
    p.bristles = m_bristles->value();
    p.segments = m_segments->value();
    p.rigid = m_rigid->isChecked();
    if (QListWidgetItem* item = m_list->item(m_current))
        item->setText(ToolsDock::brushDisplayName(QString::fromStdString(p.name)));
}

void BrushPresetDialog::addPreset()
{
    if (m_presets.size() >= 16)
        return;
    BP copy = m_presets[std::size_t(m_current)];
    std::set<std::string> names;
    for (const BP& p : m_presets)
        names.insert(p.name);
    for (int n = 2;; ++n) {
        const std::string candidate = copy.name + " " + std::to_string(n);
        if (!names.count(candidate)) {
            copy.name = candidate;
            break;
        }
    }
    m_presets.insert(m_presets.begin() + m_current + 1, copy);
    ++m_current;
    refreshList();
    showPreset();
}

void BrushPresetDialog::removePreset()
{
    if (m_presets.size() <= 1)
        return;
    m_presets.erase(m_presets.begin() + m_current);
    m_current = std::min(m_current, int(m_presets.size()) - 1);
    refreshList();
    showPreset();
}

void BrushPresetDialog::restoreDefaults()
{
    m_presets = BP::defaults();
    m_current = 0;
    refreshList();
    showPreset();
}

QString BrushPresetDialog::problem() const
{
    std::set<std::string> names;
    for (std::size_t i = 0; i < m_presets.size(); ++i) {
        const BP& p = m_presets[i];
        if (p.name.empty())
            return tr("Brush %1 has no name.").arg(i + 1);
        if (!names.insert(p.name).second)
            return tr("Two brushes are called '%1'.").arg(QString::fromStdString(p.name));
        try {
            p.validate();
        } catch (const std::invalid_argument& e) {
            return QString::fromUtf8(e.what());
        }
    }
    return {};
}

void BrushPresetDialog::accept()
{
    const QString why = problem();
    if (!why.isEmpty()) {
        QMessageBox::warning(this, tr("Brushes"), why);
        return;
    }
    QDialog::accept();
}

} // namespace ug::ui

#include "PigmentDialog.h"

#include "PigmentSwatch.h"

#include <sim/KubelkaMunk.h>

#include <QColorDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace ug::ui {

namespace {
void paintButton(QPushButton* b, const QColor& c)
{
    b->setStyleSheet(QStringLiteral("QPushButton { background: %1; color: %2; }")
                         .arg(c.name(), c.lightnessF() > 0.5 ? QStringLiteral("black") : QStringLiteral("white")));
}
} // namespace

PigmentDialog::PigmentDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("New Pigment"));
    auto* v = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_name = new QLineEdit(tr("My pigment"), this);
    m_name->setObjectName(QStringLiteral("pigmentName"));
    form->addRow(tr("Name"), m_name);
    m_byKS = new QRadioButton(tr("By absorption K and scattering S"), this);
    m_bySwatch = new QRadioButton(tr("By a swatch over white and over black"), this);
    m_bySwatch->setChecked(true);
    form->addRow(m_bySwatch);
    form->addRow(m_byKS);
    v->addLayout(form);

    m_pages = new QStackedWidget(this);
    auto* swatch = new QWidget(m_pages);
    auto* sf = new QFormLayout(swatch);
    m_whiteButton = new QPushButton(tr("Pick\u2026"), swatch);
    m_blackButton = new QPushButton(tr("Pick\u2026"), swatch);
    connect(m_whiteButton, &QPushButton::clicked, this, [this] { pickColor(true); });
    connect(m_blackButton, &QPushButton::clicked, this, [this] { pickColor(false); });
    sf->addRow(tr("Over white"), m_whiteButton);
    sf->addRow(tr("Over black"), m_blackButton);
    m_pages->addWidget(swatch);

    auto* ks = new QWidget(m_pages);
    auto* g = new QGridLayout(ks);
    const QString channels[3] = {tr("Red"), tr("Green"), tr("Blue")};
    g->addWidget(new QLabel(tr("K"), ks), 1, 0);
    g->addWidget(new QLabel(tr("S"), ks), 2, 0);
    for (int c = 0; c < 3; ++c) {
        g->addWidget(new QLabel(channels[c], ks), 0, c + 1);
        m_K[std::size_t(c)] = new QDoubleSpinBox(ks);
        m_S[std::size_t(c)] = new QDoubleSpinBox(ks);
        for (QDoubleSpinBox* b : {m_K[std::size_t(c)], m_S[std::size_t(c)]}) {
            b->setRange(0.0, 100.0);
            b->setDecimals(3);
            b->setSingleStep(0.05);
            connect(b, &QDoubleSpinBox::valueChanged, this, &PigmentDialog::recompute);
        }
        g->addWidget(m_K[std::size_t(c)], 1, c + 1);
        g->addWidget(m_S[std::size_t(c)], 2, c + 1);
    }
    m_K[0]->setValue(0.2);
    m_K[1]->setValue(0.8);
    m_K[2]->setValue(1.2);
    for (auto* s : m_S)
        s->setValue(0.1);
    m_pages->addWidget(ks);
    v->addWidget(m_pages);

    auto* props = new QFormLayout;
    m_density = new QDoubleSpinBox(this);
    m_density->setRange(0.001, 1.0); // what LayerSetup::validate and the palette JSON accept
    m_density->setDecimals(3);
    m_density->setValue(0.05);
    m_staining = new QDoubleSpinBox(this);
    m_staining->setRange(0.01, 100.0);
    m_staining->setValue(1.0);
    m_granulation = new QDoubleSpinBox(this);
    m_granulation->setRange(0.0, 1.0);
    m_granulation->setSingleStep(0.05);
    m_granulation->setValue(0.5);
    props->addRow(tr("Density"), m_density);
    props->addRow(tr("Staining"), m_staining);
    props->addRow(tr("Granulation"), m_granulation);
    v->addLayout(props);
    for (QDoubleSpinBox* b : {m_density, m_staining, m_granulation})
        connect(b, &QDoubleSpinBox::valueChanged, this, &PigmentDialog::recompute);

    m_preview = new QLabel(this);
    m_preview->setMinimumHeight(28);
    v->addWidget(m_preview);
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("pigmentError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #b02020;"));
    v->addWidget(m_error);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    v->addWidget(m_buttons);

    connect(m_bySwatch, &QRadioButton::toggled, this, [this](bool on) {
        m_pages->setCurrentIndex(on ? 0 : 1);
        recompute();
    });
    connect(m_name, &QLineEdit::textChanged, this, &PigmentDialog::recompute);
    recompute();
}

void PigmentDialog::setName(const QString& name)
{
    m_name->setText(name);
}

void PigmentDialog::setSwatch(const QColor& overWhite, const QColor& overBlack)
{
    m_overWhite = overWhite;
    m_overBlack = overBlack;
    m_bySwatch->setChecked(true);
    recompute();
}

void PigmentDialog::setKS(const std::array<float, 3>& K, const std::array<float, 3>& S)
{
    for (int c = 0; c < 3; ++c) {
        m_K[std::size_t(c)]->setValue(K[std::size_t(c)]);
        m_S[std::size_t(c)]->setValue(S[std::size_t(c)]);
    }
    m_byKS->setChecked(true);
    recompute();
}

void PigmentDialog::pickColor(bool white)
{
    const QColor c = QColorDialog::getColor(white ? m_overWhite : m_overBlack, this,
                                            white ? tr("Swatch over white") : tr("Swatch over black"));
    if (!c.isValid())
        return;
    (white ? m_overWhite : m_overBlack) = c;
    recompute();
}

void PigmentDialog::recompute()
{
    if (!m_buttons)
        return; // still being built
    paintButton(m_whiteButton, m_overWhite);
    paintButton(m_blackButton, m_overBlack);
    sim::Pigment p;
    p.name = m_name->text().trimmed().toStdString();
    p.density = float(m_density->value());
    p.staining = float(m_staining->value());
    p.granulation = float(m_granulation->value());
    QString error;
    if (p.name.empty())
        error = tr("The pigment needs a name.");
    if (m_bySwatch->isChecked()) {
        const sim::Rgb Rw{PigmentSwatch::linearFromSrgb(m_overWhite.redF()),
                          PigmentSwatch::linearFromSrgb(m_overWhite.greenF()),
                          PigmentSwatch::linearFromSrgb(m_overWhite.blueF())};
        const sim::Rgb Rb{PigmentSwatch::linearFromSrgb(m_overBlack.redF()),
                          PigmentSwatch::linearFromSrgb(m_overBlack.greenF()),
                          PigmentSwatch::linearFromSrgb(m_overBlack.blueF())};
        sim::Rgb K, S;
        std::string why;
        // The inversion's own reason is the simulator's English; the one a painter can act
        // on (0 < over black < over white < 1 in every channel) is said here, translated.
        const QString channelNames[3] = {tr("red"), tr("green"), tr("blue")};
        QString channelError;
        for (std::size_t c = 0; c < 3 && channelError.isEmpty(); ++c)
            if (!(Rb[c] > 0.0 && Rb[c] < Rw[c] && Rw[c] < 1.0))
                channelError =
                    tr("In %1, the swatch over black must be darker than over white, and neither may be "
                       "pure black or pure white.")
                        .arg(channelNames[c]);
        if (!channelError.isEmpty() || !sim::KubelkaMunk::invertSwatch(Rw, Rb, K, S, &why)) {
            if (error.isEmpty())
                error = tr("This swatch cannot be a paint layer: %1")
                            .arg(channelError.isEmpty() ? QString::fromStdString(why) : channelError);
        } else {
            for (int c = 0; c < 3; ++c) {
                p.K[std::size_t(c)] = float(K[std::size_t(c)]);
                p.S[std::size_t(c)] = float(S[std::size_t(c)]);
            }
        }
    } else {
        for (int c = 0; c < 3; ++c) {
            p.K[std::size_t(c)] = float(m_K[std::size_t(c)]->value());
            p.S[std::size_t(c)] = float(m_S[std::size_t(c)]->value());
        }
        if (error.isEmpty() && p.K == std::array<float, 3>{0, 0, 0} && p.S == std::array<float, 3>{0, 0, 0})
            error = tr("K and S cannot all be zero: the pigment would be invisible.");
    }
    m_valid = error.isEmpty();
    m_error->setText(error);
    m_pigment = p;
    if (m_valid)
        m_preview->setPixmap(PigmentSwatch::icon(p, 24).pixmap(48, 24));
    else
        m_preview->clear();
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(m_valid);
}

} // namespace ug::ui

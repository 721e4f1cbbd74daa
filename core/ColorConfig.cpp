#include "ColorConfig.h"

#include <QCoreApplication>
#include <QFile>

#include <OpenColorIO/OpenColorIO.h>

#include <functional>
#include <map>
#include <mutex>
#include <sstream>

namespace OCIO = OCIO_NAMESPACE;

static void initOcioResources()
{
    Q_INIT_RESOURCE(ugcore_ocio);
}

namespace ug::core {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::ColorConfig", s);
}
QString qs(const char* s)
{
    return QString::fromUtf8(s ? s : "");
}
} // namespace

// The compositor's colour space, in the built-in config.
constexpr const char* kSourceSpace = "Linear Rec.709 (sRGB)";

class ColorConfig::Private
{
public:
    OCIO::ConstConfigRcPtr config;
    QString source;
    bool isBuiltin = false;
    mutable std::mutex mutex;
    mutable std::map<std::string, OCIO::ConstCPUProcessorRcPtr> cpu;

    OCIO::ConstCPUProcessorRcPtr processor(const std::string& key, const std::function<OCIO::ConstProcessorRcPtr()>& make) const
    {
        std::lock_guard lock(mutex);
        auto it = cpu.find(key);
        if (it != cpu.end())
            return it->second;
        auto p = make()->getOptimizedCPUProcessor(OCIO::BIT_DEPTH_F32, OCIO::BIT_DEPTH_F32, OCIO::OPTIMIZATION_DEFAULT);
        cpu.emplace(key, p);
        return p;
    }

    // Underglass' pixels to a colour space of this config. Another config than the built-in
    // one is reached through the aces_interchange role of both (sourceConversionError() says
    // whether it has one); throws OCIO::Exception.
    OCIO::ConstProcessorRcPtr sourceTo(const char* to) const
    {
        if (isBuiltin)
            return config->getProcessor(kSourceSpace, to);
        return OCIO::Config::GetProcessorFromConfigs(ColorConfig::builtin()->d->config, kSourceSpace, config,
                                                     to);
    }

    OCIO::ConstProcessorRcPtr sourceToDisplay(const char* display, const char* view) const
    {
        auto dv = OCIO::DisplayViewTransform::Create();
        dv->setDisplay(display);
        dv->setView(view);
        if (isBuiltin) {
            dv->setSrc(kSourceSpace);
            return config->getProcessor(dv);
        }
        const char* interchange = config->getColorSpace(OCIO::ROLE_INTERCHANGE_SCENE)->getName();
        auto group = sourceTo(interchange)->createGroupTransform();
        dv->setSrc(interchange);
        group->appendTransform(dv);
        return config->getProcessor(group);
    }
};

ColorConfig::ColorConfig(std::unique_ptr<Private> d_) : d(std::move(d_)) {}
ColorConfig::~ColorConfig() = default;

QByteArray ColorConfig::builtinText()
{
    initOcioResources();
    QFile f(QStringLiteral(":/underglass/ocio/config.ocio"));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

std::shared_ptr<const ColorConfig> ColorConfig::builtin()
{
    static std::shared_ptr<const ColorConfig> shared = [] {
        auto d = std::make_unique<Private>();
        std::istringstream in(builtinText().toStdString());
        d->config = OCIO::Config::CreateFromStream(in);
        d->source = QStringLiteral("built-in");
        d->isBuiltin = true;
        return std::shared_ptr<const ColorConfig>(new ColorConfig(std::move(d)));
    }();
    return shared;
}

std::shared_ptr<const ColorConfig> ColorConfig::fromFile(const QString& path, QString* error)
{
    try {
        auto d = std::make_unique<Private>();
        d->config = OCIO::Config::CreateFromFile(QFile::encodeName(path).constData());
        d->config->validate();
        d->source = path;
        return std::shared_ptr<const ColorConfig>(new ColorConfig(std::move(d)));
    } catch (const OCIO::Exception& e) {
        if (error)
            *error = tr("%1: not a usable OpenColorIO config: %2").arg(path, qs(e.what()));
        return nullptr;
    }
}

std::shared_ptr<const ColorConfig> ColorConfig::load(QString* error)
{
    const QByteArray env = qgetenv("OCIO");
    if (!env.isEmpty())
        return fromFile(QString::fromLocal8Bit(env), error);
    return builtin();
}

QString ColorConfig::source() const
{
    return d->source;
}

QString ColorConfig::sourceSpace()
{
    return QString::fromLatin1(kSourceSpace);
}

QString ColorConfig::sourceConversionError() const
{
    if (d->isBuiltin)
        return {};
    auto cs = d->config->getColorSpace(OCIO::ROLE_INTERCHANGE_SCENE);
    if (!cs)
        return tr("%1: the colour configuration has no role '%2': Underglass needs it to convert its pixels "
                  "('%3' of its built-in configuration) into this configuration")
            .arg(d->source, qs(OCIO::ROLE_INTERCHANGE_SCENE), sourceSpace());
    if (cs->isData() || cs->getReferenceSpaceType() != OCIO::REFERENCE_SPACE_SCENE)
        return tr("%1: the colour configuration's role '%2' is '%3', not a scene-referred colour space: "
                  "Underglass "
                  "needs one to convert its pixels ('%4' of its built-in configuration) into this "
                  "configuration")
            .arg(d->source, qs(OCIO::ROLE_INTERCHANGE_SCENE), qs(cs->getName()), sourceSpace());
    return {};
}

QString ColorConfig::workingSpace() const
{
    auto cs = d->config->getColorSpace(OCIO::ROLE_SCENE_LINEAR);
    return cs ? qs(cs->getName()) : qs(d->config->getColorSpaceNameByIndex(0));
}

QStringList ColorConfig::colorSpaces() const
{
    QStringList out;
    for (int i = 0; i < d->config->getNumColorSpaces(); ++i)
        out << qs(d->config->getColorSpaceNameByIndex(i));
    return out;
}

QString ColorConfig::canonicalName(const QString& name) const
{
    auto cs = d->config->getColorSpace(name.toUtf8().constData());
    return cs ? qs(cs->getName()) : QString();
}

bool ColorConfig::hasColorSpace(const QString& name) const
{
    return !canonicalName(name).isEmpty();
}

bool ColorConfig::isData(const QString& colorSpace) const
{
    auto cs = d->config->getColorSpace(colorSpace.toUtf8().constData());
    return cs && cs->isData();
}

QStringList ColorConfig::displays() const
{
    QStringList out;
    for (int i = 0; i < d->config->getNumDisplays(); ++i)
        out << qs(d->config->getDisplay(i));
    return out;
}

QStringList ColorConfig::views(const QString& display) const
{
    QStringList out;
    const QByteArray disp = display.toUtf8();
    for (int i = 0; i < d->config->getNumViews(disp.constData()); ++i)
        out << qs(d->config->getView(disp.constData(), i));
    return out;
}

QString ColorConfig::defaultDisplay() const
{
    return qs(d->config->getDefaultDisplay());
}

QString ColorConfig::defaultView(const QString& display) const
{
    return qs(d->config->getDefaultView(display.toUtf8().constData()));
}

bool ColorConfig::applyDisplay(float* rgba, int width, int height, const QString& display, const QString& view,
                               QString* error) const
{
    if (const QString why = sourceConversionError(); !why.isEmpty()) {
        if (error)
            *error = why;
        return false;
    }
    try {
        const std::string disp = display.toStdString(), v = view.toStdString();
        const std::string key = "display|" + disp + "|" + v;
        auto proc = d->processor(key, [&] { return d->sourceToDisplay(disp.c_str(), v.c_str()); });
        OCIO::PackedImageDesc img(rgba, width, height, 4);
        proc->apply(img);
        return true;
    } catch (const OCIO::Exception& e) {
        if (error)
            *error = tr("display '%1' view '%2': %3").arg(display, view, qs(e.what()));
        return false;
    }
}

bool ColorConfig::fromSource(float* pixels, int width, int height, int channels, const QString& to,
                             QString* error) const
{
    if (!hasColorSpace(to)) {
        if (error)
            *error = tr("unknown colour space '%1' (the config has: %2)")
                         .arg(to, colorSpaces().join(QStringLiteral(", ")));
        return false;
    }
    if (channels != 3 && channels != 4) {
        if (error)
            *error = tr("colour conversion needs 3 or 4 channels, not %1").arg(channels);
        return false;
    }
    if (const QString why = sourceConversionError(); !why.isEmpty()) {
        if (error)
            *error = why;
        return false;
    }
    try {
        const std::string t = to.toStdString();
        auto proc = d->processor("source|" + t, [&] { return d->sourceTo(t.c_str()); });
        if (proc->isNoOp())
            return true;
        OCIO::PackedImageDesc img(pixels, width, height, channels);
        proc->apply(img);
        return true;
    } catch (const OCIO::Exception& e) {
        if (error)
            *error = tr("'%1' to '%2': %3").arg(sourceSpace(), to, qs(e.what()));
        return false;
    }
}

bool ColorConfig::fromSourceIsIdentity(const QString& to) const
{
    if (!hasColorSpace(to) || !sourceConversionError().isEmpty())
        return false;
    try {
        const std::string t = to.toStdString();
        return d->processor("source|" + t, [&] { return d->sourceTo(t.c_str()); })->isNoOp();
    } catch (const OCIO::Exception&) {
        return false;
    }
}

bool ColorConfig::convert(float* pixels, int width, int height, int channels, const QString& from, const QString& to,
                          QString* error) const
{
    for (const QString& n : {from, to})
        if (!hasColorSpace(n)) {
            if (error)
                *error = tr("unknown colour space '%1' (the config has: %2)").arg(n, colorSpaces().join(QStringLiteral(", ")));
            return false;
        }
    if (channels != 3 && channels != 4) {
        if (error)
            *error = tr("colour conversion needs 3 or 4 channels, not %1").arg(channels);
        return false;
    }
    try {
        const std::string f = from.toStdString(), t = to.toStdString();
        auto proc = d->processor("cs|" + f + "|" + t, [&] { return d->config->getProcessor(f.c_str(), t.c_str()); });
        OCIO::PackedImageDesc img(pixels, width, height, channels);
        proc->apply(img);
        return true;
    } catch (const OCIO::Exception& e) {
        if (error)
            *error = tr("'%1' to '%2': %3").arg(from, to, qs(e.what()));
        return false;
    }
}

bool ColorConfig::displayShader(const QString& display, const QString& view, GpuShader& out, QString* error) const
{
    if (const QString why = sourceConversionError(); !why.isEmpty()) {
        if (error)
            *error = why;
        return false;
    }
    try {
        const std::string disp = display.toStdString(), v = view.toStdString();
        auto gpu = d->sourceToDisplay(disp.c_str(), v.c_str())->getDefaultGPUProcessor();
        auto desc = OCIO::GpuShaderDesc::CreateShaderDesc();
        desc->setLanguage(OCIO::GPU_LANGUAGE_GLSL_4_0);
        desc->setFunctionName("ugOcioDisplay");
        desc->setResourcePrefix("ugOcio");
        gpu->extractGpuShaderInfo(desc);
        out.source = qs(desc->getShaderText());
        out.functionName = QStringLiteral("ugOcioDisplay");
        out.textureCount = int(desc->getNumTextures());
        out.texture3DCount = int(desc->getNum3DTextures());
        out.uniformCount = int(desc->getNumUniforms());
        return true;
    } catch (const OCIO::Exception& e) {
        if (error)
            *error = tr("display '%1' view '%2': %3").arg(display, view, qs(e.what()));
        return false;
    }
}

} // namespace ug::core

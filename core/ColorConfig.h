#pragma once
// The colour configuration: OpenColorIO behind a small Qt-friendly face.
//
// load() honours $OCIO and otherwise uses the config Underglass ships (built only from OCIO
// 2.1's built-in transforms, compiled into the library, so it needs no files). The object
// is immutable and shared (shared_ptr<const ColorConfig>); processors are cached inside.
#include <QString>
#include <QStringList>

#include <memory>

namespace ug::core {

class ColorConfig
{
public:
    ~ColorConfig();
    ColorConfig(const ColorConfig&) = delete;
    ColorConfig& operator=(const ColorConfig&) = delete;

    // $OCIO when set (an error names the file and OCIO's message), else the built-in config.
    static std::shared_ptr<const ColorConfig> load(QString* error = nullptr);
    static std::shared_ptr<const ColorConfig> fromFile(const QString& path, QString* error = nullptr);
    static std::shared_ptr<const ColorConfig> builtin();
    // The text of the built-in config (resources/ocio/config.ocio).
    static QByteArray builtinText();

    QString source() const;        // file path, or "built-in"
    // The colour space of every pixel Underglass composites: "Linear Rec.709 (sRGB)" of the
    // built-in config, whatever config is loaded. Another config gets them through its
    // aces_interchange role (OCIO's conversion between two configs).
    static QString sourceSpace();
    // Empty when this config can take those pixels, else names the config and what it lacks.
    QString sourceConversionError() const;
    QString workingSpace() const; // the scene_linear role's colour space (EXR's default output)
    QStringList colorSpaces() const;
    bool hasColorSpace(const QString& name) const;
    // Canonical name for a name or alias; empty when unknown.
    QString canonicalName(const QString& name) const;
    bool isData(const QString& colorSpace) const;
    QStringList displays() const;
    QStringList views(const QString& display) const;
    QString defaultDisplay() const;
    QString defaultView(const QString& display) const;

    // sourceSpace() -> display/view of this config, in place on RGBA float pixels (alpha untouched).
    bool applyDisplay(float* rgba, int width, int height, const QString& display, const QString& view,
                      QString* error = nullptr) const;
    // sourceSpace() -> `to` of this config, in place on interleaved float pixels of 3 or 4
    // channels (alpha untouched: straight colour is what a non-linear conversion needs).
    bool fromSource(float* pixels, int width, int height, int channels, const QString& to,
                    QString* error = nullptr) const;
    // Whether fromSource(to) leaves every value as it is.
    bool fromSourceIsIdentity(const QString& to) const;
    // Colour space conversion within this config, in place on interleaved float pixels of 3 or 4 channels.
    bool convert(float* pixels, int width, int height, int channels, const QString& from, const QString& to,
                 QString* error = nullptr) const;
    // GLSL (4.x core) for sourceSpace() -> display/view, for GPU views: the shader text, its
    // function name and whether it needs LUT textures (the built-in config never does).
    struct GpuShader
    {
        QString source;
        QString functionName;
        int textureCount = 0;
        int texture3DCount = 0;
        int uniformCount = 0;
    };
    bool displayShader(const QString& display, const QString& view, GpuShader& out, QString* error = nullptr) const;

    class Private;

private:
    explicit ColorConfig(std::unique_ptr<Private> d);
    std::unique_ptr<Private> d;
};

} // namespace ug::core

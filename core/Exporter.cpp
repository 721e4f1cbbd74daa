#include "Exporter.h"

#include "FrameSimulation.h"
#include "Project.h"

#include <sim/HugePages.h>
#include <sim/ThreadPool.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

namespace ug::core {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::Exporter", s);
}

// CIE xy of R, G, B and white, for the EXR chromaticities attribute.
bool chromaticitiesFor(const QString& space, std::array<float, 8>& out)
{
    static const std::map<QString, std::array<float, 8>> known = {
        {QStringLiteral("Linear Rec.709 (sRGB)"), {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f}},
        {QStringLiteral("sRGB Encoded Rec.709"), {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f}},
        {QStringLiteral("Gamma 2.4 Rec.709"), {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f}},
        {QStringLiteral("ACEScg"), {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f}},
        {QStringLiteral("ACES2065-1"), {0.7347f, 0.2653f, 0.0f, 1.0f, 0.0001f, -0.077f, 0.32168f, 0.33767f}},
    };
    auto it = known.find(space);
    if (it == known.end())
        return false;
    out = it->second;
    return true;
}

// DPX's transfer and colorimetric codes (as OIIO names them, dpx:Transfer and dpx:Colorimetric)
// for the colour space written, found from the conversion itself so that any config's spaces
// get them: a conversion from linear Rec.709 that is linear is "Linear"; one that keeps pure
// red, green and blue apart and grey grey keeps Rec.709's primaries ("ITU-R 709-4"); the
// BT.709 curve is "ITU-R 709-4" too. Anything else (the sRGB curve, a power of 2.4, a log
// curve, other primaries) has no code of its own in DPX: "User defined", which the file's
// description then names.
// `convert` converts `n` RGB pixels from linear Rec.709 in place, as the export does.
std::pair<std::string, std::string> dpxCharacteristics(const std::function<bool(float* rgb, int n)>& convert)
{
    // Rows: black, red, green, blue, white, grey 0.18 and 0.36, a colour and twice it, and
    // points on the grey ramp for the curve.
    static const float in[][3] = {{0, 0, 0},
                                  {1, 0, 0},
                                  {0, 1, 0},
                                  {0, 0, 1},
                                  {1, 1, 1},
                                  {0.18f, 0.18f, 0.18f},
                                  {0.36f, 0.36f, 0.36f},
                                  {0.2f, 0.05f, 0.1f},
                                  {0.4f, 0.1f, 0.2f},
                                  {0.01f, 0.01f, 0.01f},
                                  {0.1f, 0.1f, 0.1f},
                                  {0.5f, 0.5f, 0.5f},
                                  {0.9f, 0.9f, 0.9f}};
    constexpr int kRows = int(std::size(in));
    std::vector<float> px(kRows * 3);
    for (int i = 0; i < kRows; ++i)
        for (int c = 0; c < 3; ++c)
            px[std::size_t(i * 3 + c)] = in[i][c];
    const std::string userDefined = "User defined";
    if (!convert(px.data(), kRows))
        return {userDefined, userDefined};
    auto v = [&](int row, int c) { return double(px[std::size_t(row * 3 + c)]); };
    auto near = [](double a, double b) { return std::abs(a - b) <= 1e-4 * std::max(1.0, std::abs(b)); };
    bool linear = true;
    for (int c = 0; c < 3; ++c)
        linear = linear && near(v(0, c), 0.0) && near(v(6, c), 2.0 * v(5, c)) &&
                 near(v(8, c), 2.0 * v(7, c)) && near(v(4, c), v(1, c) + v(2, c) + v(3, c));
    bool rec709Primaries = true;
    for (int primary = 0; primary < 3; ++primary)
        for (int c = 0; c < 3; ++c)
            if (c != primary)
                rec709Primaries = rec709Primaries && near(v(1 + primary, c), v(0, c));
    for (int row : {4, 5, 10, 11})
        rec709Primaries = rec709Primaries && near(v(row, 0), v(row, 1)) && near(v(row, 0), v(row, 2));
    bool bt709Curve = true;
    for (int row : {9, 10, 11, 12}) {
        const double x = in[row][0];
        const double oetf = x < 0.018 ? 4.5 * x : 1.099 * std::pow(x, 0.45) - 0.099;
        bt709Curve = bt709Curve && std::abs(v(row, 0) - oetf) <= 1e-3;
    }
    const std::string colorimetric = rec709Primaries ? "ITU-R 709-4" : userDefined;
    if (linear)
        return {"Linear", colorimetric};
    return {rec709Primaries && bt709Curve ? "ITU-R 709-4" : userDefined, colorimetric};
}

QString oiioFormat(ExportOptions::Format f)
{
    switch (f) {
    case ExportOptions::Format::Exr: return QStringLiteral("openexr");
    case ExportOptions::Format::Tiff: return QStringLiteral("tiff");
    case ExportOptions::Format::Png: return QStringLiteral("png");
    case ExportOptions::Format::Dpx: return QStringLiteral("dpx");
    }
    return {};
}

int defaultBits(ExportOptions::Format f)
{
    switch (f) {
    case ExportOptions::Format::Exr: return 16;
    case ExportOptions::Format::Tiff: return 16;
    case ExportOptions::Format::Png: return 8;
    case ExportOptions::Format::Dpx: return 10;
    }
    return 8;
}

// One drawing made ready to write: interleaved float pixels, colour then AOVs, and the same
// pixels already in the file's type (empty when the file is float). Converting them here, on
// the worker, into a buffer that is reused from frame to frame spares the writer OIIO's own
// conversion, which allocates (and the system zeroes) a frame-sized scratch buffer per file.
// It is OIIO's conversion all the same, so the bytes written do not change.
struct PreparedFrame
{
    int width = 0;
    int height = 0;
    std::vector<float> pixels;
    OIIO::TypeDesc nativeType = OIIO::TypeDesc::FLOAT;
    std::vector<unsigned char> native;
};

// What the worker hands the writer: a frame for a timeline number (shared while a drawing
// is held), or why it could not be made.
struct FrameItem
{
    int number = 0;
    std::shared_ptr<const PreparedFrame> frame;
    QString error;
    std::exception_ptr exception;
};

// Frame buffers handed back once written, for the next composite: a sequence then allocates
// (and the system zeroes) its few frames once, not every frame anew.
class FramePool
{
public:
    std::shared_ptr<PreparedFrame> make()
    {
        std::unique_ptr<PreparedFrame> f;
        {
            std::lock_guard lock(m_mutex);
            if (!m_free.empty()) {
                f = std::move(m_free.back());
                m_free.pop_back();
            }
        }
        if (!f)
            f = std::make_unique<PreparedFrame>();
        return {f.release(), [this](PreparedFrame* p) {
                    std::lock_guard lock(m_mutex);
                    m_free.emplace_back(p);
                }};
    }

private:
    std::mutex m_mutex;
    std::vector<std::unique_ptr<PreparedFrame>> m_free;
};

// A bounded first-in first-out queue between one producer and one consumer; close() wakes
// both and ends the stream once drained.
class FrameQueue
{
public:
    explicit FrameQueue(std::size_t capacity) : m_capacity(capacity) {}
    // Blocks while the queue holds an item, until the consumer takes it or the queue closes.
    void waitEmpty()
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_closed || m_items.empty(); });
    }
    // Blocks while full; drops the item once closed.
    void push(FrameItem item)
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_closed || m_items.size() < m_capacity; });
        if (m_closed)
            return;
        m_items.push_back(std::move(item));
        m_changed.notify_all();
    }
    // Blocks while empty and open; false once closed and drained.
    bool pop(FrameItem& item)
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_closed || !m_items.empty(); });
        if (m_items.empty())
            return false;
        item = std::move(m_items.front());
        m_items.pop_front();
        m_changed.notify_all();
        return true;
    }
    void close()
    {
        std::lock_guard lock(m_mutex);
        m_closed = true;
        m_changed.notify_all();
    }

private:
    std::size_t m_capacity;
    std::deque<FrameItem> m_items;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    bool m_closed = false;
};

// Runs fn(first row, row count) over stripes of `height` rows on the pool and returns the
// error of the first stripe that failed (stripes are independent: each writes its own rows).
QString inStripes(sim::ThreadPool& workers, int height, const std::function<QString(int, int)>& fn)
{
    constexpr int kRows = 64;
    const int stripes = (height + kRows - 1) / kRows;
    std::vector<QString> errors(static_cast<std::size_t>(stripes));
    workers.parallelFor(stripes, [&](int i) {
        const int y0 = i * kRows;
        errors[std::size_t(i)] = fn(y0, std::min(kRows, height - y0));
    });
    for (const QString& e : errors)
        if (!e.isEmpty())
            return e;
    return {};
}

// Premultiplied RGBA to straight colour and back, in place; a pixel without coverage keeps
// its colour (there is nothing to divide).
void unpremultiply(float* rgba, std::size_t pixels)
{
    for (std::size_t i = 0; i < pixels; ++i) {
        float* p = rgba + i * 4;
        if (p[3] > 0.0f)
            for (int c = 0; c < 3; ++c)
                p[c] /= p[3];
    }
}

void premultiply(float* rgba, std::size_t pixels)
{
    for (std::size_t i = 0; i < pixels; ++i) {
        float* p = rgba + i * 4;
        if (p[3] > 0.0f)
            for (int c = 0; c < 3; ++c)
                p[c] *= p[3];
    }
}

// False with `error` made from `message` (frame, value, channel, x, y) at the first value of
// the interleaved pixels that is NaN or infinite: such a value would go into the file
// silently (and spread through every later composite or filter downstream).
bool finiteOrError(const float* pixels, int width, std::size_t cells, int channels,
                   const std::vector<std::string>& names, int number, const char* message, QString& error)
{
    const std::size_t n = cells * std::size_t(channels);
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(pixels[i])) {
            const std::size_t cell = i / std::size_t(channels);
            const int c = int(i % std::size_t(channels));
            error = tr(message)
                        .arg(number)
                        .arg(double(pixels[i]))
                        .arg(c < int(names.size()) ? QString::fromStdString(names[std::size_t(c)])
                                                   : QString::number(c))
                        .arg(cell % std::size_t(width))
                        .arg(cell / std::size_t(width));
            return false;
        }
    return true;
}

// Resamples interleaved float pixels to `scale` times their size, in place. The export calls it
// on the scene-linear, premultiplied composite, before any colour conversion: a filter averages
// light, and an average of display-encoded values is not the light of the pixels it stands for
// (a black/white edge would come out darker than it is). Alpha is coverage: a filter's overshoot
// at a hard edge does not make it less than none or more than full.
bool resample(std::vector<float>& pixels, int& width, int& height, int channels, int alphaChannel,
              double scale, int number, QString& error)
{
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
    spec.alpha_channel = alphaChannel;
    const OIIO::ImageBuf source(spec, pixels.data());
    const int w = std::max(1, int(std::lround(width * scale)));
    const int h = std::max(1, int(std::lround(height * scale)));
    const OIIO::ImageBuf resized =
        OIIO::ImageBufAlgo::resize(source, "", 0.0f, OIIO::ROI(0, w, 0, h, 0, 1, 0, channels));
    if (resized.has_error()) {
        error =
            tr("cannot resample frame %1: %2").arg(number).arg(QString::fromStdString(resized.geterror()));
        return false;
    }
    width = resized.spec().width;
    height = resized.spec().height;
    const std::size_t cells = std::size_t(width) * std::size_t(height);
    pixels.assign(cells * std::size_t(channels), 0.0f);
    resized.get_pixels(resized.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
    if (alphaChannel >= 0)
        for (std::size_t i = 0; i < cells; ++i) {
            float& a = pixels[i * std::size_t(channels) + std::size_t(alphaChannel)];
            a = std::clamp(a, 0.0f, 1.0f);
        }
    return true;
}

// Composites one drawing of the shot, resamples it (in scene-linear light), converts it to the
// output colour space and adds the AOVs: everything but the file. False with `error` set when
// it cannot.
bool prepareFrame(const Project& project, const Shot& shot, int number, int drawing, const ExportOptions& options,
                  const ColorConfig& config, const QString& outSpace, bool useDisplay, const sim::Paper& paper,
                  sim::ThreadPool& workers,
                  const sim::Compositor& compositor, sim::CompositeCache& cache, const std::map<int, int>& pigmentIndex,
                  const std::vector<std::string>& names, OIIO::TypeDesc fileType, sim::Image& image, PreparedFrame& out,
                  QString& error)
{
    const Frame& frame = shot.frames[std::size_t(drawing)];
    std::vector<sim::CompositeLayer> stack(shot.layers.size());
    for (std::size_t l = 0; l < shot.layers.size(); ++l) {
        stack[l].state = &frame.canvases[l];
        stack[l].pigments = FrameSimulation::slotPigments(project.settings(), shot.layers[l]);
        stack[l].medium = shot.layers[l].medium;
        stack[l].opacity = shot.layers[l].opacity;
        stack[l].visible = shot.layers[l].visible;
    }
    sim::CompositeSettings cs;
    cs.withAlpha = options.alpha;
    const int nch = int(names.size());
    const int nAov = nch - (options.alpha ? 4 : 3);
    if (nAov == 0)
        image.pixels.swap(out.pixels); // composite straight into the frame's own buffer
    compositor.composite(stack, paper, cs, image, cache);
    const int ch = image.channels;
    const std::size_t cells = std::size_t(image.width) * std::size_t(image.height);
    if (!finiteOrError(
            image.pixels.data(), image.width, cells, ch, names, number,
            QT_TRANSLATE_NOOP("ug::core::Exporter",
                              "frame %1: the composite has a value that is not a finite number (%2) in "
                              "channel %3 at pixel (%4, %5)"),
            error))
        return false;
    // Every format, colour space and AOV is resampled before the conversion, the same way.
    const int compositeWidth = image.width, compositeHeight = image.height;
    if (options.scale != 1.0 && !resample(image.pixels, image.width, image.height, ch, ch == 4 ? 3 : -1,
                                          options.scale, number, error))
        return false;
    const std::size_t outCells = std::size_t(image.width) * std::size_t(image.height);
    // Colour conversion in stripes of rows on the pool: OCIO's CPU processors are safe to
    // share between threads and work pixel by pixel, so the stripes change no value.
    const int width = image.width;
    const std::size_t row = std::size_t(width);
    const bool convertColour = useDisplay || !config.fromSourceIsIdentity(outSpace);
    // A non-linear conversion is of colour, not of colour times coverage: alpha comes off
    // before it and goes back on after, in the output's encoding (as EXR and TIFF store it;
    // PNG's straight alpha comes off again at the end).
    const bool associated = ch == 4 && convertColour;
    if (convertColour) {
        error = inStripes(workers, image.height, [&](int y0, int rows) {
            QString e;
            float* px = image.pixels.data() + std::size_t(y0) * row * std::size_t(ch);
            const std::size_t n = row * std::size_t(rows);
            if (associated)
                unpremultiply(px, n);
            if (!useDisplay) {
                config.fromSource(px, width, rows, ch, outSpace, &e);
            } else if (ch == 4) {
                config.applyDisplay(px, width, rows, options.display, options.view, &e);
            } else {
                std::vector<float> rgba(n * 4, 1.0f);
                for (std::size_t i = 0; i < n; ++i)
                    for (int c = 0; c < 3; ++c)
                        rgba[i * 4 + std::size_t(c)] = px[i * 3 + std::size_t(c)];
                if (config.applyDisplay(rgba.data(), width, rows, options.display, options.view, &e))
                    for (std::size_t i = 0; i < n; ++i)
                        for (int c = 0; c < 3; ++c)
                            px[i * 3 + std::size_t(c)] = rgba[i * 4 + std::size_t(c)];
            }
            if (associated)
                premultiply(px, n);
            return e;
        });
    }
    if (!error.isEmpty())
        return false;

    if (nAov == 0) {
        out.pixels.swap(image.pixels);
    } else {
        // Data channels, never colour managed: sums over the visible layers.
        std::vector<float> aovPixels(cells * std::size_t(nAov), 0.0f);
        std::vector<float> plane(cells);
        const std::size_t n = std::size_t(nAov);
        auto accumulate = [&](const sim::CanvasState& s, int channel, std::size_t aov, bool max) {
            s.grid().readChannel(channel, plane.data());
            for (std::size_t i = 0; i < cells; ++i) {
                float& dst = aovPixels[i * n + aov];
                dst = max ? std::max(dst, plane[i]) : dst + plane[i];
            }
        };
        for (std::size_t l = 0; l < shot.layers.size(); ++l) {
            if (!shot.layers[l].visible)
                continue;
            const sim::CanvasState& s = frame.canvases[l];
            accumulate(s, int(sim::Channel::Water), 0, false);
            accumulate(s, int(sim::Channel::PaintVolume), 1, false);
            accumulate(s, int(sim::Channel::Wetness), 2, true);
            const auto& slots = shot.layers[l].pigmentSlots;
            for (std::size_t k = 0; k < slots.size(); ++k)
                if (slots[k] >= 0) {
                    const std::size_t aov = std::size_t(pigmentIndex.at(slots[k]));
                    accumulate(s, sim::CanvasState::suspendedChannel(int(k)), aov, false);
                    accumulate(s, sim::CanvasState::depositedChannel(int(k)), aov, false);
                }
        }
        if (options.scale != 1.0) {
            int w = compositeWidth, h = compositeHeight;
            if (!resample(aovPixels, w, h, nAov, -1, options.scale, number, error))
                return false;
        }
        sim::resizeLarge(out.pixels, outCells * std::size_t(nch));
        for (std::size_t i = 0; i < outCells; ++i) {
            for (int c = 0; c < ch; ++c)
                out.pixels[i * std::size_t(nch) + std::size_t(c)] = image.pixels[i * std::size_t(ch) + std::size_t(c)];
            for (int a = 0; a < nAov; ++a)
                out.pixels[i * std::size_t(nch) + std::size_t(ch + a)] = aovPixels[i * n + std::size_t(a)];
        }
    }
    out.width = image.width;
    out.height = image.height;

    if (ch == 4 && options.format == ExportOptions::Format::Png)
        unpremultiply(out.pixels.data(), std::size_t(out.width) * std::size_t(out.height)); // PNG: straight
    if (!finiteOrError(
            out.pixels.data(), out.width, std::size_t(out.width) * std::size_t(out.height), nch, names,
            number,
            QT_TRANSLATE_NOOP("ug::core::Exporter",
                              "frame %1: the frame to write has a value that is not a finite number (%2) "
                              "in channel %3 at pixel (%4, %5)"),
            error))
        return false;

    out.nativeType = fileType;
    if (fileType == OIIO::TypeDesc::FLOAT) {
        out.native.clear();
    } else {
        // Row by row, so that a count never overflows OIIO's int.
        const std::size_t values = std::size_t(out.width) * std::size_t(nch);
        sim::resizeLarge(out.native, values * std::size_t(out.height) * fileType.size());
        const QString failed = inStripes(workers, out.height, [&](int y0, int rows) {
            for (int y = y0; y < y0 + rows; ++y)
                if (!OIIO::convert_pixel_values(OIIO::TypeDesc::FLOAT, out.pixels.data() + std::size_t(y) * values,
                                                fileType, out.native.data() + std::size_t(y) * values * fileType.size(),
                                                int(values)))
                    return QStringLiteral("no conversion");
            return QString();
        });
        if (!failed.isEmpty())
            out.native.clear(); // the writer converts the float pixels itself
    }
    return true;
}

// Writes `bytes` to a new `file`, every write and the close checked; `why` is the system's
// reason when one fails (a full disk, a quota, a lost network share).
bool writeWholeFile(const QString& file, const std::vector<unsigned char>& bytes, QString& why)
{
    const int fd =
        ::open(QFile::encodeName(file).constData(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) {
        why = QString::fromLocal8Bit(std::strerror(errno));
        return false;
    }
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            why = QString::fromLocal8Bit(std::strerror(n < 0 ? errno : ENOSPC));
            ::close(fd);
            return false;
        }
        done += std::size_t(n);
    }
    if (::close(fd) != 0) {
        why = QString::fromLocal8Bit(std::strerror(errno));
        return false;
    }
    return true;
}
} // namespace

bool ExportOptions::formatFromName(const QString& name, Format& out)
{
    const QString n = name.toLower();
    if (n == QLatin1String("exr"))
        out = Format::Exr;
    else if (n == QLatin1String("tiff") || n == QLatin1String("tif"))
        out = Format::Tiff;
    else if (n == QLatin1String("png"))
        out = Format::Png;
    else if (n == QLatin1String("dpx"))
        out = Format::Dpx;
    else
        return false;
    return true;
}

QString ExportOptions::extension(Format f)
{
    switch (f) {
    case Format::Exr: return QStringLiteral("exr");
    case Format::Tiff: return QStringLiteral("tif");
    case Format::Png: return QStringLiteral("png");
    case Format::Dpx: return QStringLiteral("dpx");
    }
    return {};
}

QString ExportOptions::effectiveColorSpace(const ColorConfig& config) const
{
    if (!colorSpace.isEmpty())
        return config.canonicalName(colorSpace);
    if (format == Format::Exr)
        return config.workingSpace();
    return config.canonicalName(
        QStringLiteral("sRGB Encoded Rec.709")); // validate() refuses a config without it
}

namespace {
// The frame number fields of a file name: # runs and printf's %d, %04d; and, as in printf, %%
// for a percent sign (which is no field: "f_%%04d" is the name "f_%04d").
QRegularExpressionMatchIterator frameFields(const QString& fileName)
{
    static const QRegularExpression field(QStringLiteral("%%|#+|%0?(\\d*)d"));
    return field.globalMatch(fileName);
}
bool isPercentSign(const QRegularExpressionMatch& m)
{
    return m.captured(0) == QLatin1String("%%");
}

QString withShot(QString text, const QString& shot)
{
    return text.replace(QLatin1String("{shot}"), QString(shot).replace(QLatin1Char('/'), QLatin1Char('_')));
}
} // namespace

std::vector<std::pair<qsizetype, qsizetype>> ExportOptions::frameFieldSpans(const QString& fileName)
{
    std::vector<std::pair<qsizetype, qsizetype>> spans;
    for (QRegularExpressionMatchIterator it = frameFields(fileName); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        if (!isPercentSign(m))
            spans.emplace_back(m.capturedStart(), m.capturedEnd());
    }
    return spans;
}

QString ExportOptions::fileName(int frame) const
{
    // The field is found and replaced in the file name as the pattern has it, before {shot}
    // is: a folder, or a shot's name, with a # or %d in it stays as it is.
    const qsizetype slash = pattern.lastIndexOf(QLatin1Char('/'));
    const QString folder = pattern.left(slash + 1);
    const QString name = pattern.mid(slash + 1);
    QString out;
    qsizetype from = 0;
    bool numbered = false;
    for (QRegularExpressionMatchIterator fields = frameFields(name); fields.hasNext();) {
        const QRegularExpressionMatch m = fields.next();
        out += name.mid(from, m.capturedStart() - from);
        from = m.capturedEnd();
        if (isPercentSign(m)) {
            out += QLatin1Char('%');
        } else if (!numbered) {
            const int width =
                m.captured(0).startsWith(QLatin1Char('#')) ? int(m.capturedLength()) : m.captured(1).toInt();
            out += QString::number(frame).rightJustified(width, QLatin1Char('0'));
            numbered = true;
        } else {
            out += m.captured(0); // validate() refuses a second field
        }
    }
    out += name.mid(from);
    return withShot(folder, shot) + withShot(out, shot);
}

QString ExportOptions::firstExistingFile(int first, int last) const
{
    for (int n = first; n <= last; ++n)
        if (const QString f = fileName(n); QFileInfo::exists(f))
            return f;
    return {};
}

QString ExportOptions::validate(const ColorConfig& config) const
{
    if (pattern.isEmpty())
        return tr("--out: an output pattern is required, e.g. frames/shot_####.exr");
    {
        int fields = 0;
        fields = int(frameFieldSpans(QFileInfo(pattern).fileName()).size());
        if (fields == 0)
            return tr("--out '%1' has no frame number field (# or %04d)").arg(pattern);
        if (fields > 1)
            return tr("--out '%1' has %2 frame number fields (# runs or %04d) in its file name: it may have "
                      "only one")
                .arg(pattern)
                .arg(fields);
    }
    if (!display.isEmpty() || !view.isEmpty()) {
        if (!config.displays().contains(display))
            return tr("unknown display '%1' (the config has: %2)").arg(display, config.displays().join(QStringLiteral(", ")));
        if (!config.views(display).contains(view))
            return tr("unknown view '%1' for display '%2' (it has: %3)")
                .arg(view, display, config.views(display).join(QStringLiteral(", ")));
    } else if (!colorSpace.isEmpty() && !config.hasColorSpace(colorSpace)) {
        return tr("unknown colour space '%1' (the config has: %2)").arg(colorSpace, config.colorSpaces().join(QStringLiteral(", ")));
    } else if (colorSpace.isEmpty() && format != Format::Exr &&
               !config.hasColorSpace(QStringLiteral("sRGB Encoded Rec.709"))) {
        // The default of the display-referred formats; not silently the config's working space.
        return tr("the colour configuration has no colour space 'sRGB Encoded Rec.709', the default for %1 "
                  "files: "
                  "name one with --colorspace (the config has: %2)")
            .arg(extension(format).toUpper(), config.colorSpaces().join(QStringLiteral(", ")));
    }
    if (!(scale > 0.0 && scale <= 8.0) || !std::isfinite(scale))
        return tr("--scale %1 is outside 0..8").arg(scale);
    const int b = bits == 0 ? defaultBits(format) : bits;
    switch (format) {
    case Format::Exr:
        if (b != 16 && b != 32)
            return tr("EXR is written as half (16) or float (32), not %1 bits").arg(b);
        {
            static const QStringList comps{QStringLiteral("none"), QStringLiteral("rle"), QStringLiteral("zips"),
                                           QStringLiteral("zip"), QStringLiteral("piz"), QStringLiteral("pxr24"),
                                           QStringLiteral("b44"), QStringLiteral("b44a"), QStringLiteral("dwaa"),
                                           QStringLiteral("dwab")};
            if (!comps.contains(exrCompression))
                return tr("unknown EXR compression '%1' (%2)").arg(exrCompression, comps.join(QStringLiteral(", ")));
        }
        break;
    case Format::Png:
        if (b != 8 && b != 16)
            return tr("PNG is written with 8 or 16 bits, not %1").arg(b);
        break;
    case Format::Tiff:
        if (b != 8 && b != 16 && b != 32)
            return tr("TIFF is written with 8, 16 or 32 bits, not %1").arg(b);
        break;
    case Format::Dpx:
        if (b != 10 && b != 16)
            return tr("DPX is written with 10 or 16 bits, not %1").arg(b);
        if (alpha)
            return tr("DPX export does not carry alpha; use EXR, TIFF or PNG");
        break;
    }
    if (aovs && format != Format::Exr)
        return tr("AOVs need EXR (they are extra channels of the same file)");
    if (first > 0 && last > 0 && first > last)
        return tr("frame range %1-%2 is empty").arg(first).arg(last);
    return config.sourceConversionError();
}

QString ExportOptions::checkOutputFolder() const
{
    const QString dir = QFileInfo(fileName(1)).absolutePath();
    QFileInfo d(dir);
    // A missing folder is made, as a render would; one that cannot be made is an error.
    if (!d.exists() && !QDir().mkpath(dir))
        return tr("the output folder %1 cannot be created").arg(dir);
    d.refresh();
    if (!d.isDir() || !d.isWritable())
        return tr("the output folder %1 is not a writable folder").arg(dir);
    return {};
}

std::pair<int, int> Exporter::frameRange(const Shot& shot)
{
    int n = 0;
    for (const Frame& f : shot.frames)
        n += f.hold;
    return {1, n};
}

Exporter::Result Exporter::exportShot(const Project& project, Id shotId, const ExportOptions& options,
                                      const std::shared_ptr<const ColorConfig>& config, const Progress& progress)
{
    Result r;
    const Shot* shot = project.shot(shotId);
    if (!shot) {
        r.error = tr("no shot with id %1").arg(shotId);
        return r;
    }
    for (const QString& e : {options.validate(*config), options.checkOutputFolder()})
        if (!e.isEmpty()) {
            r.error = e;
            return r;
        }
    const auto [shotFirst, shotLast] = frameRange(*shot);
    const int first = options.first > 0 ? options.first : shotFirst;
    const int last = options.last > 0 ? options.last : shotLast;
    if (first < shotFirst || last > shotLast) {
        r.error = tr("frame range %1-%2 is outside the shot's frames %3-%4").arg(first).arg(last).arg(shotFirst).arg(shotLast);
        return r;
    }
    const QString outSpace = options.effectiveColorSpace(*config);
    const bool useDisplay = !options.display.isEmpty();
    const int bits = options.bits == 0 ? defaultBits(options.format) : options.bits;
    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    if (options.format == ExportOptions::Format::Exr)
        type = bits == 32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF;
    else if (bits == 32)
        type = OIIO::TypeDesc::FLOAT;
    else if (bits > 8)
        type = OIIO::TypeDesc::UINT16;

    // The frame each timeline number shows.
    std::vector<int> drawingOf;
    for (int i = 0; i < int(shot->frames.size()); ++i)
        for (int h = 0; h < shot->frames[std::size_t(i)].hold; ++h)
            drawingOf.push_back(i);

    // The channels: colour, then the AOVs (data channels, never colour managed).
    const int colourCh = options.alpha ? 4 : 3;
    QStringList aovNames;
    std::map<int, int> pigmentIndex;
    if (options.aovs) {
        aovNames = {QStringLiteral("water"), QStringLiteral("height"), QStringLiteral("wetness")};
        const auto& palette = project.settings().palette;
        for (const Layer& layer : shot->layers)
            for (int p : layer.pigmentSlots)
                if (p >= 0 && !pigmentIndex.count(p)) {
                    pigmentIndex[p] = int(aovNames.size());
                    // A slot may still hold the index of a pigment since taken off the palette
                    // (the composite paints it with the first): named by its index.
                    const QString pigment = p < int(palette.size())
                                                ? QString::fromStdString(palette[std::size_t(p)].name)
                                                : QStringLiteral("pigment_%1").arg(p);
                    const QString base = QStringLiteral("density.") +
                                         QString(pigment).replace(QLatin1Char(' '), QLatin1Char('_'));
                    // Names that are the same once spaces are replaced (or from the start) get
                    // their palette index: the same channel names on every export, and none
                    // left for the writer to rename as it likes.
                    QString name = base;
                    if (aovNames.contains(name))
                        name = base + QStringLiteral("_%1").arg(p);
                    for (int k = 2; aovNames.contains(name); ++k)
                        name = base + QStringLiteral("_%1_%2").arg(p).arg(k);
                    aovNames << name;
                }
    }
    const int nAov = int(aovNames.size());
    const int nch = colourCh + nAov;
    std::vector<std::string> names = {"R", "G", "B"};
    if (colourCh == 4)
        names.push_back("A");
    for (const QString& a : aovNames)
        names.push_back(a.toStdString());

    // Frames are made (composite, colour conversion, AOVs, resampling) on a worker thread
    // while the caller writes the previous one: the two overlap, the files and their order
    // do not change. The caller alone touches files and reports progress.
    FramePool pool; // outlives every frame below
    FrameQueue queue(1);
    std::atomic<bool> stop{false};
    auto produce = [&] {
        try {
            // Compositing needs no simulation: the stored canvases, their pigments, the paper.
            const sim::Paper paper(project.settings().substrate, project.settings().paperSeed, project.settings().geometry);
            const sim::Compositor compositor;
            sim::CompositeCache cache; // a drawing made from the one before shares most of its tiles
            sim::ThreadPool workers;    // colour conversion and the file's type, in stripes
            int simFrame = -1;
            sim::Image scratch;
            std::shared_ptr<const PreparedFrame> made;
            for (int number = first; number <= last && !stop.load(); ++number) {
                const int drawing = drawingOf[std::size_t(number - 1)];
                if (drawing == simFrame) {
                    queue.push({number, made, {}, {}});
                    continue;
                }
                simFrame = drawing;
                made.reset();
                // One frame ahead, no more: once the writer has taken the last one made, the
                // one it wrote before is back in the pool, so two frame buffers serve the
                // whole sequence.
                queue.waitEmpty();
                if (stop.load())
                    break;
                std::shared_ptr<PreparedFrame> prepared = pool.make();
                QString err;
                if (!prepareFrame(project, *shot, number, drawing, options, *config, outSpace, useDisplay, paper, workers,
                                  compositor, cache, pigmentIndex, names, type, scratch, *prepared, err)) {
                    queue.push({number, {}, err, {}});
                    return;
                }
                made = std::move(prepared);
                queue.push({number, made, {}, {}});
            }
        } catch (...) {
            queue.push({0, {}, {}, std::current_exception()});
            return;
        }
        queue.close();
    };
    std::thread producer(produce);
    struct Join
    {
        std::thread& thread;
        std::atomic<bool>& stop;
        FrameQueue& queue;
        ~Join()
        {
            stop.store(true);
            queue.close();
            thread.join();
        }
    } join{producer, stop, queue};

    // Each file is written in a staging folder of this export's own beside the targets, under
    // its final name (DPX records the file name in its header), then renamed into place in one
    // step. The folder, and only it, goes once the export ends, however it ends: another
    // export into the same folder (a farm task beside this one) has its own.
    const QString targetFolder = QFileInfo(options.fileName(first)).absolutePath();
    QTemporaryDir staging(targetFolder + QStringLiteral("/.underglass-partial-XXXXXX"));
    if (!staging.isValid()) {
        r.error = tr("%1: cannot create a staging folder: %2").arg(targetFolder, staging.errorString());
        return r;
    }

    // What DPX's header says of the colour written: the conversion the frames go through.
    std::pair<std::string, std::string> dpxTags;
    if (options.format == ExportOptions::Format::Dpx)
        dpxTags = dpxCharacteristics([&](float* rgb, int n) {
            if (!useDisplay)
                return config->fromSource(rgb, n, 1, 3, outSpace);
            std::vector<float> rgba(std::size_t(n) * 4, 1.0f);
            for (std::size_t i = 0; i < std::size_t(n); ++i)
                std::copy_n(rgb + i * 3, 3, rgba.data() + i * 4);
            if (!config->applyDisplay(rgba.data(), n, 1, options.display, options.view))
                return false;
            for (std::size_t i = 0; i < std::size_t(n); ++i)
                std::copy_n(rgba.data() + i * 4, 3, rgb + i * 3);
            return true;
        });

    const int total = last - first + 1;
    FrameItem item;
    while (queue.pop(item)) {
        if (item.exception)
            std::rethrow_exception(item.exception);
        if (!item.frame) {
            r.error = item.error;
            return r;
        }
        const int number = item.number;
        const PreparedFrame& frame = *item.frame;

        OIIO::ImageSpec outSpec(frame.width, frame.height, nch, type);
        outSpec.channelnames = names;
        outSpec.alpha_channel = colourCh == 4 ? 3 : -1;
        const QString colourName = useDisplay ? options.display + QStringLiteral(" / ") + options.view : outSpace;
        outSpec.attribute("oiio:ColorSpace", colourName.toStdString());
        outSpec.attribute("Software", "Underglass " UG_VERSION_STRING);
        // PNG and DPX keep text metadata only.
        if (options.format == ExportOptions::Format::Exr || options.format == ExportOptions::Format::Tiff)
            outSpec.attribute("underglass:frame", number);
        else
            outSpec.attribute("underglass:frame", std::to_string(number));
        outSpec.attribute("underglass:shot", shot->name.toStdString());
        const ShotRef ref = project.shotRef(shotId);
        outSpec.attribute("underglass:scene", project.scenes()[std::size_t(ref.scene)].name.toStdString());
        outSpec.attribute("underglass:colorspace", colourName.toStdString());
        // PNG stores straight alpha, and gets it as it is (the writer would divide associated
        // colour by alpha itself); EXR and TIFF store colour premultiplied, as made above.
        if (colourCh == 4)
            outSpec.attribute("oiio:UnassociatedAlpha", options.format == ExportOptions::Format::Png ? 1 : 0);
        if (options.format == ExportOptions::Format::Exr) {
            outSpec.attribute("compression", options.exrCompression.toStdString());
            std::array<float, 8> chroma;
            if (!useDisplay && chromaticitiesFor(outSpace, chroma))
                outSpec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), chroma.data());
            const int fpsNum = int(std::lround(project.settings().fps * 1000.0));
            const int rational[2] = {fpsNum, 1000};
            outSpec.attribute("FramesPerSecond", OIIO::TypeRational, rational);
        }
        if (options.format == ExportOptions::Format::Dpx) {
            if (bits == 10)
                outSpec.attribute("oiio:BitsPerSample", 10);
            outSpec.attribute("dpx:Transfer", dpxTags.first);
            outSpec.attribute("dpx:Colorimetric", dpxTags.second);
        }
        if (options.format == ExportOptions::Format::Tiff)
            outSpec.attribute("compression", "zip");
        // Formats without custom attributes carry the facts in their description; and the
        // writers' automatic time stamp would make two exports of the same frame differ.
        outSpec.attribute("ImageDescription", QStringLiteral("Underglass scene '%1', shot '%2', frame %3, colour space '%4'")
                                                  .arg(project.scenes()[std::size_t(ref.scene)].name, shot->name)
                                                  .arg(number)
                                                  .arg(colourName)
                                                  .toStdString());
        outSpec.attribute("DateTime", "1970:01:01 00:00:00");

        const QString target = options.fileName(number);
        const QString temp = staging.filePath(QFileInfo(target).fileName());
        // The writer encodes into memory and the file is written here, every write checked: not
        // every writer reports a write that failed (on a full disk the PNG writer closed with
        // success behind a file cut short, or empty). The buffer and its proxy outlive the
        // writer, which may still write through them as it is destroyed.
        std::vector<unsigned char> encoded;
        OIIO::Filesystem::IOVecOutput memory(encoded);
        auto out = OIIO::ImageOutput::create(oiioFormat(options.format).toStdString());
        if (!out) {
            r.error = tr("cannot write %1 files: %2").arg(ExportOptions::extension(options.format), QString::fromStdString(OIIO::geterror()));
            return r;
        }
        bool written = out->set_ioproxy(&memory) && out->open(temp.toStdString(), outSpec);
        if (written) {
            // The pixels already in the type the writer settled on go as they are.
            const OIIO::ImageSpec& fileSpec = out->spec();
            const bool asNative = !frame.native.empty() && fileSpec.format == frame.nativeType &&
                                  fileSpec.channelformats.empty() && fileSpec.nchannels == nch;
            written = (asNative ? out->write_image(frame.nativeType, frame.native.data())
                                : out->write_image(OIIO::TypeDesc::FLOAT, frame.pixels.data())) &&
                      out->close();
        }
        if (!written) {
            r.error = tr("%1: cannot write: %2").arg(target, QString::fromStdString(out->geterror()));
            return r;
        }
        out.reset();
        if (options.format == ExportOptions::Format::Dpx && encoded.size() >= 136) {
            // DPX records the file name it was written under (offset 36, 100 bytes): make it
            // the final name, not the staging path, so a frame's bytes do not depend on where
            // or under which temporary name it was made.
            QByteArray name = QFileInfo(target).fileName().toUtf8().left(99);
            name.resize(100, '\0');
            std::memcpy(encoded.data() + 36, name.constData(), 100);
        }
        if (QString why; !writeWholeFile(temp, encoded, why)) {
            r.error = tr("%1: cannot write: %2").arg(target, why);
            QFile::remove(temp);
            return r;
        }
        const QByteArray from = QFile::encodeName(temp), to = QFile::encodeName(target);
        if (!options.overwrite) {
            // Into place only if nothing is there: renameat2's no-replace, or where the file
            // system lacks it a hard link (which fails on an existing name) and an unlink.
            // A file system with neither (some FUSE mounts) gets a check and a plain rename,
            // which leaves the moment between the two, as every rename did before.
            const auto unsupported = [](int e) {
                return e == EINVAL || e == ENOSYS || e == ENOTSUP || e == EOPNOTSUPP || e == EPERM;
            };
            int rc = ::renameat2(AT_FDCWD, from.constData(), AT_FDCWD, to.constData(), RENAME_NOREPLACE);
            if (rc != 0 && unsupported(errno)) {
                rc = ::link(from.constData(), to.constData());
                if (rc == 0) {
                    ::unlink(from.constData());
                } else if (unsupported(errno)) {
                    if (::access(to.constData(), F_OK) == 0) {
                        errno = EEXIST;
                        rc = -1;
                    } else {
                        rc = std::rename(from.constData(), to.constData());
                    }
                }
            }
            if (rc != 0) {
                r.error = errno == EEXIST ? tr("%1: a file of this name appeared while exporting; it is "
                                               "kept, and the export stops here")
                                                .arg(target)
                                          : tr("%1: cannot rename the finished frame into place: %2")
                                                .arg(target, QString::fromLocal8Bit(std::strerror(errno)));
                QFile::remove(temp);
                return r;
            }
        } else if (std::rename(from.constData(), to.constData()) != 0) {
            r.error = tr("%1: cannot rename the finished frame into place").arg(target);
            QFile::remove(temp);
            return r;
        }
        r.written << target;
        if (progress && !progress(number - first + 1, total)) {
            r.cancelled = true;
            r.error = tr("cancelled after %1 of %2 frames").arg(number - first + 1).arg(total);
            return r;
        }
    }
    r.ok = true;
    return r;
}

} // namespace ug::core

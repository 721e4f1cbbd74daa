#pragma once
// Writes a shot as a colour-managed image sequence: composite each frame (Kubelka-Munk, in
// linear Rec.709: ColorConfig::sourceSpace()), convert to the output colour space with OCIO,
// write with OIIO. A frame with a value that is not finite is an error, never a file.
//
// Frame numbers are the shot's timeline numbers (1-based, a held drawing repeated), so a
// frame range means the same frames on every machine and a farm can split a shot by range.
// Each file is written under a temporary name and renamed into place: an export that is
// cancelled or killed never leaves a damaged frame. Output is deterministic: the same
// project and options give the same bytes.
#include "ColorConfig.h"
#include "Document.h"

#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace ug::core {

class Project;

struct ExportOptions
{
    enum class Format { Exr, Tiff, Png, Dpx };
    Format format = Format::Exr;
    // "out/shot_####.exr": one frame number field in the file name, a # run (zero-padded to its
    // length) or %04d / %d; {shot} anywhere is replaced by `shot` ('/' in it becomes '_').
    QString pattern;
    QString shot;
    int first = -1;              // timeline frame numbers, inclusive; -1: the shot's first / last
    int last = -1;
    QString colorSpace;          // output colour space; empty: the format's default (see below)
    QString display, view;       // when both set: a display/view transform instead of colorSpace
    // Resample by this factor: the scene-linear composite (premultiplied, with the AOVs),
    // before the colour conversion, as light mixes.
    double scale = 1.0;
    // Paint over a transparent substrate: RGBA, premultiplied in the file's colour space (EXR,
    // TIFF), straight (PNG, which stores it so).
    bool alpha = false;
    bool exrHalf = true;         // EXR: half or float
    QString exrCompression = QStringLiteral("zip");
    bool aovs = false;           // EXR: water, paint height, wetness and each pigment's density
    int bits = 0;                // PNG 8 or 16, TIFF 16, DPX 10; 0: the format's default
    // Whether a finished frame may replace a file of its name. False (the CLI without --force,
    // which checked before starting that none exists): a file that appeared meanwhile (another
    // export, a hand-fixed frame) is kept and the export stops there, naming it.
    bool overwrite = true;

    // The config's scene_linear for EXR, sRGB-encoded Rec.709 for integer formats. The pixels
    // are converted to it from ColorConfig::sourceSpace().
    QString effectiveColorSpace(const ColorConfig& config) const;
    static bool formatFromName(const QString& name, Format& out);
    static QString extension(Format f);
    // Empty when valid, else names the option and what is wrong.
    QString validate(const ColorConfig& config) const;
    // Empty when the pattern's folder exists and is writable.
    QString checkOutputFolder() const;
    // The file name of a frame number.
    QString fileName(int frame) const;
    // Where a file name's frame number fields are (# runs, %d, %04d; not a %% percent sign):
    // start and end of each, in order.
    static std::vector<std::pair<qsizetype, qsizetype>> frameFieldSpans(const QString& fileName);
    // The first of the frames first..last whose file exists; empty when none does.
    QString firstExistingFile(int first, int last) const;
};

class Exporter
{
public:
    // (frames done, frames total); returning false cancels after the current frame.
    using Progress = std::function<bool(int done, int total)>;
    struct Result
    {
        bool ok = false;
        bool cancelled = false;
        QString error;
        QStringList written;
    };

    // The shot's timeline numbers: [first, last] counting holds.
    static std::pair<int, int> frameRange(const Shot& shot);

    static Result exportShot(const Project& project, Id shotId, const ExportOptions& options,
                             const std::shared_ptr<const ColorConfig>& config, const Progress& progress = {});
};

} // namespace ug::core

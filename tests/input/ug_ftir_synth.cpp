// ug_ftir_synth: writes a synthetic FTIR infrared video (FFV1 in .mkv, lossless) and its
// ground truth (JSON: per frame, every object's camera position, velocity, rotation).
// Usage: ug_ftir_synth OUT.mkv OUT.json [--size WxH] [--frames N] [--seed S]
#include "SyntheticFtirScene.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QTextStream>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate("ug_ftir_synth", "Synthetic FTIR test videos"));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("video"), QCoreApplication::translate("ug_ftir_synth", "Output .mkv"));
    parser.addPositionalArgument(QStringLiteral("truth"), QCoreApplication::translate("ug_ftir_synth", "Output .json"));
    const QCommandLineOption size(QStringLiteral("size"), QCoreApplication::translate("ug_ftir_synth", "Frame size"),
                                  QStringLiteral("WxH"), QStringLiteral("320x240"));
    const QCommandLineOption frames(QStringLiteral("frames"), QCoreApplication::translate("ug_ftir_synth", "Frames"),
                                    QStringLiteral("N"), QStringLiteral("75"));
    const QCommandLineOption seed(QStringLiteral("seed"), QCoreApplication::translate("ug_ftir_synth", "Noise seed"),
                                  QStringLiteral("S"), QStringLiteral("1"));
    parser.addOptions({size, frames, seed});
    parser.process(app);
    const QStringList args = parser.positionalArguments();
    QTextStream err(stderr);
    if (args.size() != 2) {
        err << QCoreApplication::translate("ug_ftir_synth", "usage: ug_ftir_synth OUT.mkv OUT.json") << "\n";
        return 2;
    }
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    if (wh.size() != 2 || wh[0].toInt() < 320 || wh[1].toInt() < 240) {
        err << QCoreApplication::translate("ug_ftir_synth", "--size must be at least 320x240") << "\n";
        return 2;
    }
    // The scene is laid out for 320x240; larger frames keep it in the top-left corner.
    const ug::input::test::SyntheticFtirScene scene(wh[0].toInt(), wh[1].toInt(), parser.value(frames).toInt(), 30.0,
                                                    parser.value(seed).toULongLong());
    QString error;
    if (!scene.writeVideo(args[0], &error)) {
        err << error << "\n";
        return 1;
    }
    QFile truth(args[1]);
    if (!truth.open(QIODevice::WriteOnly)) {
        err << truth.errorString() << "\n";
        return 1;
    }
    truth.write(QJsonDocument(scene.truthJson()).toJson(QJsonDocument::Compact));
    return 0;
}

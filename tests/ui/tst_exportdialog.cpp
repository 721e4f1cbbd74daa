// File > Export: the dialog writes the same frames as the batch exporter, shows a preview,
// refuses bad settings with a reason, and a cancelled export leaves only whole frames.
#include <ui/ExportDialog.h>

#include <core/ColorConfig.h>
#include <core/Exporter.h>
#include <core/Palette.h>
#include <core/Project.h>
#include <core/ProjectFill.h>

#include <QComboBox>
#include <QProgressDialog>
#include <QtTest>

using namespace ug;

class TestExportDialog : public QObject
{
    Q_OBJECT
    std::unique_ptr<core::Project> m_project;
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        core::ProjectSettings s;
        s.geometry = {192, 128, 48.0, 32.0};
        s.palette = core::Palette::defaultPalette();
        m_project = core::Project::create(s, 1, 1, 6, 2);
        core::fillProject(*m_project, 9, 0.3);
    }

    void exportsWhatTheBatchExporterWrites()
    {
        ui::ExportDialog d(m_project.get(), m_project->scenes()[0].shots[0].id, 2, core::ColorConfig::builtin());
        d.findChild<QComboBox*>(QStringLiteral("format"))->setCurrentIndex(2); // PNG
        d.setPattern(m_dir.filePath(QStringLiteral("gui/f_####.png")));
        QVERIFY(d.previewImage().isNull() || d.previewReady()); // rendered on a worker
        QTRY_VERIFY(d.previewReady());
        const QImage preview = d.previewImage();
        QVERIFY(!preview.isNull());
        QVERIFY(preview.pixelColor(preview.width() / 2, preview.height() / 2) != preview.pixelColor(0, 0) ||
                preview.pixelColor(5, 5) != QColor(Qt::black));
        QVERIFY2(d.runExport(), qPrintable(d.lastError()));
        QCOMPARE(d.written().size(), 6);
        core::ExportOptions o = d.options();
        o.pattern = m_dir.filePath(QStringLiteral("batch/f_####.png"));
        const auto r = core::Exporter::exportShot(*m_project, m_project->scenes()[0].shots[0].id, o, core::ColorConfig::builtin());
        QVERIFY2(r.ok, qPrintable(r.error));
        for (int i = 0; i < 6; ++i) {
            QFile a(d.written()[i]), b(r.written[i]);
            QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
            QCOMPARE(a.readAll(), b.readAll());
        }
    }

    // Without a colour configuration (OCIO pointing at a broken file, say) the dialog opens on
    // the built-in one instead of crashing.
    void opensWithoutAColourConfig()
    {
        ui::ExportDialog d(m_project.get(), m_project->scenes()[0].shots[0].id, 0, nullptr);
        QVERIFY(d.findChild<QComboBox*>(QStringLiteral("colorSpace"))->count() > 1);
        QTRY_VERIFY(d.previewReady());
        QVERIFY(!d.previewImage().isNull());
    }

    void badSettingsAreRefusedWithAReason()
    {
        ui::ExportDialog d(m_project.get(), m_project->scenes()[0].shots[0].id, 0, core::ColorConfig::builtin());
        d.setPattern(m_dir.filePath(QStringLiteral("nofield.exr")));
        QVERIFY(!d.runExport());
        QVERIFY2(d.lastError().contains(QStringLiteral("has no frame number field")), qPrintable(d.lastError()));
    }

    void cancelLeavesWholeFrames()
    {
        // Large enough that the export is still running when Cancel is pressed.
        core::ProjectSettings s;
        s.geometry = {768, 512, 192.0, 128.0};
        s.palette = core::Palette::defaultPalette();
        auto big = core::Project::create(s, 1, 1, 40, 2);
        core::fillProject(*big, 4, 0.1);
        ui::ExportDialog d(big.get(), big->scenes()[0].shots[0].id, 0, core::ColorConfig::builtin());
        d.setPattern(m_dir.filePath(QStringLiteral("cancel/c_####.exr")));
        // Press Cancel on the progress dialog as soon as it shows.
        QTimer poll;
        connect(&poll, &QTimer::timeout, this, [&] {
            if (auto* p = d.findChild<QProgressDialog*>(QStringLiteral("exportProgress")))
                p->cancel();
        });
        poll.start(1);
        QVERIFY(!d.runExport());
        poll.stop();
        QVERIFY2(d.lastError().startsWith(QStringLiteral("Export cancelled")), qPrintable(d.lastError()));
        const QStringList files = QDir(m_dir.filePath(QStringLiteral("cancel"))).entryList(QDir::Files | QDir::Hidden | QDir::Dirs | QDir::NoDotAndDotDot);
        QVERIFY(files.size() < 40);
        for (const QString& f : files)
            QVERIFY2(f.endsWith(QStringLiteral(".exr")) && f.startsWith(QStringLiteral("c_")), qPrintable(f));
    }
};

QTEST_MAIN(TestExportDialog)
#include "tst_exportdialog.moc"

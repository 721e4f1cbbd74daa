// File > Export and the files: the dialog asks before it replaces frames that exist, and
// keeps the pattern's frame number field when the format changes or a file is browsed to.
#include <ui/ExportDialog.h>

#include <core/ColorConfig.h>
#include <core/Palette.h>
#include <core/Project.h>

#include <QApplication>
#include <QComboBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QtTest>

using namespace ug;

class TestExportDialogFiles : public QObject
{
    Q_OBJECT
    std::unique_ptr<core::Project> m_project;
    QTemporaryDir m_dir;

    // Calls `act` on the first modal widget of type T that shows, from the event loop.
    template <typename T> void whenShown(QTimer& poll, const std::function<void(T*)>& act)
    {
        connect(&poll, &QTimer::timeout, this, [&poll, act] {
            if (auto* w = qobject_cast<T*>(QApplication::activeModalWidget())) {
                poll.stop();
                act(w);
            }
        });
        poll.start(10);
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        core::ProjectSettings s;
        s.geometry = {64, 48, 16.0, 12.0};
        s.palette = core::Palette::defaultPalette();
        m_project = core::Project::create(s, 1, 1, 2, 1);
    }

    void asksBeforeReplacingFrames()
    {
        ui::ExportDialog d(m_project.get(), m_project->scenes()[0].shots[0].id, 0,
                           core::ColorConfig::builtin());
        d.setPattern(m_dir.filePath(QStringLiteral("replace/f_####.exr")));
        QVERIFY2(d.runExport(), qPrintable(d.lastError())); // nothing there yet: no question
        const QString frame = m_dir.filePath(QStringLiteral("replace/f_0002.exr"));
        QFile f(frame);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write("kept");
        f.close();
        QString asked;
        for (const auto button : {QMessageBox::No, QMessageBox::Yes}) {
            QTimer poll;
            asked.clear();
            whenShown<QMessageBox>(poll, [&](QMessageBox* box) {
                asked = box->text();
                box->button(button)->click();
            });
            const bool ok = d.runExport();
            QVERIFY2(asked.contains(QStringLiteral("2 of the frames")) &&
                         asked.contains(QStringLiteral("f_0001.exr")),
                     qPrintable(asked));
            if (button == QMessageBox::No) {
                QVERIFY(!ok);
                QVERIFY2(d.lastError().isEmpty(), qPrintable(d.lastError()));
                QVERIFY(f.open(QIODevice::ReadOnly));
                QCOMPARE(f.readAll(), QByteArray("kept"));
                f.close();
            } else {
                QVERIFY2(ok, qPrintable(d.lastError()));
                QVERIFY(QFileInfo(frame).size() > 100);
            }
        }
    }

    void formatChangeKeepsTheFrameField_data()
    {
        QTest::addColumn<QString>("pattern");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no extension") << QStringLiteral("shot.####") << QStringLiteral("shot.####.png");
        QTest::newRow("extension") << QStringLiteral("shot_####.exr") << QStringLiteral("shot_####.png");
        QTest::newRow("dot before the field")
            << QStringLiteral("v1.2_####") << QStringLiteral("v1.2_####.png");
        QTest::newRow("printf") << QStringLiteral("x.%04d") << QStringLiteral("x.%04d.png");
    }
    void formatChangeKeepsTheFrameField()
    {
        QFETCH(QString, pattern);
        QFETCH(QString, expected);
        ui::ExportDialog d(m_project.get(), m_project->scenes()[0].shots[0].id, 0,
                           core::ColorConfig::builtin());
        d.setPattern(m_dir.filePath(pattern));
        d.findChild<QComboBox*>(QStringLiteral("format"))->setCurrentIndex(2); // PNG
        QCOMPARE(d.findChild<QLineEdit*>(QStringLiteral("pattern"))->text(), m_dir.filePath(expected));
    }

    void browseKeepsAPrintfField()
    {
        ui::ExportDialog d(m_project.get(), m_project->scenes()[0].shots[0].id, 0,
                           core::ColorConfig::builtin());
        QPushButton* browse = nullptr;
        for (QPushButton* b : d.findChildren<QPushButton*>())
            if (b->text().startsWith(QStringLiteral("Browse")))
                browse = b;
        QVERIFY(browse);
        const QString chosen = m_dir.filePath(QStringLiteral("x_%04d.exr"));
        QTimer poll;
        whenShown<QFileDialog>(poll, [&](QFileDialog* dialog) {
            // selectFile() leaves the file name box alone while it has the focus (which it
            // gets when the dialog's window is activated, sooner or later): type the path.
            auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            QVERIFY(name);
            name->setText(chosen);
            QMetaObject::invokeMethod(dialog, "accept");
        });
        browse->click();
        QCOMPARE(d.findChild<QLineEdit*>(QStringLiteral("pattern"))->text(), chosen);
    }
};

QTEST_MAIN(TestExportDialogFiles)
#include "tst_exportdialog_files.moc"

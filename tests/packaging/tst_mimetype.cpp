// The application/x-underglass-project type of packaging/underglass-mime.xml, as desktops see
// it: a MIME database is built from it (update-mime-database) and asked through
// QMimeDatabase. A project is recognised by its name and, renamed, by its content; an SQLite
// file of another application stays SQLite.
#include <QDir>
#include <QFile>
#include <QMimeDatabase>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

namespace {
// The first 100 bytes of an SQLite database (the header), with an application id.
QByteArray sqliteHeader(quint32 applicationId)
{
    QByteArray h(100, '\0');
    h.replace(0, 16, QByteArray("SQLite format 3\0", 16));
    h[16] = 0x10; // page size 4096
    h[18] = 1;
    h[19] = 1;
    for (int i = 0; i < 4; ++i)
        h[68 + i] = char((applicationId >> (24 - 8 * i)) & 0xff);
    return h + QByteArray(4096 - 100, '\0');
}
} // namespace

class TestMimeType : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        const QString tool = QStandardPaths::findExecutable(QStringLiteral("update-mime-database"));
        if (tool.isEmpty())
            QSKIP("update-mime-database (shared-mime-info) is not installed");
        const QString base = QStringLiteral("/usr/share/mime/packages/freedesktop.org.xml");
        if (!QFile::exists(base))
            QSKIP("no freedesktop.org.xml to build on");
        QVERIFY(m_dir.isValid());
        const QString packages = m_dir.filePath(QStringLiteral("mime/packages"));
        QVERIFY(QDir().mkpath(packages));
        QVERIFY(QFile::copy(base, packages + QStringLiteral("/freedesktop.org.xml")));
        QVERIFY(QFile::copy(QStringLiteral(UG_MIME_XML), packages + QStringLiteral("/underglass.xml")));
        // Before the first QMimeDatabase, which reads them once (and update-mime-database
        // notes a folder outside them).
        qputenv("XDG_DATA_HOME", m_dir.filePath(QStringLiteral("nohome")).toUtf8());
        qputenv("XDG_DATA_DIRS", m_dir.path().toUtf8());
        QProcess p;
        p.start(tool, {m_dir.filePath(QStringLiteral("mime"))});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QVERIFY2(p.readAllStandardError().isEmpty(), "update-mime-database complained about the XML");
    }

    void byNameAndContent()
    {
        const QString project = write(QStringLiteral("shot.ugproj"), sqliteHeader(0x55475052));
        const QString renamed = write(QStringLiteral("shot-renamed.bin"), sqliteHeader(0x55475052));
        const QString other = write(QStringLiteral("other.bin"), sqliteHeader(0x12345678));
        QMimeDatabase db;
        QCOMPARE(db.mimeTypeForFile(project).name(), QStringLiteral("application/x-underglass-project"));
        QCOMPARE(db.mimeTypeForFile(renamed, QMimeDatabase::MatchContent).name(),
                 QStringLiteral("application/x-underglass-project"));
        QCOMPARE(db.mimeTypeForFile(renamed).name(), QStringLiteral("application/x-underglass-project"));
        QCOMPARE(db.mimeTypeForFile(other, QMimeDatabase::MatchContent).name(), QStringLiteral("application/vnd.sqlite3"));
        const QMimeType t = db.mimeTypeForName(QStringLiteral("application/x-underglass-project"));
        QVERIFY(t.isValid());
        QVERIFY(t.inherits(QStringLiteral("application/vnd.sqlite3")));
        QCOMPARE(t.globPatterns(), QStringList{QStringLiteral("*.ugproj")});
    }

private:
    QString write(const QString& name, const QByteArray& bytes)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestMimeType)
#include "tst_mimetype.moc"

// Project files: bit-identical round trips, incremental saves, storage cost, migrations,
// cancellation, autosave/recovery, and every broken file of tests/data/bad/.
#include "TestUtil.h"

#include <core/Autosaver.h>
#include <core/ProjectStore.h>
#include <core/commands/FrameCommands.h>
#include <core/commands/LayerCommands.h>
#include <core/commands/StructureCommands.h>

#include <QSysInfo>
#include <QtTest>

#include <csignal>
#include <fstream>

#include <sqlite3.h>

#include <fcntl.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace ug;
using namespace ug::core;

namespace {
const Shot& firstShot(const Project& p)
{
    return p.scenes().front().shots.front();
}
void execSql(const QString& path, const char* sql)
{
    sqlite3* db = nullptr;
    QCOMPARE(sqlite3_open(QFile::encodeName(path).constData(), &db), SQLITE_OK);
    char* err = nullptr;
    const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &err);
    if (rc != SQLITE_OK)
        qWarning("%s", err);
    sqlite3_free(err);
    sqlite3_close(db);
    QCOMPARE(rc, SQLITE_OK);
}
QString queryText(const QString& path, const char* sql)
{
    sqlite3* db = nullptr;
    sqlite3_open_v2(QFile::encodeName(path).constData(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* st = nullptr;
    QString out;
    if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
        out = QString::fromUtf8(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)));
    sqlite3_finalize(st);
    sqlite3_close(db);
    return out;
}
QByteArray contents(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
// The temporary files a save beside `file` left behind.
QStringList leftovers(const QString& file)
{
    const QFileInfo fi(file);
    return QDir(fi.absolutePath())
        .entryList({fi.fileName() + QStringLiteral(".saving*")}, QDir::Files | QDir::Hidden);
}
// Sets or clears a file's immutable flag (only root may); false where the file system has none.
bool setImmutable(const QString& path, bool on)
{
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY);
    if (fd < 0)
        return false;
    int flags = 0;
    bool ok = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
    if (ok) {
        flags = on ? (flags | FS_IMMUTABLE_FL) : (flags & ~FS_IMMUTABLE_FL);
        ok = ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
    }
    ::close(fd);
    return ok;
}
} // namespace

class TestStore : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QStandardPaths::setTestModeEnabled(true);
    }

    void roundTripIsBitIdentical()
    {
        auto p = test::makeProject(150, 90, 4, 3, true, 2, 2);
        const Shot& s = firstShot(*p);
        // Every kind of data the document holds.
        Layer l = s.layers[1];
        l.mask = sim::TiledGrid(150, 90, 1);
        l.mask.set(0, 149, 89, 1.0f);
        l.maskEnabled = true;
        l.medium = sim::Medium::Pastel;
        l.opacity = 0.3f;
        p->undoStack()->push(new SetLayerCommand(p.get(), s.id, l, QStringLiteral("mask")));
        ReferenceImage r;
        r.data = QByteArray(1000, 'x');
        r.sourceName = QStringLiteral("bird.png");
        r.above = true;
        p->undoStack()->push(new SetReferenceCommand(p.get(), s.id, r));
        Guide g;
        g.name = QStringLiteral("flight path");
        g.outline = {{0, 0}, {3, 1}, {1, 4}};
        g.setKey({0, {10, 10}, 0, 1, 1, GuideKey::Easing::Ease});
        g.setKey({3, {20, 12}, 45, 2, 0.5, GuideKey::Easing::Linear});
        p->undoStack()->push(new SetGuidesCommand(p.get(), s.id, {g}, QStringLiteral("guide")));
        p->undoStack()->push(new SetFrameMetaCommand(p.get(), s.id, s.frames[2].id, 2, true, QStringLiteral("key é")));
        // A recording validate accepts: a session header and no events.
        p->setRecordedInput(
            s.id, s.frames[1].id,
            QByteArray("{\"format\":\"underglass-session\",\"version\":1,\"canvas\":{\"widthMm\":37.5,"
                       "\"heightMm\":22.5,\"widthCells\":150,\"heightCells\":90},\"settings\":{}}\n"));
        sim::CanvasState c = s.frames[0].canvases[0];
        c.set(sim::Channel::Pressure, 1, 1, -0.0f);
        c.set(sim::Channel::Capillary, 2, 2, 1e-38f);
        c.set(sim::Channel::VelocityU, 3, 3, -123.456f);
        p->setCanvas(s.id, s.frames[0].id, s.layers[0].id, c);

        const QString file = path("roundtrip.ugproj");
        const auto w = ProjectStore::save(*p, file);
        QVERIFY2(w.ok, qPrintable(w.error));
        std::unique_ptr<Project> q;
        const auto r2 = ProjectStore::load(file, q);
        QVERIFY2(r2.ok, qPrintable(r2.error));
        QVERIFY(test::sameDocument(*p, *q));
        QCOMPARE(q->filePath(), QFileInfo(file).absoluteFilePath());
        QVERIFY(!q->isModified());
        // Loading keeps sharing: frames made from frames share planes after a load too.
        const Shot& qs = firstShot(*q);
        QVERIFY(qs.frames[2].canvases[1].grid().uniqueBytes(&qs.frames[1].canvases[1].grid()) <
                qs.frames[2].canvases[1].grid().uniqueBytes());
        QVERIFY(ProjectStore::validate(file).ok);
    }

    void secondSaveWritesOnlyChangedPlanes()
    {
        auto p = test::makeProject(256, 256, 5, 2);
        const QString file = path("incremental.ugproj");
        const auto first = ProjectStore::save(*p, file);
        QVERIFY(first.ok);
        QVERIFY(first.planesWritten > 20);
        const auto same = ProjectStore::save(*p, file);
        QVERIFY(same.ok);
        QCOMPARE(same.planesWritten, std::int64_t(0));
        QCOMPARE(same.planesReused, first.planesWritten);
        const Shot& s = firstShot(*p);
        sim::CanvasState c = s.frames[3].canvases[1];
        c.set(sim::Channel::Water, 200, 200, 9.0f);
        p->setCanvas(s.id, s.frames[3].id, s.layers[1].id, c);
        const auto third = ProjectStore::save(*p, file);
        QVERIFY(third.ok);
        QCOMPARE(third.planesWritten, std::int64_t(1));
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(file, q).ok);
        QVERIFY(test::sameDocument(*p, *q));
        // Removing frames drops their planes from the file at the next save.
        p->undoStack()->push(new RemoveFrameCommand(p.get(), s.id, s.frames[4].id));
        QVERIFY(ProjectStore::save(*p, file).ok);
        QVERIFY(ProjectStore::load(file, q).ok);
        QVERIFY(test::sameDocument(*p, *q));
    }

    void hundredFramesCostLessThanTenOnDisk()
    {
        ProjectSettings s;
        s.geometry = {1024, 1024, 200.0, 200.0};
        s.palette = Palette::defaultPalette();
        auto one = Project::create(s, 1, 1, 1, 1);
        fillProject(*one, 5, 0.05);
        auto hundred = Project::create(s, 1, 1, 100, 1);
        fillProject(*hundred, 5, 0.05);
        QVERIFY(ProjectStore::save(*one, path("one.ugproj")).ok);
        QVERIFY(ProjectStore::save(*hundred, path("hundred.ugproj")).ok);
        const qint64 a = QFileInfo(path("one.ugproj")).size();
        const qint64 b = QFileInfo(path("hundred.ugproj")).size();
        qInfo("1 frame: %lld bytes; 100 frames changing 5%% each: %lld bytes", a, b);
        QVERIFY(b < 10 * a);
    }

    void migratesSchemaOne()
    {
        auto p = test::makeProject(64, 64, 2, 1);
        const QString file = path("v1.ugproj");
        QVERIFY(ProjectStore::save(*p, file).ok);
        // Make it a schema-1 file: no recorded input, no reference image columns.
        execSql(file, "ALTER TABLE frames DROP COLUMN input; ALTER TABLE shots DROP COLUMN ref_data;"
                      "ALTER TABLE shots DROP COLUMN ref_name; ALTER TABLE shots DROP COLUMN ref_opacity;"
                      "ALTER TABLE shots DROP COLUMN ref_above; ALTER TABLE shots DROP COLUMN guides; PRAGMA user_version = 1;");
        std::unique_ptr<Project> q;
        const auto r = ProjectStore::load(file, q);
        QVERIFY2(r.ok, qPrintable(r.error));
        QVERIFY(test::sameDocument(*p, *q));
        // Loading did not touch the file; saving upgrades it.
        sqlite3* db = nullptr;
        sqlite3_open(QFile::encodeName(file).constData(), &db);
        sqlite3_stmt* st = nullptr;
        sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &st, nullptr);
        sqlite3_step(st);
        QCOMPARE(sqlite3_column_int(st, 0), 1);
        sqlite3_finalize(st);
        sqlite3_close(db);
        QVERIFY(ProjectStore::save(*q, file).ok);
        std::unique_ptr<Project> z;
        QVERIFY(ProjectStore::load(file, z).ok);
        QVERIFY(test::sameDocument(*p, *z));
    }

    void cancelledSaveKeepsThePreviousOne()
    {
        auto p = test::makeProject(512, 512, 3, 2);
        const QString file = path("cancel.ugproj");
        QVERIFY(ProjectStore::save(*p, file).ok);
        auto before = std::make_unique<Project>();
        before->resetDocument(p->settings(), p->scenes(), p->nextId());
        fillProject(*p, 99, 0.5);
        int calls = 0;
        const auto r = ProjectStore::save(*p, file, [&](std::int64_t, std::int64_t) { return ++calls < 2; });
        QVERIFY(r.cancelled);
        QVERIFY(!r.ok);
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(file, q).ok);
        QVERIFY(test::sameDocument(*before, *q));
        // A cancelled first save leaves no file at all.
        const QString fresh = path("fresh.ugproj");
        QVERIFY(ProjectStore::save(*p, fresh, [](std::int64_t, std::int64_t) { return false; }).cancelled);
        QVERIFY(!QFileInfo::exists(fresh));
        QCOMPARE(leftovers(fresh), QStringList());
    }

    // SaveMode::Replace (what `underglass-cli new/replay --force` use) writes a new file and puts
    // it in the old one's place only once it is complete: a failed or cancelled save leaves the
    // old file byte for byte, and a journal left beside the path is not rolled into the new one.
    void replacingSaveKeepsTheOldFileUntilDone_data()
    {
        QTest::addColumn<bool>("cancel");
        QTest::addColumn<bool>("staleJournal");
        QTest::newRow("cancelled") << true << false;
        QTest::newRow("completed") << false << false;
        QTest::newRow("completed, stale journal beside the path") << false << true;
    }
    void replacingSaveKeepsTheOldFileUntilDone()
    {
        QFETCH(bool, cancel);
        QFETCH(bool, staleJournal);
        const QString file = path("replace.ugproj");
        QFile::remove(file);
        auto old = test::makeProject(256, 192, 3, 2);
        fillProject(*old, 7, 0.5);
        QVERIFY(ProjectStore::save(*old, file).ok);
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        if (staleJournal) {
            // A hot journal of the old file: a process that dies inside a write transaction
            // leaves it, and SQLite rolls it back at the next open of the path.
            const pid_t pid = fork();
            if (pid == 0) {
                sqlite3* db = nullptr;
                sqlite3_open(QFile::encodeName(file).constData(), &db);
                sqlite3_exec(db,
                             "PRAGMA journal_mode = DELETE; BEGIN IMMEDIATE; UPDATE planes SET data = "
                             "zeroblob(length(data));",
                             nullptr, nullptr, nullptr);
                _exit(0);
            }
            QVERIFY(pid > 0);
            int status = 0;
            QCOMPARE(waitpid(pid, &status, 0), pid);
            QVERIFY(QFileInfo(file + QStringLiteral("-journal")).size() > 4096);
        }
        auto fresh = test::makeProject(128, 96, 2, 1);
        fillProject(*fresh, 8, 0.5);
        const auto r = ProjectStore::save(
            *fresh, file, [&](std::int64_t, std::int64_t) { return !cancel; },
            ProjectStore::SaveMode::Replace);
        QCOMPARE(r.cancelled, cancel);
        QCOMPARE(r.ok, !cancel);
        QCOMPARE(leftovers(file), QStringList());
        std::unique_ptr<Project> q;
        QVERIFY2(ProjectStore::load(file, q).ok, qPrintable(ProjectStore::load(file, q).error));
        if (cancel) {
            QVERIFY(f.open(QIODevice::ReadOnly));
            QCOMPARE(f.readAll(), before);
            QVERIFY(test::sameDocument(*old, *q));
        } else {
            QVERIFY(test::sameDocument(*fresh, *q));
            QVERIFY(!QFileInfo::exists(file + QStringLiteral("-journal")));
            QVERIFY(ProjectStore::validate(file).ok);
        }
    }

    // validate also reads every frame's recorded input (what a re-simulation replays); load
    // leaves that to the replay.
    void validateReadsTheRecordedInput()
    {
        auto p = test::makeProject(64, 64, 2, 1);
        Shot shot = firstShot(*p);
        Frame frame = shot.frames[1];
        frame.recordedInput = QByteArrayLiteral("\x00\x11\x22\x33");
        core::Project copy;
        auto scenes = p->scenes();
        scenes.front().shots.front().frames[1] = frame;
        copy.resetDocument(p->settings(), scenes, p->nextId());
        const QString file = path("input.ugproj");
        QVERIFY(ProjectStore::save(copy, file).ok);
        const auto v = ProjectStore::validate(file);
        QVERIFY(!v.ok);
        QCOMPARE(v.error,
                 file + QStringLiteral(
                            ": shot '%1', frame 2: recorded input:1: the session header is not a JSON object")
                            .arg(shot.name));
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(file, q).ok);
    }

    // Texts come back whole: a load cut names at 1000 characters (and settings at 10000) while a
    // save wrote them at any length. Beyond what a project holds, the save refuses, before
    // writing anything.
    void longTextsComeBackWholeOrAreRefused()
    {
        auto p = test::makeProject(64, 64, 1, 1);
        Shot shot = firstShot(*p);
        Layer l = shot.layers[0];
        l.name = QString(20000, QLatin1Char('n'));
        p->setLayer(shot.id, l);
        p->setShotName(shot.id, QString(5000, QChar(0x00e9)));
        const QString file = path("long.ugproj");
        QVERIFY(ProjectStore::save(*p, file).ok);
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(file, q).ok);
        QVERIFY(test::sameDocument(*p, *q));
        QCOMPARE(firstShot(*q).layers[0].name.size(), 20000);
        l.name = QString(70000, QLatin1Char('n'));
        p->setLayer(shot.id, l);
        const auto r = ProjectStore::save(*p, file);
        QVERIFY(!r.ok);
        QCOMPARE(
            r.error,
            file + QStringLiteral(": the name of layer '%1' is 70000 characters long, more than the 65536 a "
                                  "project holds")
                       .arg(QString(40, QLatin1Char('n'))));
        QVERIFY(ProjectStore::load(file, q).ok);
        QCOMPARE(firstShot(*q).layers[0].name.size(), 20000);
    }

    // Files of earlier releases keep opening: 0.1.0's grids had no dried impasto volume
    // channel (tests/data/old/make_old_projects.py writes the file).
    void oldFilesOpen()
    {
        const QString copy = path("old-copy.ugproj");
        QFile::remove(copy);
        QVERIFY(QFile::copy(QStringLiteral(UG_TEST_DATA "/old/no-dry-volume.ugproj"), copy));
        QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
        const auto v = ProjectStore::validate(copy);
        QVERIFY2(v.ok, qPrintable(v.error));
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(copy, q).ok);
        for (const Frame& f : firstShot(*q).frames) {
            const sim::TiledGrid& g = f.canvases[0].grid();
            for (int t = 0; t < g.tileCount(); ++t)
                QVERIFY(g.isEmpty(t, int(sim::Channel::DryVolume)));
        }
    }

    void loadCanBeCancelled()
    {
        auto p = test::makeProject(512, 512, 2, 2);
        const QString file = path("cancel-load.ugproj");
        QVERIFY(ProjectStore::save(*p, file).ok);
        std::unique_ptr<Project> q;
        const auto r = ProjectStore::load(file, q, [](std::int64_t, std::int64_t) { return false; });
        QVERIFY(r.cancelled);
        QVERIFY(!q);
    }

    void unwritableFolderIsAClearError()
    {
        auto p = test::makeProject(64, 64, 1, 1);
        const auto r = ProjectStore::save(*p, QStringLiteral("/nonexistent-dir/x.ugproj"));
        QVERIFY(!r.ok);
        QCOMPARE(r.error,
                 QStringLiteral("/nonexistent-dir/x.ugproj: the folder /nonexistent-dir does not exist"));
    }

    void refusesToOverwriteForeignDatabase()
    {
        const QString file = path("foreign.sqlite");
        execSql(file, "CREATE TABLE t(x); INSERT INTO t VALUES(1);");
        auto p = test::makeProject(64, 64, 1, 1);
        const auto r = ProjectStore::save(*p, file);
        QVERIFY(!r.ok);
        QCOMPARE(r.error, file + QStringLiteral(": not an Underglass project (application id 0x00000000)"));
    }

    // Two programs (or two machines) with one file open: the save that comes second finds that
    // the file is no longer the one its document came from, and refuses to overwrite it.
    void saveRefusesAFileChangedSinceLoaded()
    {
        const QString file = path("shared.ugproj");
        const QString other = path("shared-mine.ugproj");
        QFile::remove(file);
        QFile::remove(other);
        {
            auto p = test::makeProject(64, 64, 2, 1);
            QVERIFY(ProjectStore::save(*p, file).ok);
            QVERIFY(!p->saveSerial().isEmpty());
            QCOMPARE(queryText(file, "SELECT value FROM meta WHERE key = 'save_serial'"), p->saveSerial());
        }
        std::unique_ptr<Project> a, b;
        QVERIFY(ProjectStore::load(file, a).ok);
        QVERIFY(ProjectStore::load(file, b).ok);
        QCOMPARE(a->saveSerial(), b->saveSerial());
        const Shot& sa = firstShot(*a);
        a->undoStack()->push(new SetFrameMetaCommand(a.get(), sa.id, sa.frames[0].id, 3, false, {}));
        const auto first = ProjectStore::save(*a, file);
        QVERIFY2(first.ok, qPrintable(first.error));
        QCOMPARE(a->saveSerial(), first.serial);
        // Its next save passes: the project learnt the serial it wrote.
        QVERIFY(ProjectStore::save(*a, file).ok);
        const QByteArray afterA = contents(file);

        const Shot& sb = firstShot(*b);
        b->undoStack()->push(new SetFrameMetaCommand(b.get(), sb.id, sb.frames[1].id, 5, false, {}));
        const QString known = b->saveSerial();
        const auto second = ProjectStore::save(*b, file);
        QVERIFY(!second.ok);
        QCOMPARE(second.error,
                 file + QStringLiteral(": changed by another program since it was opened or last "
                                       "saved here; save under another name (Save As) to keep both"));
        QCOMPARE(contents(file), afterA);
        QCOMPARE(b->saveSerial(), known);
        // The snapshot path (the GUI's and the autosaver's) is checked the same way.
        QVERIFY(!ProjectStore::save(ProjectStore::snapshot(*b), file).ok);
        QCOMPARE(contents(file), afterA);
        // Save As keeps both.
        const auto saveAs = ProjectStore::save(*b, other, {}, ProjectStore::SaveMode::Replace);
        QVERIFY2(saveAs.ok, qPrintable(saveAs.error));
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(other, q).ok);
        QCOMPARE(firstShot(*q).frames[1].hold, 5);
        QVERIFY(ProjectStore::load(file, q).ok);
        QCOMPARE(firstShot(*q).frames[0].hold, 3);
        QCOMPARE(firstShot(*q).frames[1].hold, 1);

        // A file without a serial (written before there were any) is accepted.
        execSql(file, "DELETE FROM meta WHERE key = 'save_serial'");
        b->setFilePath(QFileInfo(file).absoluteFilePath());
        const auto old = ProjectStore::save(*b, file);
        QVERIFY2(old.ok, qPrintable(old.error));
        QCOMPARE(b->saveSerial(), old.serial);
    }

    // An autosave never writes the project's own file: it changes only when the user saves.
    // The edits go to a recovery copy that names the file, the document stays modified (closing
    // asks), and the copy goes once the file holds the document again.
    void autosaveLeavesTheProjectFile()
    {
        const QString file = path("autosave-file.ugproj");
        QFile::remove(file);
        {
            auto p = test::makeProject(64, 64, 2, 1, false);
            QVERIFY(ProjectStore::save(*p, file).ok);
        }
        auto bytes = [&file] {
            QFile f(file);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        const QByteArray before = bytes();
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(file, p).ok);
        const QString serial = p->saveSerial();
        Autosaver saver;
        saver.setIntervalSeconds(0);
        saver.setProject(p.get());
        QSignalSpy saved(&saver, &Autosaver::saved), failed(&saver, &Autosaver::failed);
        saver.saveNow(); // nothing the file lacks: no copy
        QVERIFY(!saver.isSaving());
        QVERIFY(saver.recoveryPath().isEmpty());
        const Shot& s = firstShot(*p);
        p->undoStack()->push(new SetFrameMetaCommand(p.get(), s.id, s.frames[1].id, 3, false, {}));
        saver.saveNow();
        QVERIFY(saved.wait(10000));
        QCOMPARE(failed.count(), 0);
        const QString copy = saver.recoveryPath();
        QCOMPARE(saved.first().at(0).toString(), copy);
        QCOMPARE(QFileInfo(copy).absolutePath(),
                 QFileInfo(Autosaver::recoveryDirectory()).absoluteFilePath());
        QVERIFY2(QFileInfo(copy).fileName().startsWith(QLatin1String("autosave-file-")), qPrintable(copy));
        QCOMPARE(Autosaver::originOf(copy), QFileInfo(file).absoluteFilePath());
        QVERIFY(bytes() == before);
        QVERIFY(p->isModified());
        QCOMPARE(p->saveSerial(), serial);
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(copy, q).ok);
        QCOMPARE(firstShot(*q).frames[1].hold, 3);
        QVERIFY(!Autosaver::recoverableFiles().contains(copy)); // held by this live session
        saver.saveNow();                                        // the copy holds this already
        QVERIFY(!saver.isSaving());
        QVERIFY(!Autosaver::originSavedSince(copy));
        // Someone else writes the file: the copy's changes are no longer "never saved", and a
        // later autosave does not take the new time as the one this document knows.
        const QDateTime opened = QFileInfo(file).lastModified();
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.setFileTime(opened.addSecs(5), QFileDevice::FileModificationTime));
        }
        QVERIFY(Autosaver::originSavedSince(copy));
        p->undoStack()->push(new SetFrameMetaCommand(p.get(), s.id, s.frames[1].id, 5, false, {}));
        saver.saveNow();
        QVERIFY(saved.wait(10000));
        QVERIFY(Autosaver::originSavedSince(copy));
        p->undoStack()->undo();
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.setFileTime(opened, QFileDevice::FileModificationTime));
        }
        // Save: the file, untouched by the autosave, takes the save (its serial is the one the
        // document knows); then the copy is not needed.
        QVERIFY(ProjectStore::save(*p, file).ok);
        p->undoStack()->setClean();
        saver.fileSaved(p->revision()); // what the window tells it after a save
        saver.saveNow();
        QVERIFY(!saver.isSaving());
        // Kept for the next autosave to add to, but never offered: it holds nothing to recover.
        QVERIFY(QFileInfo::exists(copy + QStringLiteral(".dormant")));
        QVERIFY(!QFileInfo::exists(copy + QStringLiteral(".origin")));
        QVERIFY(!Autosaver::recoverableFiles().contains(copy));
        QVERIFY(ProjectStore::load(file, q).ok);
        QCOMPARE(firstShot(*q).frames[1].hold, 3);
        // A change that is no undo step (a frame's recording, paint drying) gets a copy too: the
        // same one, woken, named after its file again.
        p->setRecordedInput(s.id, s.frames[0].id, QByteArray("recorded"));
        QVERIFY(!p->isModified());
        saver.saveNow();
        QVERIFY(saved.wait(10000));
        QCOMPARE(saver.recoveryPath(), copy);
        QVERIFY(!QFileInfo::exists(copy + QStringLiteral(".dormant")));
        QCOMPARE(Autosaver::originOf(copy), QFileInfo(file).absoluteFilePath());
        QVERIFY(!Autosaver::originSavedSince(copy));
        QVERIFY(ProjectStore::load(copy, q).ok);
        QCOMPARE(firstShot(*q).frames[0].recordedInput, QByteArray("recorded"));
        // Written by someone else while the copy slept: woken, it says so (the time it names is
        // the one this document knows, not the file's when it woke).
        QVERIFY(ProjectStore::save(*p, file).ok);
        saver.fileSaved(p->revision());
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(
                f.setFileTime(QFileInfo(file).lastModified().addSecs(5), QFileDevice::FileModificationTime));
        }
        // Paint drying, committed without an undo step, is such a change too.
        const quint64 revisionBefore = p->revision();
        p->setCanvas(s.id, s.frames[0].id, s.layers[0].id, s.frames[1].canvases[0]);
        QVERIFY(p->revision() > revisionBefore);
        QVERIFY(!p->isModified());
        saver.saveNow();
        QVERIFY(saved.wait(10000));
        QVERIFY(!QFileInfo::exists(copy + QStringLiteral(".dormant")));
        QVERIFY(Autosaver::originSavedSince(copy));
        // A copy left dormant by a session that ended abnormally is removed, not offered.
        saver.fileSaved(p->revision());
        QVERIFY(QFileInfo::exists(copy + QStringLiteral(".dormant")));
        const QString orphan = Autosaver::recoveryDirectory() + QStringLiteral("/orphan-1-1.ugproj");
        QVERIFY(QFile::copy(copy, orphan));
        QFile marker(orphan + QStringLiteral(".dormant"));
        QVERIFY(marker.open(QIODevice::WriteOnly));
        marker.close();
        QVERIFY(!Autosaver::recoverableFiles().contains(orphan));
        QVERIFY(!QFileInfo::exists(orphan));
        QVERIFY(!QFileInfo::exists(orphan + QStringLiteral(".dormant")));
        // What a first autosave that never wrote its copy leaves is removed too, but not the
        // live session's own files.
        const QString never = Autosaver::recoveryDirectory() + QStringLiteral("/never-1-1.ugproj");
        QFile origin(never + QStringLiteral(".origin"));
        QVERIFY(origin.open(QIODevice::WriteOnly));
        origin.close();
        Autosaver::recoverableFiles();
        QVERIFY(!QFileInfo::exists(never + QStringLiteral(".origin")));
        QVERIFY(QFileInfo::exists(copy + QStringLiteral(".lock")));
        saver.discardRecovery();
        QVERIFY(!QFileInfo::exists(copy));
        QVERIFY(!QFileInfo::exists(copy + QStringLiteral(".dormant")));
    }

    // Schema 3 files list every canvas channel: only older files may lack the dried impasto volume.
    void missingDryVolumeRefusedFromSchema3()
    {
        const QString copy = path("no-dry-volume-v3.ugproj");
        QFile::remove(copy);
        QVERIFY(QFile::copy(QStringLiteral(UG_TEST_DATA "/old/no-dry-volume.ugproj"), copy));
        QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
        // What a schema-2 file migrated by hand (or a damaged schema-3 one) looks like.
        execSql(copy, "ALTER TABLE shots ADD COLUMN guides TEXT; PRAGMA user_version = 3;");
        const QString grid = queryText(copy, "SELECT min(grid_id) FROM canvases");
        const auto v = ProjectStore::validate(copy);
        QVERIFY(!v.ok);
        QCOMPARE(v.error, copy + QStringLiteral(": grid %1 lacks channel 'paint.volume.dry'").arg(grid));
        std::unique_ptr<Project> q;
        QCOMPARE(ProjectStore::load(copy, q).error, v.error);
        QVERIFY(!q);
    }

    void booleanColumnsAreZeroOrOne_data()
    {
        QTest::addColumn<QString>("table");
        QTest::addColumn<QString>("column");
        QTest::newRow("frames.is_key") << QStringLiteral("frames") << QStringLiteral("is_key");
        QTest::newRow("layers.visible") << QStringLiteral("layers") << QStringLiteral("visible");
        QTest::newRow("layers.mask_inverted") << QStringLiteral("layers") << QStringLiteral("mask_inverted");
        QTest::newRow("shots.ref_above") << QStringLiteral("shots") << QStringLiteral("ref_above");
    }
    void booleanColumnsAreZeroOrOne()
    {
        QFETCH(QString, table);
        QFETCH(QString, column);
        const QString file = path("bool.ugproj");
        QFile::remove(file);
        auto p = test::makeProject(64, 64, 2, 1);
        QVERIFY(ProjectStore::save(*p, file).ok);
        const QString id =
            queryText(file, QStringLiteral("SELECT min(id) FROM %1").arg(table).toUtf8().constData());
        execSql(
            file,
            QStringLiteral("UPDATE %1 SET %2 = 5 WHERE id = %3").arg(table, column, id).toUtf8().constData());
        const auto v = ProjectStore::validate(file);
        QVERIFY(!v.ok);
        QCOMPARE(v.error, file + QStringLiteral(": table '%1', row %2: column '%3' is 5, expected 0 or 1")
                                     .arg(table, id, column));
        execSql(
            file,
            QStringLiteral("UPDATE %1 SET %2 = 1 WHERE id = %3").arg(table, column, id).toUtf8().constData());
        QVERIFY(ProjectStore::validate(file).ok);
    }

    // Save As over a file keeps its access rights, writes through a link to the file it names,
    // and touches no temporary file but its own.
    void replacingSaveKeepsModeLinksAndOthersTemporaries()
    {
        const QString real = path("replaced-real.ugproj");
        const QString link = path("replaced-link.ugproj");
        for (const QString& f : {real, link})
            QFile::remove(f);
        auto old = test::makeProject(64, 64, 1, 1);
        QVERIFY(ProjectStore::save(*old, real).ok);
        QCOMPARE(::chmod(QFile::encodeName(real).constData(), 0444), 0);
        QVERIFY(QFile::link(real, link));
        // Another program's save in progress beside it.
        const QString theirs = link + QStringLiteral(".saving");
        const QString theirsReal = real + QStringLiteral(".saving");
        for (const QString& f : {theirs, theirsReal}) {
            QFile t(f);
            QVERIFY(t.open(QIODevice::WriteOnly));
            t.write("someone else's");
        }
        auto fresh = test::makeProject(64, 64, 3, 1);
        const auto r = ProjectStore::save(*fresh, link, {}, ProjectStore::SaveMode::Replace);
        QVERIFY2(r.ok, qPrintable(r.error));
        QVERIFY(QFileInfo(link).isSymLink());
        struct stat st;
        QCOMPARE(::stat(QFile::encodeName(real).constData(), &st), 0);
        QCOMPARE(int(st.st_mode & 07777), 0444);
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(real, q).ok);
        QVERIFY(test::sameDocument(*fresh, *q));
        QCOMPARE(contents(theirs), QByteArray("someone else's"));
        QCOMPARE(contents(theirsReal), QByteArray("someone else's"));
        QCOMPARE(leftovers(real), QStringList{QFileInfo(theirsReal).fileName()});
        QFile::remove(theirs);
        QFile::remove(theirsReal);
        QFile::remove(link);
        ::chmod(QFile::encodeName(real).constData(), 0644);
    }

    // A Save As whose last step (the rename) fails leaves the old file recoverable: its journal
    // is where SQLite looks for it.
    void failedReplaceKeepsTheOldJournal()
    {
        const QString file = path("replace-fails.ugproj");
        const QString journal = file + QStringLiteral("-journal");
        QFile::remove(file);
        QFile::remove(journal);
        auto old = test::makeProject(64, 64, 1, 1);
        QVERIFY(ProjectStore::save(*old, file).ok);
        // A hot journal, as a process that died inside a transaction leaves it.
        const pid_t pid = fork();
        if (pid == 0) {
            sqlite3* db = nullptr;
            sqlite3_open(QFile::encodeName(file).constData(), &db);
            sqlite3_exec(db,
                         "PRAGMA journal_mode = DELETE; BEGIN IMMEDIATE; UPDATE planes SET data = "
                         "zeroblob(length(data));",
                         nullptr, nullptr, nullptr);
            _exit(0);
        }
        QVERIFY(pid > 0);
        int status = 0;
        QCOMPARE(waitpid(pid, &status, 0), pid);
        const QByteArray hot = contents(journal);
        QVERIFY(hot.size() > 512);
        if (!setImmutable(file, true))
            QSKIP("this file system (or user) cannot make a file immutable");
        auto fresh = test::makeProject(64, 64, 2, 1);
        const auto r = ProjectStore::save(*fresh, file, {}, ProjectStore::SaveMode::Replace);
        setImmutable(file, false);
        QVERIFY(!r.ok);
        QVERIFY2(r.error.startsWith(file + QStringLiteral(": cannot create: ")), qPrintable(r.error));
        QCOMPARE(contents(journal), hot);
        QCOMPARE(leftovers(file), QStringList());
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(file, q).ok);
        QVERIFY(test::sameDocument(*old, *q));
    }

    // A grid row's plane list can demand far more memory than the file takes: only the grids
    // canvases and masks refer to are unpacked, with no more channels than their use has.
    void gridListsAreBoundedByTheirUse()
    {
        const QString file = path("grid-use.ugproj");
        QFile::remove(file);
        auto p = test::makeProject(150, 90, 2, 1);
        const Shot& s = firstShot(*p);
        Layer l = s.layers[0];
        l.mask = sim::TiledGrid(150, 90, 1);
        l.mask.set(0, 3, 4, 1.0f);
        p->setLayer(s.id, l);
        QVERIFY(ProjectStore::save(*p, file).ok);
        const QByteArray saved = contents(file);
        auto restore = [&] {
            QFile::remove(file);
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(saved);
        };
        // A row nothing refers to, whose list (were it unpacked) would be damaged: it is not read.
        QStringList many;
        for (int c = 0; c < 64; ++c)
            many << QStringLiteral("x%1").arg(c);
        execSql(file, QStringLiteral("INSERT INTO grids VALUES(999999, 150, 90, '%1', zeroblob(16))")
                          .arg(many.join(QLatin1Char(',')))
                          .toUtf8()
                          .constData());
        const auto v = ProjectStore::validate(file);
        QVERIFY2(v.ok, qPrintable(v.error));

        // A canvas with more channels than the project's canvases have.
        restore();
        const QString canvasGrid = queryText(file, "SELECT min(grid_id) FROM canvases");
        execSql(file, "UPDATE grids SET channels = channels || ',x1,x2' WHERE id = (SELECT min(grid_id) FROM "
                      "canvases)");
        const int channels = sim::CanvasState::channelCountFor(p->settings().pigmentSlotsPerLayer);
        QCOMPARE(
            ProjectStore::validate(file).error,
            file + QStringLiteral(": grid %1 has %2 channels, more than the %3 a canvas of this project has")
                       .arg(canvasGrid)
                       .arg(channels + 2)
                       .arg(channels));

        // A mask of more than one.
        restore();
        const QString maskGrid = queryText(file, "SELECT mask_grid FROM layers WHERE mask_grid IS NOT NULL");
        QVERIFY(!maskGrid.isEmpty());
        execSql(file, "UPDATE grids SET channels = 'mask,x1' WHERE id = (SELECT mask_grid FROM layers WHERE "
                      "mask_grid IS NOT NULL)");
        QCOMPARE(ProjectStore::validate(file).error,
                 file + QStringLiteral(": grid %1 is a layer's mask but has 2 channels; a mask has one")
                            .arg(maskGrid));
    }

    // A small file that declares more canvases than the machine could hold (200000 frames of
    // an 8192^2 canvas, all pointing at one grid: 8 MB on disk, 580 GB of plane tables) is
    // refused before any of them is built, naming the file and the memory (it used to take all
    // of it); and two shots of one id, in a file whose tables have no keys, are refused (one was
    // left without frames, and an export of all shots wrote nothing and said it was done).
    void declaredSizesAreCheckedFirst()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("amp.ugproj"));
        auto p = test::makeProject(8192, 8192, 1, 1);
        QVERIFY(ProjectStore::save(*p, file).ok);
        const QByteArray saved = contents(file);
        execSql(
            file,
            "CREATE TEMP TABLE n(i INTEGER PRIMARY KEY);"
            "WITH RECURSIVE c(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM c WHERE i < 200000) "
            "INSERT INTO n SELECT i FROM c;"
            "INSERT INTO frames SELECT 10000000 + i, (SELECT shot_id FROM frames LIMIT 1), i + 1, 1, 0, '', "
            "NULL FROM n;"
            "INSERT INTO canvases SELECT 10000000 + i, (SELECT layer_id FROM canvases LIMIT 1), "
            "(SELECT grid_id FROM canvases LIMIT 1) FROM n;");
        const auto v = ProjectStore::validate(file);
        QVERIFY(!v.ok);
        QVERIFY2(
            v.error.startsWith(file + QStringLiteral(": its canvases would take about ")) &&
                v.error.contains(QStringLiteral("GiB of memory before any paint, more than this machine's")),
            qPrintable(v.error));

        QFile::remove(file);
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(saved);
        }
        const QString shot = queryText(file, "SELECT id FROM shots");
        execSql(file,
                "CREATE TABLE s2 AS SELECT * FROM shots; DROP TABLE shots; ALTER TABLE s2 RENAME TO shots;"
                "INSERT INTO shots SELECT id, scene_id, ord + 1, name || ' again', ref_data, ref_name, "
                "ref_opacity, ref_above, guides FROM shots;");
        QCOMPARE(ProjectStore::validate(file).error,
                 file + QStringLiteral(": shot id %1 is used twice").arg(shot));
    }

    // A save killed midway leaves its temporary file (as large as the project); the next save of
    // that file on this machine removes those whose process is gone, and leaves those of a
    // process that still runs (its save may be under way) and anything it does not recognise.
    void abandonedSavesAreRemoved()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString file = dir.filePath(QStringLiteral("p.ugproj"));
        auto p = test::makeProject(64, 64, 1, 1);
        const QString host =
            QSysInfo::machineHostName().isEmpty() ? QStringLiteral("host") : QSysInfo::machineHostName();
        // A pid above the kernel's limit is no process; pid 1 always runs.
        qint64 pidMax = 0;
        {
            std::ifstream in("/proc/sys/kernel/pid_max");
            in >> pidMax;
        }
        QVERIFY(pidMax > 0);
        const QString prefix = file + QStringLiteral(".saving-") + host + QLatin1Char('-');
        const QString dead = prefix + QString::number(pidMax + 1) + QStringLiteral("-0123456789ab");
        QStringList leftBehind;
        leftBehind << dead << dead + QStringLiteral("-journal");
        QStringList kept;
        // Another project's temporaries whose names differ in case only are not this save's.
        const QString otherCase = dir.filePath(QStringLiteral("P.ugproj")) + QStringLiteral(".saving-") +
                                  host + QLatin1Char('-') + QString::number(pidMax + 1) +
                                  QStringLiteral("-0123456789ab");
        kept << prefix + QStringLiteral("1-0123456789ab") << file + QStringLiteral(".saving-0123456789ab")
             << otherCase;
        for (const QString& f : leftBehind + kept) {
            QFile out(f);
            QVERIFY2(out.open(QIODevice::WriteOnly), qPrintable(f));
            out.write("half a save");
        }
        QVERIFY(ProjectStore::save(*p, file).ok);
        for (const QString& f : leftBehind)
            QVERIFY2(!QFileInfo::exists(f), qPrintable(f));
        for (const QString& f : kept)
            QVERIFY2(QFileInfo::exists(f), qPrintable(f));
        QVERIFY(ProjectStore::validate(file).ok);
    }

    // SQLite's own English messages never reach the user alone: each failure names the file,
    // what was under way and what is wrong in a sentence of its own, SQLite's text kept as the
    // detail. Another program holding the file locked:
    void lockedFileIsAClearError()
    {
        const QString file = path("locked.ugproj");
        QFile::remove(file);
        auto p = test::makeProject(64, 64, 1, 1);
        QVERIFY(ProjectStore::save(*p, file).ok);
        sqlite3* other = nullptr;
        QCOMPARE(sqlite3_open(QFile::encodeName(file).constData(), &other), SQLITE_OK);
        auto closeOther = qScopeGuard([&] { sqlite3_close(other); });
        QCOMPARE(sqlite3_exec(other, "BEGIN EXCLUSIVE; UPDATE meta SET value = value WHERE key = 'fps';",
                              nullptr, nullptr, nullptr),
                 SQLITE_OK);
        const QString locked =
            QStringLiteral("another program is using the file and holds it locked; close the "
                           "project there and try again (SQLite: database is locked)");
        const auto saved = ProjectStore::save(*p, file);
        QVERIFY(!saved.ok);
        QCOMPARE(saved.error, file + QStringLiteral(": cannot save the project: ") + locked);
        std::unique_ptr<Project> q;
        const auto loaded = ProjectStore::load(file, q);
        QVERIFY(!loaded.ok);
        QCOMPARE(loaded.error, file + QStringLiteral(": cannot open the project: ") + locked);
        sqlite3_exec(other, "ROLLBACK", nullptr, nullptr, nullptr);
    }

    // Pages damaged behind an intact header: the file is named as damaged.
    void damagedDatabaseIsAClearError()
    {
        const QString file = path("damaged-pages.ugproj");
        QFile::remove(file);
        auto p = test::makeProject(64, 64, 1, 1);
        QVERIFY(ProjectStore::save(*p, file).ok);
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::ReadWrite));
            const qint64 pageSize = 32768; // as a save sets it
            QVERIFY(f.size() > pageSize);
            QVERIFY(f.seek(pageSize));
            QVERIFY(f.write(QByteArray(int(f.size() - pageSize), '\xa5')) == f.size() - pageSize);
        }
        std::unique_ptr<Project> q;
        const auto r = ProjectStore::load(file, q);
        QVERIFY(!r.ok);
        QCOMPARE(r.error, file + QStringLiteral(": cannot open the project: the file is damaged: it is not a "
                                                "readable project database (SQLite: database disk image is "
                                                "malformed)"));
    }

    // A file that may not be written (immutable: even root may not), saved into.
    void readOnlyFileIsAClearError()
    {
        const QString file = path("readonly.ugproj");
        QFile::remove(file);
        auto p = test::makeProject(64, 64, 1, 1);
        QVERIFY(ProjectStore::save(*p, file).ok);
        if (!setImmutable(file, true))
            QSKIP("this file system (or user) cannot make a file immutable");
        auto undo = qScopeGuard([&] { setImmutable(file, false); });
        p->setFrameMeta(firstShot(*p).id, firstShot(*p).frames[0].id, 2, false, {});
        const auto r = ProjectStore::save(*p, file);
        QVERIFY(!r.ok);
        QVERIFY2(
            r.error.startsWith(file + QStringLiteral(": cannot save the project: the file, or its folder, "
                                                     "may not be written to (SQLite: ")),
            qPrintable(r.error));
    }

    // The disk filling up under a save: a small file system of its own (which only root may
    // mount, as only root may make a file immutable above).
    void fullDiskIsAClearError()
    {
        const QString folder = path("small-disk");
        QVERIFY(QDir().mkpath(folder));
        if (::mount("tmpfs", QFile::encodeName(folder).constData(), "tmpfs", 0, "size=256k") != 0)
            QSKIP("this user cannot mount a small file system to fill");
        auto unmount = qScopeGuard([&] { ::umount(QFile::encodeName(folder).constData()); });
        const QString file = folder + QStringLiteral("/full.ugproj");
        auto p = test::makeProject(512, 512, 4, 2);
        const auto r = ProjectStore::save(*p, file);
        QVERIFY(!r.ok);
        QCOMPARE(r.error,
                 file + QStringLiteral(": cannot save the project: the disk is full (SQLite: database or "
                                       "disk is full)"));
        QVERIFY(!QFileInfo::exists(file));
        QCOMPARE(leftovers(file), QStringList());
    }

    // A write the system refuses otherwise (here beyond the process' file size limit) is a
    // failure to write the disk.
    void failedWriteIsAClearError()
    {
        const QString file = path("too-large.ugproj");
        QFile::remove(file);
        auto p = test::makeProject(256, 256, 4, 2);
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit old{};
        QCOMPARE(getrlimit(RLIMIT_FSIZE, &old), 0);
        rlimit small = old;
        small.rlim_cur = 100000;
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
        const auto r = ProjectStore::save(*p, file);
        setrlimit(RLIMIT_FSIZE, &old);
        QVERIFY(!r.ok);
        QCOMPARE(r.error,
                 file + QStringLiteral(": cannot save the project: reading or writing the disk failed (a "
                                       "failing disk, or a lost network share) (SQLite: disk I/O error)"));
        QVERIFY(!QFileInfo::exists(file));
        QCOMPARE(leftovers(file), QStringList());
    }

    // A damaged plane is named by where it is (shot, frame, layer, tile, channel), not only by
    // its hash: here one that only the third frame's second layer uses.
    void damagedPlaneNamesItsFrameAndLayer()
    {
        const QString file = path("damaged-plane.ugproj");
        QFile::remove(file);
        auto p = test::makeProject(128, 64, 3, 2, false);
        const Shot& shot = firstShot(*p);
        Layer top = shot.layers[1];
        top.name = QStringLiteral("Glaze");
        p->setLayer(shot.id, top);
        // Two planes in the whole file: frame 1's bottom layer's water in tile (0, 0), and the
        // one damaged below, frame 3's top layer's water in tile (1, 0).
        sim::CanvasState first = shot.frames[0].canvases[0];
        first.set(sim::Channel::Water, 3, 3, 0.5f);
        p->setCanvas(shot.id, shot.frames[0].id, shot.layers[0].id, first);
        sim::CanvasState c = shot.frames[2].canvases[1];
        c.set(sim::Channel::Water, 64 + 5, 7, 0.125f);
        p->setCanvas(shot.id, shot.frames[2].id, top.id, c);
        QVERIFY(ProjectStore::save(*p, file).ok);
        QCOMPARE(queryText(file, "SELECT count(*) FROM planes"), QStringLiteral("2"));
        // Its key: the first 16 bytes of the BLAKE2b-256 of its floats, as the format has it.
        const sim::PlanePtr& plane = c.grid().planePtr(1, int(sim::Channel::Water));
        QVERIFY(plane);
        const QByteArray key =
            QCryptographicHash::hash(
                QByteArrayView(reinterpret_cast<const char*>(plane->data()), sim::kPlaneBytes),
                QCryptographicHash::Blake2b_256)
                .left(16)
                .toHex();
        // The other plane's data under its key.
        const QByteArray sql = "UPDATE planes SET data = (SELECT data FROM planes WHERE hash != X'" + key +
                               "') WHERE hash = X'" + key + "'";
        execSql(file, sql.constData());
        std::unique_ptr<Project> q;
        const auto r = ProjectStore::load(file, q);
        QVERIFY(!r.ok);
        QCOMPARE(r.error,
                 file + QStringLiteral(": shot '%1', frame 3, layer 'Glaze', tile (1, 0), channel 'water': "
                                       "plane %2 is damaged (its content does not match its hash)")
                            .arg(shot.name, QString::fromLatin1(key.left(12))));
    }

    void badFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QDir dir(QStringLiteral(UG_TEST_DATA "/bad"));
        const auto files = dir.entryList({QStringLiteral("*.ugproj")}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 12);
        for (const QString& f : files) {
            QFile e(dir.filePath(QFileInfo(f).completeBaseName() + QStringLiteral(".expected")));
            QVERIFY2(e.open(QIODevice::ReadOnly), qPrintable(f));
            QTest::newRow(qPrintable(f)) << dir.filePath(f) << QString::fromUtf8(e.readAll()).trimmed();
        }
    }
    void badFiles()
    {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        // Work on a copy: opening may roll back journals, and the originals are read-only in CI.
        const QString copy = path("bad-copy.ugproj");
        QFile::remove(copy);
        QVERIFY(QFile::copy(file, copy));
        QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
        const auto v = ProjectStore::validate(copy);
        QVERIFY(!v.ok);
        QCOMPARE(v.error, QString(expected).replace(QStringLiteral("FILE"), copy));
        std::unique_ptr<Project> q;
        const auto l = ProjectStore::load(copy, q);
        QCOMPARE(l.error, v.error);
        QVERIFY(!q);
    }

    void autosaveWritesRecoveryForUntitled()
    {
        auto p = test::makeProject(64, 64, 2, 1, false);
        Autosaver saver;
        saver.setIntervalSeconds(0);
        saver.setProject(p.get());
        const Shot& s = firstShot(*p);
        p->undoStack()->push(new SetFrameMetaCommand(p.get(), s.id, s.frames[0].id, 2, true, {}));
        QSignalSpy saved(&saver, &Autosaver::saved);
        saver.saveNow();
        QVERIFY(saved.wait(10000));
        const QString rec = saver.recoveryPath();
        QVERIFY(rec.startsWith(Autosaver::recoveryDirectory()));
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(rec, q).ok);
        QVERIFY(test::sameDocument(*p, *q));
        // Held by this live session: not offered for recovery.
        QVERIFY(!Autosaver::recoverableFiles().contains(rec));
        saver.discardRecovery();
        QVERIFY(!QFileInfo::exists(rec));
    }

    void autosaveCancelledKeepsTheFile()
    {
        // A save that something supersedes (an explicit save, another project, closing) stops
        // at once: no half copy is left, the project's file is untouched, and neither saved()
        // nor failed() is emitted.
        auto p = test::makeProject(512, 512, 4, 2, true);
        const QString file = path("autosave-cancel.ugproj");
        QVERIFY(ProjectStore::save(*p, file).ok);
        p->setFilePath(file);
        p->undoStack()->setClean();
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        Autosaver saver;
        saver.setIntervalSeconds(0);
        saver.setProject(p.get());
        fillProject(*p, 11, 0.5); // every plane new: the save has some work to do
        const Shot& s = firstShot(*p);
        p->undoStack()->push(new SetFrameMetaCommand(p.get(), s.id, s.frames[1].id, 4, false, {}));
        QSignalSpy saved(&saver, &Autosaver::saved), failed(&saver, &Autosaver::failed);
        saver.saveNow();
        QVERIFY(saver.isSaving());
        saver.cancelAndWait();
        QVERIFY(!saver.isSaving());
        QTest::qWait(100); // the watcher's finished signal is delivered
        QCOMPARE(saved.count(), 0);
        QCOMPARE(failed.count(), 0);
        QVERIFY(p->isModified());
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.readAll() == before);
        f.close();
        QVERIFY(!QFileInfo::exists(saver.recoveryPath())); // a first save renames only when complete
        // The next autosave writes the copy as usual; the file still holds what it held.
        saver.saveNow();
        QVERIFY(saved.wait(20000));
        QVERIFY(p->isModified());
        std::unique_ptr<Project> q;
        QVERIFY(ProjectStore::load(saver.recoveryPath(), q).ok);
        QCOMPARE(firstShot(*q).frames[1].hold, 4);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.readAll() == before);
        f.close();
        saver.discardRecovery();
    }
};

QTEST_MAIN(TestStore)
#include "tst_store.moc"

// A child saving a large project is killed (SIGKILL) at random moments; every time, the file
// must open and equal either the save before the kill or the one in progress.
#include "CrashRevision.h"

#include <core/ProjectStore.h>

#include <QtTest>

#include <random>
#include <csignal>

using namespace ug;

class TestCrash : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void killedSavesLeaveAWholeFile()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("crash.ugproj"));
        std::mt19937 rng(20261212);
        std::uniform_int_distribution<int> wait(30, 900);
        int verified = -1; // revision the file is known to hold; -1: no file yet
        int kills = 0, midSave = 0, hotJournals = 0;
        std::map<int, std::unique_ptr<core::Project>> revisions;
        auto revision = [&](int k) -> const core::Project& {
            auto& p = revisions[k];
            if (!p)
                p = test::crashRevision(k);
            return *p;
        };
        for (int round = 0; round < 50; ++round) {
            QProcess child;
            child.setProcessChannelMode(QProcess::SeparateChannels);
            const int start = verified + 1;
            child.start(QStringLiteral(CRASH_SAVER), {file, QString::number(start)});
            QVERIFY(child.waitForStarted());
            QTest::qWait(wait(rng));
            ::kill(pid_t(child.processId()), SIGKILL);
            QVERIFY(child.waitForFinished());
            ++kills;
            int lastPrinted = -1;
            for (const QByteArray& line : child.readAllStandardOutput().split('\n'))
                if (line.startsWith("saved "))
                    lastPrinted = line.mid(6).toInt();
            const QByteArray err = child.readAllStandardError();
            QVERIFY2(err.isEmpty(), err.constData());
            // The committed state is the last reported save (or the earlier verified one),
            // or the save in flight, whose commit may have landed before its report.
            const int older = lastPrinted >= 0 ? lastPrinted : verified;
            const int newer = lastPrinted >= 0 ? lastPrinted + 1 : start;
            if (QFileInfo::exists(file + QStringLiteral("-journal")))
                ++hotJournals; // killed inside a transaction: the open below must roll it back
            if (!QFileInfo::exists(file)) {
                QCOMPARE(older, -1);
                continue;
            }
            std::unique_ptr<core::Project> got;
            const auto r = core::ProjectStore::load(file, got);
            QVERIFY2(r.ok, qPrintable(r.error));
            if (older >= 0 && test::sameDocument(*got, revision(older))) {
                verified = older;
                ++midSave;
            } else {
                QVERIFY2(test::sameDocument(*got, revision(newer)),
                         qPrintable(QStringLiteral("round %1: file is neither revision %2 nor %3").arg(round).arg(older).arg(newer)));
                verified = newer;
            }
            revisions.erase(revisions.begin(), revisions.lower_bound(verified));
        }
        qInfo("%d kills, %d inside a transaction; %d files held the last reported save, the rest the save in flight",
              kills, hotJournals, midSave);
        QVERIFY(verified > 5);
        QVERIFY(hotJournals > 0);
    }
};

QTEST_MAIN(TestCrash)
#include "tst_crash.moc"

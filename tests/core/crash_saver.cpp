// Child of tst_crash: saves revisions START, START+1, ... of a large project to FILE,
// printing "saved K" after each commit, until it is killed.
#include "CrashRevision.h"

#include <core/ProjectStore.h>

#include <QCoreApplication>

#include <cstdio>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (argc != 3) {
        std::fprintf(stderr, "usage: crash_saver FILE START\n");
        return 2;
    }
    const QString file = QString::fromLocal8Bit(argv[1]);
    for (int k = std::atoi(argv[2]);; ++k) {
        auto p = ug::test::crashRevision(k);
        const auto r = ug::core::ProjectStore::save(*p, file);
        if (!r.ok) {
            std::fprintf(stderr, "save failed: %s\n", qPrintable(r.error));
            return 1;
        }
        std::printf("saved %d\n", k);
        std::fflush(stdout);
    }
}

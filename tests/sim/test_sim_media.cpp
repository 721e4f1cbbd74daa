#include <QtTest/QtTest>
class Tmedia : public QObject { Q_OBJECT };
QTEST_GUILESS_MAIN(Tmedia)
#include "test_sim_media.moc"

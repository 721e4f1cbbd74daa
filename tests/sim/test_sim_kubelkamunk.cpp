#include <QtTest/QtTest>
class Tkubelkamunk : public QObject { Q_OBJECT };
QTEST_GUILESS_MAIN(Tkubelkamunk)
#include "test_sim_kubelkamunk.moc"

#include <QtTest/QtTest>
class Ttransport : public QObject { Q_OBJECT };
QTEST_GUILESS_MAIN(Ttransport)
#include "test_sim_transport.moc"

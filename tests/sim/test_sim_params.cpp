#include <QtTest/QtTest>
class Tparams : public QObject { Q_OBJECT };
QTEST_GUILESS_MAIN(Tparams)
#include "test_sim_params.moc"

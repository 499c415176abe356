// SelectionModel without a window: each setter signals a change once and only a change, a
// view that reports its own pick again while it is updated cannot start a second round, and
// reannounceLevel tells the views again (dropping a level the new data does not have).
#include <QSignalSpy>
#include <QtTest>

#include "main/selection_model.hpp"

using namespace gp::ui;

// A view as the charts are: a setter, and a pick signal that it also emits when the level is
// set from code (as a combo box or a table row does).
class FakeView : public QObject {
    Q_OBJECT
public:
    int shown = -99;
    int calls = 0;
    int echo = -99;   // >= -1: emits this pick from inside the setter
    void setHighlightedLevel(int level) {
        shown = level;
        ++calls;
        if (echo >= -1) emit picked(echo);
    }
signals:
    void picked(int level);
};

class TestSelectionModel : public QObject {
    Q_OBJECT
private slots:
    void setsAndSignalsOnlyChanges() {
        SelectionModel m;
        QSignalSpy ds(&m, &SelectionModel::datasetChanged), ax(&m, &SelectionModel::axisChanged),
            lv(&m, &SelectionModel::levelChanged);
        QCOMPARE(m.dataset(), 0);
        QCOMPARE(m.axis(), 0);
        QCOMPARE(m.level(), -1);
        m.setDataset(3);
        m.setDataset(3);
        m.setAxis(2);
        m.setAxis(2);
        m.setLevel(4);
        m.setLevel(4);
        QCOMPARE(ds.count(), 1);
        QCOMPARE(ds.at(0).at(0).toInt(), 3);
        QCOMPARE(ax.count(), 1);
        QCOMPARE(ax.at(0).at(0).toInt(), 2);
        QCOMPARE(lv.count(), 1);
        QCOMPARE(lv.at(0).at(0).toInt(), 4);
        m.setLevel(-1);
        QCOMPARE(lv.count(), 2);
        QCOMPARE(m.level(), -1);
        // A new dataset keeps the level: the views drop it when the new data lacks it.
        m.setDataset(5);
        QCOMPARE(m.level(), -1);
    }

    void viewsFollowAndPick() {
        SelectionModel m;
        FakeView a, b;
        m.connectView(&a, &FakeView::picked, &FakeView::setHighlightedLevel);
        m.connectView(&b, &FakeView::picked, &FakeView::setHighlightedLevel);
        QSignalSpy lv(&m, &SelectionModel::levelChanged);
        emit a.picked(2);   // a click in one view reaches every view
        QCOMPARE(m.level(), 2);
        QCOMPARE(a.shown, 2);
        QCOMPARE(b.shown, 2);
        QCOMPARE(lv.count(), 1);
    }

    void echoWhileAnnouncingIsIgnored() {
        SelectionModel m;
        FakeView a, b;
        a.echo = 7;   // a view that reports a different level while being set
        m.connectView(&a, &FakeView::picked, &FakeView::setHighlightedLevel);
        m.connectView(&b, &FakeView::picked, &FakeView::setHighlightedLevel);
        m.setLevel(3);
        QCOMPARE(m.level(), 3);
        QCOMPARE(a.calls, 1);
        QCOMPARE(b.shown, 3);
        QCOMPARE(b.calls, 1);
    }

    void reannounceLevel() {
        SelectionModel m;
        FakeView v;
        m.connectView(&v, &FakeView::picked, &FakeView::setHighlightedLevel);
        m.setLevel(5);
        QCOMPARE(v.calls, 1);
        m.reannounceLevel();   // unchanged level, new data: told again
        QCOMPARE(v.calls, 2);
        QCOMPARE(v.shown, 5);
        m.reannounceLevel(6);   // the data has levels 0..5: kept
        QCOMPARE(m.level(), 5);
        m.reannounceLevel(5);   // levels 0..4 only: dropped
        QCOMPARE(m.level(), -1);
        QCOMPARE(v.shown, -1);
        QCOMPARE(v.calls, 4);
    }
};

QTEST_GUILESS_MAIN(TestSelectionModel)
#include "tst_selection_model.moc"

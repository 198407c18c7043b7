// The local-minima tree: the model passes QAbstractItemModelTester while the
// worker thread adds minima, and the view selects by mouse and keys and
// asks for an expansion on Enter and double-click.
#include <QtTest>

#include <QFont>

#include <QAbstractItemModelTester>
#include <QHeaderView>
#include <QSignalSpy>
#include <QUndoStack>

#include "ExplorerWorker.h"
#include "HideMinimumCommand.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "TestUtil.h"
#include "bundle/FiberBundle.h"

using namespace mex;

namespace {
MinimumRecord record(int id, int parent, int level, double cost) {
    MinimumRecord r;
    r.id = id;
    r.parent = parent;
    r.level = level;
    r.dof = level + 1;
    r.cost = cost;
    r.timeFound = 0.1 * id;
    r.path = {{0.0}, {1.0}};
    return r;
}
}  // namespace

class TestMinimaTree : public QObject {
    Q_OBJECT
  private slots:
    void aMinimumTakenOutLeavesItsRowAndItsSiblingsMoveUp() {
        // A minimum reported as found whose path then met a sibling's class
        // (ExpansionResult::joined): its row goes, its id stays taken.
        MinimaTreeModel model;
        QAbstractItemModelTester tester(&model,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        model.reset("root");
        for (int id = 1; id <= 3; ++id)
            QVERIFY(model.addMinimum(record(id, 0, 0, 2.0 + id)));
        QVERIFY(model.addMinimum(record(4, 3, 1, 5.0)));
        QVERIFY(!model.takeOut(3, 1));  // it has a child
        QVERIFY(!model.takeOut(4, 1));  // not a sibling
        QVERIFY(model.takeOut(1, 2));
        QVERIFY(!model.hasNode(1));
        QVERIFY(!model.takeOut(1, 2));  // taken out already
        const QModelIndex root = model.index(0, 0);
        QCOMPARE(model.rowCount(root), 2);
        QCOMPARE(model.idOf(model.index(0, 0, root)), 2);
        // Named by row, as the explorer's tree prints them.
        QCOMPARE(model.name(2), QString("p0"));
        QCOMPARE(model.name(3), QString("p1"));
        QCOMPARE(model.name(4), QString("p1.0"));
        QCOMPARE(model.minimaCount(), 3);
        QCOMPARE(model.nodeCount(), 5);
        QCOMPARE(model.record(1).joined, 2);
        // Ids run on; a session's record taken out fills its slot, no row.
        MinimumRecord gone = record(5, 0, 0, 9.0);
        gone.joined = 2;
        QVERIFY(model.addMinimum(gone));
        QCOMPARE(model.rowCount(root), 2);
        QVERIFY(model.addMinimum(record(6, 0, 0, 7.0)));
        QCOMPARE(model.name(6), QString("p2"));
    }

    void namesRowsAndColumns() {
        MinimaTreeModel model;
        QAbstractItemModelTester tester(&model,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        QCOMPARE(model.rowCount(), 0);
        model.reset("root");
        QCOMPARE(model.rowCount(), 1);
        QVERIFY(model.addMinimum(record(1, 0, 0, 2.5)));
        QVERIFY(model.addMinimum(record(2, 0, 0, 3.0)));
        QVERIFY(model.addMinimum(record(3, 2, 1, 4.0)));
        QVERIFY(!model.addMinimum(record(5, 0, 0, 1.0)));  // not the next id
        QVERIFY(!model.addMinimum(record(4, 9, 0, 1.0)));  // unknown parent
        const QModelIndex root = model.index(0, 0);
        QCOMPARE(model.rowCount(root), 2);
        QCOMPARE(model.data(model.index(1, 0, root)).toString(), QString("p1"));
        const QModelIndex p1 = model.index(1, 0, root);
        QCOMPARE(model.data(model.index(0, 0, p1)).toString(), QString("p1.0"));
        QCOMPARE(model.data(model.index(0, MinimaTreeModel::LevelColumn, p1)).toString(),
                 QString("2 (2 dof)"));
        QCOMPARE(model.data(model.index(0, MinimaTreeModel::CostColumn, root)).toString(),
                 QString("2.500"));
        // Headers say what cost and time mean.
        QVERIFY(model.headerData(MinimaTreeModel::CostColumn, Qt::Horizontal, Qt::ToolTipRole)
                    .toString()
                    .contains("not across levels"));
        QVERIFY(model.headerData(MinimaTreeModel::FoundColumn, Qt::Horizontal, Qt::ToolTipRole)
                    .toString()
                    .contains("since this tree was started"));
        QCOMPARE(model.idOf(model.index(0, 0, p1)), 3);
        QCOMPARE(model.parent(model.indexOf(3)), p1);

        // The node being expanded is bold and says so; -1 marks none.
        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        model.setExpanding(2);
        QCOMPARE(model.expanding(), 2);
        QVERIFY(!changed.isEmpty());
        QVERIFY(model.data(model.indexOf(2), Qt::FontRole).value<QFont>().bold());
        QCOMPARE(model.data(model.indexOf(2, MinimaTreeModel::LevelColumn)).toString(),
                 QString("expanding…"));
        QVERIFY(!model.data(model.indexOf(1), Qt::FontRole).isValid());
        model.setExpanding(-1);
        QCOMPARE(model.expanding(), -1);
        QVERIFY(!model.data(model.indexOf(2), Qt::FontRole).isValid());
        QCOMPARE(model.data(model.indexOf(2, MinimaTreeModel::LevelColumn)).toString(),
                 QString("1 (1 dof)"));
    }

    void testerHoldsWhileTheWorkerAddsMinima() {
        Diagnostics d;
        auto scene = std::make_shared<const Scene>(
            loadScene(test::sourcePath("scenes/crossing_disks.yaml"), d));
        auto bundle = FiberBundle::build(*scene, scene->bundles.front(), d);
        QVERIFY(bundle);
        MinimaTreeModel model;
        QAbstractItemModelTester tester(&model,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        model.reset("root");
        ExplorerWorker worker;
        connect(&worker, &ExplorerWorker::minimumFound, &model, &MinimaTreeModel::addMinimum);
        QSignalSpy inserted(&model, &QAbstractItemModel::rowsInserted);
        QSignalSpy finished(&worker, &ExplorerWorker::finished);
        worker.setExplorer(scene, bundle, scene->params);
        QVERIFY(worker.expand(0, scene->params));
        QVERIFY(finished.wait(60000));
        QVERIFY2(model.rowCount(model.index(0, 0)) >= 2,
                 qPrintable(QString::number(model.rowCount(model.index(0, 0)))));
        QCOMPARE(inserted.count(), model.nodeCount() - 1);
        // Every row the model shows came from the worker's thread with a real path.
        for (int id = 1; id < model.nodeCount(); ++id) {
            QCOMPARE(model.record(id).level, 0);
            QVERIFY(model.record(id).path.size() >= 2);
        }
    }

    void mouseAndKeysSelectAndEnterExpands() {
        MinimaTreeModel model;
        model.reset("root");
        model.addMinimum(record(1, 0, 0, 1.0));
        model.addMinimum(record(2, 0, 0, 2.0));
        model.addMinimum(record(3, 1, 1, 3.0));
        MinimaTreeView view;
        view.setMinimaModel(&model);
        view.resize(400, 300);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.expandAll();
        QSignalSpy selected(&view, &MinimaTreeView::selectedChanged);
        QSignalSpy expand(&view, &MinimaTreeView::expandRequested);

        const QRect p1 = view.visualRect(view.viewIndexOf(2));
        QVERIFY(p1.isValid());
        QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, p1.center());
        QCOMPARE(view.selectedId(), 2);
        QCOMPARE(selected.last().at(0).toInt(), 2);

        view.setFocus();
        QTest::keyClick(&view, Qt::Key_Up);  // p0.0 is shown above p1
        QCOMPARE(view.selectedId(), 3);
        QTest::keyClick(&view, Qt::Key_Left);  // to the parent, as in a file browser
        QCOMPARE(view.selectedId(), 1);
        QTest::keyClick(&view, Qt::Key_Left);  // collapses p0
        QVERIFY(!view.isExpanded(view.viewIndexOf(1)));
        QTest::keyClick(&view, Qt::Key_Down);
        QCOMPARE(view.selectedId(), 2);
        QCOMPARE(expand.count(), 0);
        QTest::keyClick(&view, Qt::Key_Return);
        QCOMPARE(expand.count(), 1);
        QCOMPARE(expand.last().at(0).toInt(), 2);
        // A real double-click starts with a press: the view only reports a
        // double-click on the item the press was on.
        const QPoint rootAt = view.visualRect(view.viewIndexOf(0)).center();
        QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, rootAt);
        QTest::mouseDClick(view.viewport(), Qt::LeftButton, {}, rootAt);
        QCOMPARE(expand.count(), 2);
        QCOMPARE(expand.last().at(0).toInt(), 0);
    }

    // Headers sort siblings (by the order found, level, cost, time); hiding
    // takes a minimum and its subtree out of the view, undoably, and Delete
    // asks for it.
    void headersSortAndHiddenRowsLeaveTheView() {
        MinimaTreeModel model;
        model.reset("root");
        model.addMinimum(record(1, 0, 0, 3.0));
        model.addMinimum(record(2, 0, 0, 1.0));
        model.addMinimum(record(3, 0, 0, 2.0));
        model.addMinimum(record(4, 1, 1, 5.0));
        MinimaTreeView view;
        view.setMinimaModel(&model);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.expandAll();
        const auto order = [&view] {
            QList<int> ids;
            const QModelIndex root = view.model()->index(0, 0);
            for (int r = 0; r < view.model()->rowCount(root); ++r)
                ids << view.model()->index(r, 0, root).data(MinimaTreeModel::NodeIdRole).toInt();
            return ids;
        };
        QCOMPARE(order(), (QList<int>{1, 2, 3}));  // as found
        QVERIFY(view.isSortingEnabled());
        QTest::mouseClick(
            view.header()->viewport(), Qt::LeftButton, {},
            QPoint(view.header()->sectionViewportPosition(MinimaTreeModel::CostColumn) + 5,
                   view.header()->height() / 2));
        QCOMPARE(order(), (QList<int>{2, 3, 1}));  // cheapest first
        view.sortByColumn(MinimaTreeModel::NameColumn, Qt::AscendingOrder);
        QCOMPARE(order(), (QList<int>{1, 2, 3}));

        QSignalSpy hide(&view, &MinimaTreeView::hideRequested);
        view.selectId(1);
        view.setFocus();
        QTest::keyClick(&view, Qt::Key_Delete);
        QCOMPARE(hide.count(), 1);
        QCOMPARE(hide.last().at(0).toInt(), 1);
        QUndoStack undo;
        undo.push(new HideMinimumCommand(&model, 1));
        QVERIFY(model.isHidden(1));
        QVERIFY(model.isHiddenOrUnderHidden(4));
        QCOMPARE(order(), (QList<int>{2, 3}));
        QVERIFY(!view.viewIndexOf(4).isValid());  // its subtree went with it
        QVERIFY(view.selectedId() != 1);
        QCOMPARE(model.nodeCount(), 5);  // hidden, not forgotten
        undo.undo();
        QCOMPARE(order(), (QList<int>{1, 2, 3}));
        QVERIFY(view.viewIndexOf(4).isValid());
        model.setHidden(0, true);  // the root stays
        QCOMPARE(view.model()->rowCount(), 1);
    }
};

QTEST_MAIN(TestMinimaTree)
#include "test_minima_tree.moc"

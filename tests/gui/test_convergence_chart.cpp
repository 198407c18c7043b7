// The convergence dock without a display: curves follow the expansions
// (one per expansion, starting where the last ended, minima counted and the
// best cost kept), and the painted chart shows each level in its colour.
#include <QtTest>

#include <QImage>

#include "ConvergenceChart.h"
#include "ConvergencePlot.h"
#include "PixelProbe.h"

using namespace mex;

class TestConvergenceChart : public QObject {
    Q_OBJECT
  private slots:
    void curvesFollowExpansions() {
        ConvergenceChart chart;
        QVERIFY(chart.curves().empty());
        chart.addMinimum(1.0);  // nothing running: ignored
        QVERIFY(chart.curves().empty());

        chart.beginExpansion(0, 2);
        QVERIFY(chart.isRunning());
        chart.setElapsed(0.5);
        chart.addMinimum(3.0);
        chart.addMinimum(2.5);
        chart.addMinimum(2.8);  // not cheaper: the best cost stays
        chart.endExpansion(2.0);
        QVERIFY(!chart.isRunning());
        QCOMPARE(int(chart.curves().size()), 1);
        // Copies: the next expansion may move the curves.
        const ConvergenceCurve a = chart.curves()[0];
        QCOMPARE(a.label, QString("level 1 (2 dof)"));
        QCOMPARE(a.colorIndex, 0);
        QCOMPARE(a.start, 0.0);
        QVERIFY(a.end >= 2.0);
        QCOMPARE(int(a.minima.size()), 3);
        QCOMPARE(a.minima.back().second, 3);
        for (size_t i = 1; i < a.minima.size(); ++i)
            QVERIFY(a.minima[i].first >= a.minima[i - 1].first);
        QVERIFY(a.minima.front().first >= 0.5);  // never before the progress seen
        QCOMPARE(int(a.cost.size()), 2);
        QCOMPARE(a.cost.back().second, 2.5);

        // The next expansion starts where the first ended, on its own level.
        chart.beginExpansion(1, 4);
        chart.addMinimum(4.0);
        chart.endExpansion(1.0);
        const ConvergenceCurve b = chart.curves()[1];
        QCOMPARE(b.start, a.end);
        QCOMPARE(b.colorIndex, 1);
        QCOMPARE(b.minima.back().second, 1);
        QCOMPARE(chart.explorationTime(), b.end);
        QVERIFY(chart.explorationTime() >= a.end + 1.0);

        chart.clear();
        QVERIFY(chart.curves().empty());
        QCOMPARE(chart.explorationTime(), 0.0);
    }

    void paintsEachLevelInItsColour() {
        ConvergenceChart chart;
        chart.resize(600, 360);
        const QImage empty = chart.grab().toImage();
        QCOMPARE(test::countAll(empty, test::closeTo(convergenceColor(0))), 0);

        chart.beginExpansion(0, 2);
        chart.setElapsed(0.2);
        chart.addMinimum(2.0);
        chart.endExpansion(0.4);
        chart.beginExpansion(1, 4);
        chart.setElapsed(0.3);
        chart.addMinimum(3.0);
        chart.addMinimum(2.9);
        chart.endExpansion(0.6);
        const QImage image = chart.grab().toImage();
        QVERIFY(test::countAll(image, test::closeTo(convergenceColor(0))) > 40);
        QVERIFY(test::countAll(image, test::closeTo(convergenceColor(1))) > 40);
        QCOMPARE(test::countAll(image, test::closeTo(convergenceColor(2))), 0);
    }

    void restoresTheCurvesOfASavedTree() {
        // Root 0 expanded (minima 1, 2 at 0.5 s and 0.2 s), then minimum 2
        // expanded (minimum 3 at 1.4 s): two curves, in that order, each
        // minimum at its time, best costs falling; the root has none.
        auto record = [](int id, int parent, int level, double cost, double t) {
            MinimumRecord r;
            r.id = id;
            r.parent = parent;
            r.level = level;
            r.dof = 2 * (level + 1);
            r.cost = cost;
            r.timeFound = t;
            return r;
        };
        ConvergenceChart chart;
        chart.beginExpansion(3, 8);  // replaced
        chart.restore({record(0, -1, -1, 0, 0), record(1, 0, 0, 2.5, 0.5),
                       record(2, 0, 0, 2.0, 0.2), record(3, 2, 1, 4.0, 1.4)});
        QVERIFY(!chart.isRunning());
        const auto& c = chart.curves();
        QCOMPARE(int(c.size()), 2);
        QCOMPARE(c[0].label, QString("level 1 (2 dof)"));
        QCOMPARE(c[1].colorIndex, 1);
        QCOMPARE(c[0].minima, (std::vector<std::pair<double, int>>{{0.2, 1}, {0.5, 2}}));
        QCOMPARE(c[0].cost, (std::vector<std::pair<double, double>>{{0.2, 2.0}}));
        QCOMPARE(c[1].start, 0.5);
        QCOMPARE(c[1].minima, (std::vector<std::pair<double, int>>{{1.4, 1}}));
        QCOMPARE(chart.explorationTime(), 1.4);
        chart.restore({record(0, -1, -1, 0, 0)});
        QVERIFY(chart.curves().empty());
    }

    // #16: in a flat dock the best-cost labels were drawn on top of each
    // other (four ticks whatever the panel's height) and the first time
    // label on the lowest cost label. Every size the dock can take, from its
    // minimum up, and a wide flat strip: no two tick labels touch, and each
    // lies inside the chart.
    void tickLabelsNeverOverlap() {
        ConvergenceCurve a;
        a.label = "level 1 (2 dof)";
        a.end = 37.3;
        ConvergenceCurve b = a;
        b.label = "level 2 (6 dof)";
        b.colorIndex = 1;
        for (int i = 1; i <= 21; ++i) {
            a.minima.emplace_back(0.3 * i, i);
            b.minima.emplace_back(17.0 + 0.9 * i, i);
            b.cost.emplace_back(17.0 + 0.9 * i, 2.6 - 0.037 * i);
        }
        a.cost = {{0.3, 1835.25}, {2.0, 1.8}};  // a wide label as well as a narrow one
        const std::vector<ConvergenceCurve> curves{a, b};
        for (const QSize size : {QSize(240, 160), QSize(260, 200), QSize(320, 180), QSize(520, 300),
                                 QSize(900, 170), QSize(1200, 700)}) {
            QImage image(size, QImage::Format_RGB32);
            image.fill(Qt::white);
            std::vector<QRectF> boxes;
            {
                QPainter p(&image);
                paintConvergence(p, QRectF(QPointF(0, 0), QSizeF(size)), QString(), curves, &boxes);
            }
            const QString at = QString("%1x%2").arg(size.width()).arg(size.height());
            QVERIFY2(boxes.size() >= 6, qPrintable(at));  // each axis keeps labels
            for (size_t i = 0; i < boxes.size(); ++i) {
                QVERIFY2(QRectF(QPointF(0, 0), QSizeF(size)).contains(boxes[i]), qPrintable(at));
                for (size_t j = i + 1; j < boxes.size(); ++j)
                    QVERIFY2(
                        !boxes[i].adjusted(0.5, 0.5, -0.5, -0.5).intersects(boxes[j]),
                        qPrintable(QString("%1: labels %2 and %3 overlap").arg(at).arg(i).arg(j)));
            }
        }
    }

    void writesPng() {
        QTemporaryDir dir;
        ConvergenceCurve c;
        c.label = "level 1";
        c.end = 2.0;
        c.minima = {{0.5, 1}, {1.5, 2}};
        c.cost = {{0.5, 3.0}, {1.5, 2.0}};
        ConvergenceCurve base = c;
        base.label = "baseline";
        base.baseline = true;
        base.colorIndex = 3;
        QString error;
        const QString file = dir.filePath("chart.png");
        QVERIFY(writeConvergencePng(file, "title", {c, base}, QSize(640, 360), &error));
        const QImage png(file);
        QCOMPARE(png.size(), QSize(640, 360));
        QVERIFY(test::countAll(png, test::closeTo(convergenceColor(0))) > 40);
        QVERIFY(test::countAll(png, test::closeTo(convergenceColor(3))) > 20);
        QVERIFY(!writeConvergencePng(dir.filePath("no/such/dir/chart.png"), "t", {c}, QSize(64, 64),
                                     &error));
        QVERIFY(error.contains("no/such/dir/chart.png"));
    }
};

QTEST_MAIN(TestConvergenceChart)
#include "test_convergence_chart.moc"

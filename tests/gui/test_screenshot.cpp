// The real executable: `motion-explorer --screenshot`, --help and --version,
// and how it fails.
#include <QtTest>

#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>

#include "TimeScale.h"

class TestScreenshot : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir dir_;

    struct Result {
        int code = -1;
        QString out, err;
    };
    Result run(const QStringList& args) {
        QProcess p;
        p.start(QStringLiteral(MEX_GUI_EXE), args);
        Result r;
        if (!p.waitForFinished(mex::test::hangGuardMs(60000))) {
            p.kill();
            p.waitForFinished();
            r.err = QStringLiteral("timed out");
            return r;
        }
        r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
        r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
        r.err = QString::fromLocal8Bit(p.readAllStandardError());
        return r;
    }

  private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void writesPngOfRequestedSize() {
        const QString out = dir_.filePath("default.png");
        const Result r =
            run({"--screenshot", out, "--size", "400x300", MEX_SOURCE_DIR "/scenes/default.yaml"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFileInfo::exists(out));
        QImage img(out);
        QVERIFY(!img.isNull());
        QCOMPARE(img.size(), QSize(400, 300));
        // A real picture, not one flat colour: many colours, none covering all.
        QHash<QRgb, int> histogram;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x)
                ++histogram[img.pixel(x, y)];
        QVERIFY2(histogram.size() > 50, qPrintable(QString::number(histogram.size())));
        int largest = 0;
        for (int n : histogram)
            largest = std::max(largest, n);
        QVERIFY(largest < img.width() * img.height() * 9 / 10);
    }

    void expandDrawsTheMinimumReached() {
        const QString plain = dir_.filePath("plain.png"), expanded = dir_.filePath("expanded.png");
        const QString scene = MEX_SOURCE_DIR "/scenes/crossing_disks.yaml";
        Result r = run({"--screenshot", plain, "--size", "480x320", scene});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = run({"--screenshot", expanded, "--size", "480x320", "--expand", "1", scene});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("2 children"), qPrintable(r.err));
        auto purple = [](const QImage& img) {
            int n = 0;
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x) {
                    const QRgb c = img.pixel(x, y);
                    n += qBlue(c) > qGreen(c) + 60 && qRed(c) > qGreen(c) + 40;
                }
            return n;
        };
        QCOMPARE(purple(QImage(plain)), 0);
        QVERIFY(purple(QImage(expanded)) > 50);

        r = run({"--screenshot", expanded, "--expand", "0/7", scene});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("has no child"), qPrintable(r.err));
        r = run({"--screenshot", expanded, "--expand", "x", scene});
        QCOMPARE(r.code, 1);
    }

    void defaultSceneWhenNoneGiven() {
        const QString out = dir_.filePath("implicit.png");
        const Result r = run({"--screenshot", out, "--size", "64x48"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(QImage(out).size(), QSize(64, 48));
    }

    void badSceneFailsWithMessages() {
        const QString scene = dir_.filePath("bad.yaml");
        QFile f(scene);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            "name: Bad\nrobots:\n  - name: r\n    shape: {type: blob, radius: 0.1}\n    space: R2\n"
            "    start: [0, 0]\n    goal: [0.5, 0]\n");
        f.close();
        const QString out = dir_.filePath("bad.png");
        const Result r = run({"--screenshot", out, scene});
        QVERIFY(r.code != 0);
        QVERIFY(!QFileInfo::exists(out));
        QVERIFY2(QRegularExpression("bad\\.yaml:4:\\d+: error: ").match(r.err).hasMatch(),
                 qPrintable(r.err));

        const Result missing = run({"--screenshot", out, dir_.filePath("nothing.yaml")});
        QVERIFY(missing.code != 0);
        QVERIFY(missing.err.contains("error"));
    }

    void badSizeIsRefused() {
        const QString out = dir_.filePath("size.png");
        const Result r =
            run({"--screenshot", out, "--size", "big", MEX_SOURCE_DIR "/scenes/default.yaml"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--size"));
        QVERIFY(!QFileInfo::exists(out));
    }

    void helpAndVersion() {
        const Result v = run({"--version"});
        QCOMPARE(v.code, 0);
        QCOMPARE(v.out.trimmed(), QStringLiteral("motion-explorer " MEX_VERSION));
        const Result h = run({"--help"});
        QCOMPARE(h.code, 0);
        QVERIFY(h.out.contains("--screenshot"));
        const Result bad = run({"--no-such-option"});
        QCOMPARE(bad.code, 2);
    }
};

QTEST_GUILESS_MAIN(TestScreenshot)
#include "test_screenshot.moc"

// The real executable: `motion-explorer --screenshot` and `--video`, --help
// and --version, and how they fail.
#include <QtTest>

#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>

#include "TimeScale.h"
#include "VideoFrames.h"

namespace {

/// Disk 1's lit orange (its ghosts are paler, but video codecs blur colours).
bool orange(const QColor& c) {
    return c.red() > 170 && c.green() > 90 && c.green() < 155 && c.blue() < 70;
}

/// Mean column of the pixels orange in \p now and not in \p before: where
/// disk 1 went (its ghosts, which do not move, cancel out); -1 if too few.
double orangeColumn(const QImage& before, const QImage& now) {
    double sum = 0;
    int count = 0;
    for (int y = 0; y < now.height(); ++y)
        for (int x = 0; x < now.width(); ++x)
            if (orange(now.pixelColor(x, y)) && !orange(before.pixelColor(x, y))) {
                sum += x;
                ++count;
            }
    return count > 20 ? sum / count : -1.0;
}

}  // namespace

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

    void compareDrawsTheSiblingsInTheirColour() {
        // --compare 1 beside --expand 0: the second minimum's robots, tinted
        // in the first compare colour, join the picture; without it, or with
        // a sibling that does not exist, they do not.
        const QString scene = MEX_SOURCE_DIR "/scenes/crossing_disks.yaml";
        const QString alone = dir_.filePath("alone.png"), both = dir_.filePath("both.png");
        Result r = run({"--screenshot", alone, "--size", "480x320", "--expand", "0", scene});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = run(
            {"--screenshot", both, "--size", "480x320", "--expand", "0", "--compare", "1", scene});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        auto pink = [](const QImage& img) {  // compareColor(0), (1, 0.1, 0.45), over the floor
            int n = 0;
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x) {
                    const QRgb c = img.pixel(x, y);
                    n += qRed(c) > qBlue(c) + 15 && qBlue(c) > qGreen(c) + 20 &&
                         qRed(c) > qGreen(c) + 50;
                }
            return n;
        };
        const int before = pink(QImage(alone)), after = pink(QImage(both));
        QVERIFY2(after > before + 300, qPrintable(QString("%1 -> %2").arg(before).arg(after)));
        r = run({"--screenshot", both, "--expand", "0", "--compare", "5", scene});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("--compare 5") && r.err.contains("0 to 1"), qPrintable(r.err));
        r = run({"--screenshot", both, "--expand", "0", "--compare", "0", scene});
        QCOMPARE(r.code, 1);  // itself
        r = run({"--screenshot", both, "--compare", "1", scene});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--expand"), qPrintable(r.err));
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

    void videoPlaysTheMinimum_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("codec");
        QTest::newRow("mp4") << "disks.mp4"
                             << "h264";
        QTest::newRow("gif") << "disks.gif"
                             << "gif";
    }

    void videoPlaysTheMinimum() {
        // The crossing disks' first minimum: disk 1 (orange) crosses the
        // picture from left to right, start to goal, frame by frame.
        QFETCH(QString, name);
        QFETCH(QString, codec);
        const QString out = dir_.filePath(name);
        const Result r = run({"--video", out, "--size", "320x240", "--fps", "10", "--expand", "0",
                              MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const mex::test::VideoFrames v = mex::test::readVideo(out);
        QVERIFY2(v.error.isEmpty(), qPrintable(v.error));
        QCOMPARE(v.codec, codec);
        QVERIFY(v.frames.size() >= 10);
        QCOMPARE(v.frames.front().size(), QSize(320, 240));
        const QImage& start = v.frames.front();
        const QImage& end = v.frames.back();
        const double first = orangeColumn(end, start);  // where it was and is no more
        const double middle = orangeColumn(start, v.frames[v.frames.size() / 2]);
        const double last = orangeColumn(start, end);
        QVERIFY2(first >= 0 && middle >= 0 && last >= 0,
                 qPrintable(QString("%1 %2 %3").arg(first).arg(middle).arg(last)));
        QVERIFY2(first < middle && middle < last,
                 qPrintable(QString("%1 %2 %3").arg(first).arg(middle).arg(last)));
        QVERIFY(last - first > 320 / 4);
    }

    void videoRefusesWhatItCannotDo() {
        const QString scene = MEX_SOURCE_DIR "/scenes/crossing_disks.yaml";
        // No minimum to play.
        Result r = run({"--video", dir_.filePath("a.mp4"), scene});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--expand"));
        r = run({"--video", dir_.filePath("a.mp4"), "--expand", "", scene});
        QVERIFY(r.code != 0);
        // A format it does not write, a bad frame rate, two outputs.
        r = run({"--video", dir_.filePath("a.avi"), "--expand", "0", scene});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("a.avi") && r.err.contains(".mp4 or .gif"), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(dir_.filePath("a.avi")));
        r = run({"--video", dir_.filePath("a.mp4"), "--fps", "0", "--expand", "0", scene});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--fps"));
        r = run({"--video", dir_.filePath("a.mp4"), "--screenshot", dir_.filePath("a.png"),
                 "--expand", "0", scene});
        QCOMPARE(r.code, 2);
        QVERIFY(!QFileInfo::exists(dir_.filePath("a.mp4")));
    }

    void helpAndVersion() {
        const Result v = run({"--version"});
        QCOMPARE(v.code, 0);
        QCOMPARE(v.out.trimmed(), QStringLiteral("motion-explorer " MEX_VERSION));
        const Result h = run({"--help"});
        QCOMPARE(h.code, 0);
        QVERIFY(h.out.contains("--screenshot"));
        QVERIFY(h.out.contains("--video"));
        const Result bad = run({"--no-such-option"});
        QCOMPARE(bad.code, 2);
    }
};

QTEST_GUILESS_MAIN(TestScreenshot)
#include "test_screenshot.moc"

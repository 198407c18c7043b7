// The video encoder (video/VideoEncoder) against FFmpeg's own decoders:
// what it writes must read back as the frames it was given.
#include <QTemporaryDir>
#include <QtTest>

#include <QFile>

#include "VideoEncoder.h"
#include "VideoFrames.h"

using namespace mex;

namespace {

/// A white frame with a red 12x12 square whose left edge is at \p x.
QImage squareAt(int width, int height, int x) {
    QImage image(width, height, QImage::Format_RGBA8888);
    image.fill(Qt::white);
    for (int r = 10; r < 22; ++r)
        for (int c = x; c < x + 12; ++c)
            image.setPixelColor(c, r, QColor(220, 30, 30));
    return image;
}

bool reddish(const QColor& c) {
    return c.red() > 150 && c.green() < 110 && c.blue() < 110;
}
bool whitish(const QColor& c) {
    return c.red() > 200 && c.green() > 200 && c.blue() > 200;
}

/// Writes \p count frames of the square moving right one pixel a frame.
QString write(const QString& path, int width, int height, int count, QString* codec = nullptr) {
    VideoEncoder encoder;
    std::string error;
    if (!encoder.open(path.toStdString(), width, height, 10, &error))
        return QString::fromStdString(error);
    for (int i = 0; i < count; ++i) {
        const QImage frame = squareAt(width, height, 4 + i);
        if (!encoder.addFrame(frame.constBits(), frame.bytesPerLine(), &error))
            return QString::fromStdString(error);
    }
    if (codec)
        *codec = QString::fromStdString(encoder.codecName());
    if (!encoder.finish(&error))
        return QString::fromStdString(error);
    return {};
}

}  // namespace

class TestVideo : public QObject {
    Q_OBJECT
  private slots:
    void framesReadBack_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("decoder");
        QTest::newRow("mp4") << "moving.mp4"
                             << "h264";
        QTest::newRow("gif") << "moving.gif"
                             << "gif";
        QTest::newRow("upper-case extension") << "MOVING.MP4"
                                              << "h264";
    }

    void framesReadBack() {
        QFETCH(QString, name);
        QFETCH(QString, decoder);
        QTemporaryDir dir;
        const QString path = dir.filePath(name);
        QString codec;
        QCOMPARE(write(path, 64, 48, 30, &codec), QString());
        QVERIFY(!codec.isEmpty());
        const test::VideoFrames v = test::readVideo(path);
        QVERIFY2(v.error.isEmpty(), qPrintable(v.error));
        QCOMPARE(v.codec, decoder);
        QCOMPARE(int(v.frames.size()), 30);
        QCOMPARE(v.frames.front().size(), QSize(64, 48));
        QVERIFY(qAbs(v.fps - 10.0) < 0.01);
        // The square starts at x 4..15 and ends at 33..44: its first column
        // turns white, a column it reaches late turns red.
        QVERIFY(reddish(v.frames.front().pixelColor(9, 16)));
        QVERIFY(whitish(v.frames.front().pixelColor(39, 16)));
        QVERIFY(whitish(v.frames.back().pixelColor(9, 16)));
        QVERIFY(reddish(v.frames.back().pixelColor(39, 16)));
        QVERIFY(whitish(v.frames[15].pixelColor(50, 40)));
    }

    void oddSizesLoseALineInMp4() {
        QTemporaryDir dir;
        const QString path = dir.filePath("odd.mp4");
        QCOMPARE(write(path, 65, 49, 5), QString());
        const test::VideoFrames v = test::readVideo(path);
        QCOMPARE(int(v.frames.size()), 5);
        QCOMPARE(v.frames.front().size(), QSize(64, 48));
    }

    void badInputIsNamedAndLeavesNoFile() {
        QTemporaryDir dir;
        // An extension the encoder does not write.
        QString error = write(dir.filePath("clip.avi"), 64, 48, 3);
        QVERIFY2(error.contains("clip.avi") && error.contains(".mp4 or .gif"), qPrintable(error));
        QVERIFY(!QFile::exists(dir.filePath("clip.avi")));
        // A folder that does not exist.
        error = write(dir.filePath("missing/clip.mp4"), 64, 48, 3);
        QVERIFY2(error.contains("missing/clip.mp4"), qPrintable(error));
        // No frames: nothing to finish, and no empty file is left.
        {
            VideoEncoder encoder;
            std::string why;
            QVERIFY(encoder.open(dir.filePath("empty.mp4").toStdString(), 64, 48, 10, &why));
            QVERIFY(!encoder.finish(&why));
            QVERIFY(QString::fromStdString(why).contains("at least one frame"));
        }
        QVERIFY(!QFile::exists(dir.filePath("empty.mp4")));
        // A recording given up half way is removed with its encoder.
        {
            VideoEncoder encoder;
            std::string why;
            QVERIFY(encoder.open(dir.filePath("half.gif").toStdString(), 64, 48, 10, &why));
            const QImage frame = squareAt(64, 48, 4);
            QVERIFY(encoder.addFrame(frame.constBits(), frame.bytesPerLine(), &why));
            QVERIFY(QFile::exists(dir.filePath("half.gif")));
        }
        QVERIFY(!QFile::exists(dir.filePath("half.gif")));
        // Frames without an open file.
        VideoEncoder closed;
        std::string why;
        const QImage frame = squareAt(64, 48, 4);
        QVERIFY(!closed.addFrame(frame.constBits(), frame.bytesPerLine(), &why));
        QVERIFY(!why.empty());
        QVERIFY(!VideoEncoder::supports("clip.mp4.txt"));
        QVERIFY(VideoEncoder::supports("a.b/clip.Gif"));
    }
};

QTEST_APPLESS_MAIN(TestVideo)
#include "test_video.moc"

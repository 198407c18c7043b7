// Replays the fuzzing corpus and every input a fuzzer ever crashed on
// (tests/fuzz/regressions): each must load or be refused with a message
// naming the input, and never crash.
#include <QDirIterator>
#include <QtTest>

#include "bundle/FiberBundle.h"
#include "io/Session.h"
#include "scene/SceneLoader.h"

class TestFuzzRegressions : public QObject {
    Q_OBJECT
  private slots:
    void replay_data();
    void replay();
};

void TestFuzzRegressions::replay_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("session");
    int n = 0;
    for (const char* sub : {"corpus", "regressions"}) {
        QDirIterator it(QString(MEX_SOURCE_DIR) + "/tests/fuzz/" + sub, QDir::Files,
                        QDirIterator::Subdirectories);
        while (it.hasNext()) {
            const QString f = it.next();
            QTest::newRow(qPrintable(QString("%1/%2").arg(sub, QFileInfo(f).fileName())))
                << f << f.contains("/session/");
            ++n;
        }
    }
    QVERIFY(n >= 4);
}

void TestFuzzRegressions::replay() {
    QFETCH(QString, file);
    QFETCH(bool, session);
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const std::string text = f.readAll().toStdString();
    try {
        if (session) {
            const mex::Session s = mex::sessionFromJson(text, "input.json");
            QVERIFY(!s.nodes.empty());
        } else {
            mex::Diagnostics d;
            const mex::Scene scene =
                mex::loadSceneFromString(text, "input.yaml", MEX_SOURCE_DIR "/scenes", d);
            QVERIFY(!scene.robots.empty());
            for (const auto& b : scene.bundles)
                mex::FiberBundle::build(scene, b, d);
        }
    } catch (const mex::LoadError& e) {
        QVERIFY(std::string(e.what()).find(session ? "input.json" : "input.yaml") !=
                std::string::npos);
    }
}

QTEST_APPLESS_MAIN(TestFuzzRegressions)
#include "test_fuzz_regressions.moc"

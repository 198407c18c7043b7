// The Debian package: built with CPack from this build, unpacked with
// dpkg -x into a temporary root, and used from there as a user would; as
// root in CI also installed with dpkg -i and removed again.
#include <unistd.h>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

class TestPackage : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void layout();
    void installedCliChecksEveryScene();
    void installedGuiRendersDefaultScene();
    void desktopFileAndMetadataValidate();
    void dpkgInstallAndRemove();

  private:
    struct Result {
        int code = -1;
        QString out;
    };
    static Result run(const QString& program, const QStringList& args, const QString& cwd = {},
                      int ms = 600000) {
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        if (!cwd.isEmpty())
            p.setWorkingDirectory(cwd);
        p.start(program, args);
        Result r;
        if (!p.waitForStarted(10000))
            return r;
        if (!p.waitForFinished(ms)) {
            p.kill();
            p.waitForFinished();
            return r;
        }
        r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
        r.out = QString::fromUtf8(p.readAll());
        return r;
    }
    QString deb_;
    QTemporaryDir root_;
    QString usr() const { return root_.path() + "/usr"; }
};

void TestPackage::initTestCase() {
    if (QStandardPaths::findExecutable("dpkg-deb").isEmpty())
        QSKIP("dpkg-deb is not installed (not a Debian system)");
    const Result r = run("cpack", {"-G", "DEB"}, MEX_BINARY_DIR);
    QVERIFY2(r.code == 0, qPrintable(r.out));
    const QStringList debs =
        QDir(MEX_BINARY_DIR).entryList({"motion-explorer_*.deb"}, QDir::Files, QDir::Time);
    QVERIFY(!debs.isEmpty());
    deb_ = QString(MEX_BINARY_DIR) + "/" + debs.front();
    const Result info = run("dpkg-deb", {"--field", deb_, "Package", "Depends", "Maintainer"});
    QVERIFY2(info.code == 0, qPrintable(info.out));
    QVERIFY2(info.out.contains("Package: motion-explorer"), qPrintable(info.out));
    // shlibdeps filled Depends with the libraries the binaries link.
    QVERIFY2(info.out.contains("libompl") && info.out.contains("libqt5widgets5"),
             qPrintable(info.out));
    QVERIFY(info.out.contains("Maintainer: "));
    const Result x = run("dpkg", {"-x", deb_, root_.path()});
    QVERIFY2(x.code == 0, qPrintable(x.out));
}

void TestPackage::layout() {
    for (const char* f :
         {"bin/motion-explorer", "bin/motion-explorer-cli",
          "share/motion-explorer/scenes/default.yaml", "share/applications/motion-explorer.desktop",
          "share/icons/hicolor/scalable/apps/motion-explorer.svg",
          "share/icons/hicolor/48x48/apps/motion-explorer.png",
          "share/icons/hicolor/256x256/apps/motion-explorer.png",
          "share/metainfo/io.github.motion_explorer.MotionExplorer.metainfo.xml",
          "share/man/man1/motion-explorer.1.gz", "share/man/man1/motion-explorer-cli.1.gz"})
        QVERIFY2(QFileInfo::exists(usr() + "/" + f), f);
    QVERIFY(QImage(usr() + "/share/icons/hicolor/48x48/apps/motion-explorer.png").size() ==
            QSize(48, 48));
    // Nothing of the build tree leaks into the installed programs.
    QFile cli(usr() + "/bin/motion-explorer-cli");
    QVERIFY(cli.open(QIODevice::ReadOnly));
    QVERIFY(!cli.readAll().contains(QString(MEX_BINARY_DIR).toUtf8()));
    for (const char* exe : {"motion-explorer", "motion-explorer-cli"}) {
        const Result v = run(usr() + "/bin/" + exe, {"--version"});
        QCOMPARE(v.code, 0);
        QVERIFY(v.out.contains("0.1.0"));
        QCOMPARE(run(usr() + "/bin/" + exe, {"--help"}).code, 0);
    }
}

void TestPackage::installedCliChecksEveryScene() {
    const QDir scenes(usr() + "/share/motion-explorer/scenes");
    const QStringList files = scenes.entryList({"*.yaml"}, QDir::Files);
    QVERIFY(files.size() >= 3);
    for (const QString& f : files) {
        const Result r = run(usr() + "/bin/motion-explorer-cli", {"check", scenes.filePath(f)},
                             QDir::tempPath());
        QVERIFY2(r.code == 0, qPrintable(f + ":\n" + r.out));
    }
    // OMPL.app problems find their meshes under the installed assets/.
    const QDir omplApp(scenes.filePath("omplapp"));
    const QStringList problems = omplApp.entryList({"*.cfg"}, QDir::Files);
    QVERIFY(problems.size() >= 2);
    for (const QString& f : problems) {
        const QString path = omplApp.filePath(QFileInfo(f).completeBaseName() + ".path");
        const Result r = run(usr() + "/bin/motion-explorer-cli",
                             {"check", omplApp.filePath(f), "--path", path}, QDir::tempPath());
        QVERIFY2(r.code == 0 && r.out.contains("path collision-free"),
                 qPrintable(f + ":\n" + r.out));
    }
}

void TestPackage::installedGuiRendersDefaultScene() {
    QTemporaryDir out;
    const QString png = out.filePath("default.png");
    // No scene argument: the installed program must find its own default scene.
    const Result r = run(usr() + "/bin/motion-explorer", {"--screenshot", png, "--size", "320x240"},
                         QDir::tempPath());
    QVERIFY2(r.code == 0, qPrintable(r.out));
    const QImage img(png);
    QCOMPARE(img.size(), QSize(320, 240));
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); y += 4)
        for (int x = 0; x < img.width(); x += 4)
            colours.insert(img.pixel(x, y));
    QVERIFY(colours.size() > 20);
}

void TestPackage::desktopFileAndMetadataValidate() {
    if (!QStandardPaths::findExecutable("desktop-file-validate").isEmpty()) {
        const Result r =
            run("desktop-file-validate", {usr() + "/share/applications/motion-explorer.desktop"});
        QVERIFY2(r.code == 0 && r.out.trimmed().isEmpty(), qPrintable(r.out));
    }
    QFile desktop(usr() + "/share/applications/motion-explorer.desktop");
    QVERIFY(desktop.open(QIODevice::ReadOnly));
    const QByteArray d = desktop.readAll();
    QVERIFY(d.contains("Categories=Science;Robotics;"));
    QVERIFY(d.contains("Exec=motion-explorer"));
    if (!QStandardPaths::findExecutable("appstreamcli").isEmpty()) {
        const Result r =
            run("appstreamcli",
                {"validate", "--no-net",
                 usr() + "/share/metainfo/io.github.motion_explorer.MotionExplorer.metainfo.xml"});
        QVERIFY2(r.code == 0, qPrintable(r.out));
    }
}

void TestPackage::dpkgInstallAndRemove() {
    if (qEnvironmentVariable("CI") != "true" || getuid() != 0)
        QSKIP("installs into the system: only as root in CI (CI=true)");
    const Result in = run("dpkg", {"-i", deb_});
    QVERIFY2(in.code == 0, qPrintable(in.out));
    const Result v = run("/usr/bin/motion-explorer-cli",
                         {"check", "/usr/share/motion-explorer/scenes/default.yaml"});
    const Result out = run("dpkg", {"-r", "motion-explorer"});
    QVERIFY2(v.code == 0, qPrintable(v.out));
    QVERIFY2(out.code == 0, qPrintable(out.out));
    QVERIFY(!QFileInfo::exists("/usr/bin/motion-explorer-cli"));
}

QTEST_GUILESS_MAIN(TestPackage)
#include "test_package.moc"

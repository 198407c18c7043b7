// motion-explorer: the desktop application (DESIGN.md section 5).
#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSurfaceFormat>

#include <iostream>

#include "HeadlessRender.h"
#include "MainWindow.h"
#include "ScenePaths.h"

namespace {

const char* kUsage =
    "usage: motion-explorer [OPTIONS] [SCENE]\n"
    "       motion-explorer [OPTIONS] --session FILE\n"
    "       motion-explorer --screenshot OUT.png [--size WxH]\n"
    "                       [--expand I/J/... [--compare K,...]] [SCENE]\n"
    "       motion-explorer --video OUT.mp4|OUT.gif [--size WxH] [--fps N] --expand I/J/...\n"
    "                       [--compare K,...] [SCENE]\n"
    "\n"
    "Opens SCENE (a scene file, YAML), the session FILE, or the bundled default scene.\n"
    "If the last run did not quit cleanly, offers to restore the exploration it saved\n"
    "in its recovery file (recovery.session.json in $MEX_RECOVERY_DIR, else in the\n"
    "application's data folder; MEX_RECOVERY_ANSWER=yes|no answers the question).\n"
    "\n"
    "options:\n"
    "  --session FILE        open the saved session FILE (scene, bundle, parameters,\n"
    "                        tree, selection, camera)\n"
    "  --expand-root         once the scene is open, expand the root (as Enter on it\n"
    "                        would); for scripts and tests\n"
    "  --screenshot OUT.png  render SCENE once, write the picture to OUT.png and exit\n"
    "  --video OUT           play the minimum --expand reaches, from start to goal, at\n"
    "                        its playback length, and write it to OUT (.mp4: H.264;\n"
    "                        .gif: animated GIF), then exit\n"
    "  --fps N               frames per second of the video (1 to 120, default 25)\n"
    "  --size WxH            size of the screenshot or video in pixels (default 1280x800)\n"
    "  --expand I/J/...      before the screenshot or video, expand the root and take its\n"
    "                        child I, expand that and take its child J, ...; draw the\n"
    "                        last one\n"
    "  --compare K,L,...     draw the siblings K, L, ... of the minimum --expand reaches\n"
    "                        (children of its parent) compared with it, each in its own\n"
    "                        colour, their robots moving with the video\n"
    "  --help                show this help\n"
    "  --version             show the version\n"
    "\n"
    "Qt options such as -platform and -style are accepted as well.\n";

}  // namespace

int main(int argc, char** argv) {
    QStringList args;
    for (int i = 0; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);
    QCommandLineParser parser;
    const QCommandLineOption help(QStringList{"h", "help"});
    const QCommandLineOption version(QStringList{"v", "version"});
    const QCommandLineOption screenshot("screenshot", "", "OUT.png");
    const QCommandLineOption size("size", "", "WxH", "1280x800");
    const QCommandLineOption expand("expand", "", "I/J/...");
    const QCommandLineOption compare("compare", "", "K,L,...");
    const QCommandLineOption session("session", "", "FILE");
    const QCommandLineOption expandRoot("expand-root");
    const QCommandLineOption video("video", "", "OUT");
    const QCommandLineOption fps("fps", "", "N", "25");
    parser.addOptions(
        {help, version, screenshot, size, expand, compare, session, expandRoot, video, fps});
    // Qt's own options (-platform, -style, ...) are for QApplication below.
    for (const char* qt : {"platform", "style", "display", "qwindowgeometry", "stylesheet"})
        parser.addOption(QCommandLineOption(qt, "", "value"));
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);

    // Help and version must work without a display, so they are answered
    // before QApplication tries to connect to one.
    if (!parser.parse(args)) {
        std::cerr << "motion-explorer: " << parser.errorText().toStdString() << "\n" << kUsage;
        return 2;
    }
    if (parser.isSet(help)) {
        std::cout << kUsage;
        return 0;
    }
    if (parser.isSet(version)) {
        std::cout << "motion-explorer " << MEX_VERSION << "\n";
        return 0;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1) {
        std::cerr << "motion-explorer: more than one scene given\n" << kUsage;
        return 2;
    }
    const bool headless = parser.isSet(screenshot) || parser.isSet(video);
    if (parser.isSet(session) && (!positional.isEmpty() || headless)) {
        std::cerr << "motion-explorer: --session takes the place of SCENE, --screenshot and "
                     "--video\n"
                  << kUsage;
        return 2;
    }
    if (parser.isSet(screenshot) && parser.isSet(video)) {
        std::cerr << "motion-explorer: give --screenshot or --video, not both\n" << kUsage;
        return 2;
    }
    bool fpsOk = false;
    const int framesPerSecond = parser.value(fps).toInt(&fpsOk);
    if (!fpsOk || framesPerSecond < 1 || framesPerSecond > 120) {
        std::cerr << "motion-explorer: --fps wants a whole number from 1 to 120, not '"
                  << parser.value(fps).toStdString() << "'\n";
        return 2;
    }
    if (parser.isSet(compare) && (!headless || !parser.isSet(expand))) {
        std::cerr << "motion-explorer: --compare draws siblings of the minimum that --expand "
                     "reaches, in a --screenshot or --video\n";
        return 2;
    }
    if (parser.isSet(video) && !parser.isSet(expand)) {
        std::cerr << "motion-explorer: --video plays a minimum: give --expand I/J/... to reach "
                     "one\n";
        return 2;
    }
    const QSize shotSize = mex::parseSize(parser.value(size));
    if (headless && !shotSize.isValid()) {
        std::cerr << "motion-explorer: --size wants WxH, e.g. 1280x800 (16 to 16384 pixels), not '"
                  << parser.value(size).toStdString() << "'\n";
        return 2;
    }

    QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
    QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MotionExplorer"));
    QApplication::setApplicationName(QStringLiteral("motion-explorer"));
    QApplication::setApplicationVersion(QStringLiteral(MEX_VERSION));

    const QString scene = positional.isEmpty() ? mex::defaultScenePath() : positional.front();
    if (headless) {
        if (scene.isEmpty()) {
            std::cerr << "motion-explorer: no scene given and no default scene found\n";
            return 2;
        }
        if (parser.isSet(video))
            return mex::renderVideo(scene, parser.value(video), shotSize, parser.value(expand),
                                    framesPerSecond, parser.value(compare));
        return mex::renderScreenshot(scene, parser.value(screenshot), shotSize,
                                     parser.value(expand), parser.value(compare));
    }

    mex::MainWindow window;
    window.show();
    bool opened = false;
    if (parser.isSet(session))
        opened = window.openSession(parser.value(session));
    else
        opened = window.offerRecovery();
    if (!opened && !parser.isSet(session)) {
        if (scene.isEmpty())
            window.appendLog(QStringLiteral("No default scene found; use File > Open."));
        else
            opened = window.openScene(scene);
    }
    if (opened && parser.isSet(expandRoot))
        window.expandNode(0);
    return app.exec();
}

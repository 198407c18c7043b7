#include "ScenePaths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace mex {

QString scenesDirectory() {
    // An installed copy wins over the source tree, which may be gone or newer.
    const QStringList candidates{
        QDir(QCoreApplication::applicationDirPath()).filePath("../share/motion-explorer/scenes"),
        QStringLiteral(MEX_GUI_SOURCE_DIR "/scenes")};
    for (const QString& dir : candidates)
        if (QFileInfo(QDir(dir).filePath("default.yaml")).isFile())
            return QDir::cleanPath(QFileInfo(dir).absoluteFilePath());
    return QString();
}

QString defaultScenePath() {
    const QString dir = scenesDirectory();
    return dir.isEmpty() ? QString() : QDir(dir).filePath("default.yaml");
}

}  // namespace mex

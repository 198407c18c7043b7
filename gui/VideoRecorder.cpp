#include "VideoRecorder.h"

#include <QFile>
#include <QImage>

#include <algorithm>
#include <cmath>

#include "SceneGraphBuilder.h"
#include "SceneView.h"
#include "VideoEncoder.h"
#include "spaces/PathInterpolator.h"

namespace mex {

bool recordPath(SceneView& view, const PathInterpolator& path, const QString& outPath,
                const VideoSettings& settings, QString* error,
                const std::function<bool(double)>& progress) {
    const std::string file = QFile::encodeName(outPath).toStdString();
    if (path.empty()) {
        *error = outPath + QStringLiteral(": error: no minimum to record; select one first");
        return false;
    }
    if (!VideoEncoder::supports(file)) {
        *error = outPath + QStringLiteral(": error: the file name must end in .mp4 or .gif");
        return false;
    }
    const double seconds = settings.seconds > 0 ? settings.seconds : path.durationHint();
    const int count = std::max(2, static_cast<int>(std::lround(seconds * settings.fps)));
    VideoEncoder encoder;
    QSize size;
    auto moveTo = [&](double s) {
        view.builder().setConfiguration(path.at(s));
        if (settings.atMoment)
            settings.atMoment(s);
    };
    for (int i = 0; i < count; ++i) {
        moveTo(static_cast<double>(i) / (count - 1));
        QImage frame = view.screenshot();  // renders this configuration
        if (frame.isNull()) {
            *error = QStringLiteral("error: the 3D view gave no frame to record");
            return false;
        }
        std::string why;
        if (i == 0) {
            size = frame.size();
            if (!encoder.open(file, size.width(), size.height(), settings.fps, &why)) {
                *error = QString::fromStdString(why);
                return false;
            }
        } else if (frame.size() != size) {  // the window was resized while recording
            frame = frame.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
        }
        frame = frame.convertToFormat(QImage::Format_RGBA8888);
        if (!encoder.addFrame(frame.constBits(), frame.bytesPerLine(), &why)) {
            *error = QString::fromStdString(why);
            return false;
        }
        if (progress && !progress(static_cast<double>(i + 1) / count)) {
            *error = outPath + QStringLiteral(": recording cancelled");
            moveTo(0.0);
            return false;  // the encoder removes the unfinished file
        }
    }
    moveTo(0.0);
    std::string why;
    if (!encoder.finish(&why)) {
        *error = QString::fromStdString(why);
        return false;
    }
    return true;
}

}  // namespace mex

/// \file MainWindowRecord.cpp
/// File > Record Video: the selected minimum played into an MP4 or a GIF.
/// Apart from MainWindowExplorer.cpp, which holds the other exports, so
/// that each file stays readable in one sitting.
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>

#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "PlaybackBar.h"
#include "SceneView.h"
#include "VideoRecorder.h"

namespace mex {

bool MainWindow::recordVideo(const QString& path, int fps, QString* error) {
    QString why;
    if (played_.empty())
        why = tr("select a minimum to record first");
    bool ok = why.isEmpty();
    if (ok) {
        const double at = playback_->position();
        const bool playing = playback_->isPlaying();
        playback_->pause();
        // Window-modal: the tree cannot change the path while it records.
        QProgressDialog progress(tr("Recording %1...").arg(QFileInfo(path).fileName()),
                                 tr("Cancel"), 0, 1000, this);
        progress.setObjectName(QStringLiteral("recordProgress"));
        progress.setWindowModality(Qt::WindowModal);
        progress.setMinimumDuration(500);
        VideoSettings settings;
        settings.fps = fps;
        settings.atMoment = [this](double s) { overlay_->setMoment(s); };
        ok = recordPath(*view_, played_, path, settings, &why, [&progress](double fraction) {
            progress.setValue(static_cast<int>(fraction * 1000));
            return !progress.wasCanceled();
        });
        playback_->setPosition(at);
        onPlayback(at);
        if (playing)
            playback_->play();
    }
    if (ok)
        appendLog(tr("Recorded %1").arg(path));
    else
        appendLog(tr("Recording failed: %1").arg(why));
    if (error)
        *error = why;
    return ok;
}

void MainWindow::recordDialog() {
    QString filter = tr("MP4 video (*.mp4)");
    const QString file =
        askSaveName(tr("Record Video"),
                    QFileInfo(scenePath()).baseName() + "_" + model_->name(selected_) + ".mp4",
                    tr("MP4 video (*.mp4);;Animated GIF (*.gif)"), &filter);
    if (file.isEmpty())
        return;
    QString path = file;
    if (QFileInfo(path).suffix().isEmpty())
        path += filter.contains("gif") ? ".gif" : ".mp4";
    QString error;
    if (!recordVideo(path, 25, &error) && !error.endsWith(tr("recording cancelled")))
        QMessageBox::warning(this, tr("Recording Failed"), error);
}

}  // namespace mex

// MainWindow, the exports: the minima as JSON, one path as CSV, the 3D view as PNG, and
// the save dialogs that ask for their files.
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>

#include <sstream>

#include "ExplorerWorker.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "SceneView.h"
#include "io/JsonExport.h"

namespace mex {

bool MainWindow::exportMinima(const QString& path, QString* error) {
    QString why;
    const std::string json = worker()->treeJson(&why);
    std::string writeError;
    if (json.empty() ||
        !writeFileAtomically(QFile::encodeName(path).toStdString(), json, &writeError)) {
        if (error)
            *error = json.empty() ? why : QString::fromStdString(writeError);
        return false;
    }
    appendLog(tr("Exported %1 minima to %2").arg(model_->minimaCount()).arg(path));
    return true;
}

bool MainWindow::exportPath(int id, const QString& path, QString* error) {
    if (id <= 0 || !model_->hasNode(id) || !bundle()) {
        if (error)
            *error = tr("select a minimum first");
        return false;
    }
    const MinimumRecord& r = model_->record(id);
    const Scene& scene = this->scene();
    const Level& level = bundle()->levels()[r.level];
    std::ostringstream csv;
    csv.precision(10);
    csv << "t";
    for (const LevelComponent& c : level.components)
        for (int k = 0; k < c.space.reals(); ++k)
            csv << "," << scene.robots[c.robot].name << "." << k;
    csv << "\n";
    const std::vector<double> t = PathInterpolator(scene, level, r.path).waypointFractions();
    for (size_t i = 0; i < r.path.size(); ++i) {
        csv << (i < t.size() ? t[i] : 0.0);
        for (double v : r.path[i])
            csv << "," << v;
        csv << "\n";
    }
    std::string writeError;
    if (!writeFileAtomically(QFile::encodeName(path).toStdString(), csv.str(), &writeError)) {
        if (error)
            *error = QString::fromStdString(writeError);
        return false;
    }
    appendLog(tr("Exported path %1 (%2 waypoints) to %3")
                  .arg(model_->name(id))
                  .arg(r.path.size())
                  .arg(path));
    return true;
}

bool MainWindow::saveScreenshot(const QString& path) {
    const QImage image = view_->screenshot();
    if (image.isNull() || !image.save(path, "PNG"))
        return false;
    appendLog(tr("Saved screenshot %1").arg(path));
    return true;
}

QString MainWindow::askSaveName(const QString& title, const QString& name, const QString& filter,
                                QString* chosenFilter) {
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("files/exportDir")).toString();
    const QString file = QFileDialog::getSaveFileName(
        this, title, dir.isEmpty() ? name : dir + "/" + name, filter, chosenFilter);
    if (!file.isEmpty())
        settings.setValue(QStringLiteral("files/exportDir"), QFileInfo(file).absolutePath());
    return file;
}

void MainWindow::exportMinimaDialog() {
    const QString file =
        askSaveName(tr("Export Minima"), QFileInfo(scenePath()).baseName() + "_minima.json",
                    tr("JSON (*.json)"));
    QString error;
    if (!file.isEmpty() && !exportMinima(file, &error))
        QMessageBox::warning(this, tr("Export Failed"),
                             tr("Cannot export the minima: %1").arg(error));
}

void MainWindow::exportPathDialog(int id) {
    if (!model_->hasNode(id) || id == 0)
        return;
    const QString file =
        askSaveName(tr("Export Path"), model_->name(id) + ".csv", tr("CSV (*.csv)"));
    QString error;
    if (!file.isEmpty() && !exportPath(id, file, &error))
        QMessageBox::warning(this, tr("Export Failed"),
                             tr("Cannot export the path: %1").arg(error));
}

void MainWindow::screenshotDialog() {
    const QString file =
        askSaveName(tr("Save Screenshot"), QFileInfo(scenePath()).baseName() + ".png",
                    tr("PNG images (*.png)"));
    if (!file.isEmpty() && !saveScreenshot(file))
        QMessageBox::warning(this, tr("Screenshot Failed"), tr("Cannot write %1").arg(file));
}

}  // namespace mex

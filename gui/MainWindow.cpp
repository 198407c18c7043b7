#include "MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSettings>
#include <QStatusBar>

#include "ScenePaths.h"
#include "SceneView.h"
#include "scene/SceneLoader.h"

namespace mex {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    view_ = new SceneView(this);
    view_->setObjectName(QStringLiteral("sceneView"));
    setCentralWidget(view_);

    log_ = new QPlainTextEdit;
    log_->setObjectName(QStringLiteral("log"));
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(5000);
    log_->setLineWrapMode(QPlainTextEdit::NoWrap);
    // Messages are file:line:column lines; a fixed font keeps them aligned.
    log_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    logDock_ = new QDockWidget(tr("Log"), this);
    logDock_->setObjectName(QStringLiteral("logDock"));
    logDock_->setWidget(log_);
    addDockWidget(Qt::BottomDockWidgetArea, logDock_);

    sceneInfo_ = new QLabel;
    statusBar()->addPermanentWidget(sceneInfo_);

    createActions();
    resize(1200, 800);
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
    updateTitleAndStatus();
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open..."), this, &MainWindow::openDialog);
    open->setShortcut(QKeySequence::Open);
    reloadAction_ = file->addAction(tr("&Reload"), this, [this] { reload(); });
    reloadAction_->setShortcuts({QKeySequence(Qt::Key_F5), QKeySequence::Refresh});
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* fit = view->addAction(tr("&Fit to Workspace"), view_, &SceneView::fitCamera);
    fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    view->addSeparator();
    view->addAction(logDock_->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About"), this, [this] {
        QMessageBox::about(this, tr("About Motion Explorer"),
                           tr("<b>Motion Explorer</b> %1<p>Explores the local minima of "
                              "multi-robot motion planning problems over fiber-bundle "
                              "sequences.</p>")
                               .arg(QStringLiteral(MEX_VERSION)));
    });
}

void MainWindow::appendLog(const QString& line) {
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss"));
    for (const QString& l : line.split('\n', Qt::SkipEmptyParts))
        log_->appendPlainText(stamp + "  " + l);
}

bool MainWindow::openScene(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    Diagnostics diagnostics;
    Scene scene;
    try {
        scene = loadScene(QFile::encodeName(absolute).toStdString(), diagnostics);
    } catch (const LoadError& e) {
        showLoadError(absolute, QString::fromStdString(e.diagnostics().format()));
        return false;
    } catch (const std::exception& e) {
        showLoadError(absolute, absolute + ": error: " + QString::fromStdString(e.what()));
        return false;
    }
    std::string error;
    if (!view_->setScene(scene, &error)) {
        // The view already dropped the old graph; put the old scene back.
        if (!path_.isEmpty())
            view_->setScene(scene_);
        showLoadError(absolute, QString::fromStdString(error));
        return false;
    }
    scene_ = std::move(scene);
    path_ = absolute;
    const QString warnings = QString::fromStdString(diagnostics.format());
    if (!warnings.isEmpty())
        appendLog(warnings);
    appendLog(tr("Opened '%1' (%2)").arg(QString::fromStdString(scene_.name), path_));
    updateTitleAndStatus();
    return true;
}

bool MainWindow::reload() {
    if (path_.isEmpty())
        return false;
    return openScene(path_);
}

void MainWindow::openDialog() {
    QSettings settings;
    QString dir = path_.isEmpty() ? settings.value(QStringLiteral("files/lastDir")).toString()
                                  : QFileInfo(path_).absolutePath();
    if (dir.isEmpty())
        dir = scenesDirectory();
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Open Scene"), dir, tr("Scene files (*.yaml *.yml);;All files (*)"));
    if (file.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/lastDir"), QFileInfo(file).absolutePath());
    openScene(file);
}

void MainWindow::showLoadError(const QString& path, const QString& messages) {
    appendLog(tr("Could not open %1:").arg(path));
    appendLog(messages);
    statusBar()->showMessage(tr("Could not open %1").arg(QFileInfo(path).fileName()), 10000);
    if (!errorDialogs_)
        return;
    // Not exec(): a modal loop here would stall whoever called openScene().
    auto* box = new QMessageBox(QMessageBox::Critical, tr("Cannot Open Scene"),
                                tr("%1 could not be opened.").arg(QFileInfo(path).fileName()),
                                QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("loadErrorBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    // Long file:line:column lines read badly when the box wraps them narrow.
    box->setStyleSheet(QStringLiteral("QLabel#qt_msgbox_informativelabel { min-width: 36em; }"));
    const QStringList lines = messages.trimmed().split('\n');
    const int shown = 12;
    box->setInformativeText(lines.mid(0, shown).join('\n'));
    if (lines.size() > shown)
        box->setDetailedText(messages.trimmed());
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->open();
}

void MainWindow::updateTitleAndStatus() {
    reloadAction_->setEnabled(!path_.isEmpty());
    if (path_.isEmpty()) {
        setWindowTitle(tr("Motion Explorer"));
        sceneInfo_->setText(tr("no scene"));
        return;
    }
    setWindowTitle(tr("%1 — Motion Explorer").arg(QString::fromStdString(scene_.name)));
    int dof = 0;
    for (const Robot& r : scene_.robots)
        dof += r.space.dof();
    auto count = [](int n, const char* one, const char* many) {
        return QStringLiteral("%1 %2").arg(n).arg(QLatin1String(n == 1 ? one : many));
    };
    sceneInfo_->setText(count(static_cast<int>(scene_.robots.size()), "robot", "robots") + ", " +
                        count(dof, "dof", "dof") + ", " +
                        count(static_cast<int>(scene_.obstacles.size()), "obstacle", "obstacles"));
}

void MainWindow::saveSettings() const {
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveSettings();
    QMainWindow::closeEvent(event);
}

}  // namespace mex

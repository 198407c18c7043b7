#include "BundleSummary.h"

#include <QCoreApplication>
#include <QStringList>
#include <exception>

#include "bundle/FiberBundle.h"

namespace mex {

namespace {

/// The editor's words, in the editor's translation context.
QString tr(const char* text) {
    return QCoreApplication::translate("FiberBundleEditor", text);
}

QString componentSummary(const Scene& scene, const ComponentSpec& c) {
    const Robot& r = scene.robots[c.robot];
    QString text = QString::fromStdString(r.name);
    if (c.geometry.kind == GeometrySpec::Kind::Full && c.space == r.space)
        return text;
    QString g;
    switch (c.geometry.kind) {
        case GeometrySpec::Kind::Full:
            g = QStringLiteral("full");
            break;
        case GeometrySpec::Kind::Sphere:
            g = c.geometry.radius > 0 ? QStringLiteral("sphere %1").arg(c.geometry.radius)
                                      : QStringLiteral("sphere");
            break;
        case GeometrySpec::Kind::Links:
            g = QStringLiteral("links %1").arg(c.geometry.links);
            break;
    }
    return text + QStringLiteral(" [%1, %2]").arg(g, QString::fromStdString(c.space.name()));
}

}  // namespace

bool checkBundle(const Scene& scene, const BundleSpec& spec, QString* message) {
    for (std::size_t k = 0; k < spec.levels.size(); ++k)
        if (spec.levels[k].components.empty()) {
            *message = QStringLiteral("bundle '%1', level %2 has no robots")
                           .arg(QString::fromStdString(spec.name))
                           .arg(k + 1);
            return false;
        }
    Diagnostics d;
    try {
        if (FiberBundle::build(scene, spec, d)) {
            *message = tr("admissible");
            return true;
        }
    } catch (const std::exception& e) {
        *message = QString::fromStdString(e.what());
        return false;
    }
    for (const Diagnostic& m : d.all())
        if (m.severity == Diagnostic::Severity::Error) {
            *message = QString::fromStdString(m.message);
            return false;
        }
    *message = tr("not admissible");
    return false;
}

QString levelSummary(const Scene& scene, const BundleSpec& spec, int level) {
    if (level + 1 == static_cast<int>(spec.levels.size()))
        return tr("%1: full problem").arg(level + 1);
    QStringList parts;
    for (const ComponentSpec& c : spec.levels.at(level).components)
        parts << componentSummary(scene, c);
    return QStringLiteral("%1: %2").arg(level + 1).arg(parts.isEmpty() ? tr("(no robots)")
                                                                       : parts.join(", "));
}

}  // namespace mex

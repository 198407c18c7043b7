#include "scene/Diagnostics.h"

namespace mex {

std::string Diagnostic::format() const {
    std::string s = where.file.empty() ? std::string("<input>") : where.file;
    if (where.line > 0) {
        s += ":" + std::to_string(where.line);
        if (where.column > 0)
            s += ":" + std::to_string(where.column);
    }
    s += severity == Severity::Error ? ": error: " : ": warning: ";
    s += message;
    return s;
}

void Diagnostics::error(const SourceLocation& where, const std::string& message) {
    items_.push_back({Diagnostic::Severity::Error, where, message});
}

void Diagnostics::warning(const SourceLocation& where, const std::string& message) {
    items_.push_back({Diagnostic::Severity::Warning, where, message});
}

void Diagnostics::append(const Diagnostics& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::hasErrors() const {
    for (const auto& d : items_)
        if (d.severity == Diagnostic::Severity::Error)
            return true;
    return false;
}

std::string Diagnostics::format() const {
    std::string s;
    for (const auto& d : items_)
        s += d.format() + "\n";
    return s;
}

LoadError::LoadError(Diagnostics diagnostics)
    : std::runtime_error(diagnostics.format()), diagnostics_(std::move(diagnostics)) {}

}  // namespace mex

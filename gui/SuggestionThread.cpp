#include "SuggestionThread.h"

namespace mex {

SuggestionThread::~SuggestionThread() {
    cancel_ = true;
    wait();
}

void SuggestionThread::rank(std::shared_ptr<const Scene> scene, const TrialSettings& settings) {
    if (isRunning())
        return;
    qRegisterMetaType<std::vector<mex::BundleTrial>>();
    scene_ = std::move(scene);
    settings_ = settings;
    cancel_ = false;
    start(QThread::LowPriority);
}

void SuggestionThread::run() {
    int rejected = 0;
    const std::vector<BundleCandidate> candidates = suggestBundles(*scene_, &rejected);
    emit proposed(static_cast<int>(candidates.size() + scene_->bundles.size()), rejected);
    const auto trials = rankBundles(
        scene_, candidates, settings_, [this](int done, int count) { emit progress(done, count); },
        [this] { return cancel_.load(); });
    emit ranked(trials, cancel_.load());
}

}  // namespace mex

#pragma once
/// \file SuggestionThread.h
/// Proposes and ranks fiber-bundle sequences (bundle/BundleCandidates.h,
/// bench/BundleRanking.h) off the GUI thread. The thread class owns all the
/// threading; the dialog showing the ranking only paints what it is sent.

#include <QThread>
#include <atomic>
#include <memory>
#include <vector>

#include "bench/BundleRanking.h"

namespace mex {

/// One ranking in the background at a time.
class SuggestionThread : public QThread {
    Q_OBJECT
  public:
    using QThread::QThread;
    /// Stops the ranking (after the trial running) and waits for it.
    ~SuggestionThread() override;

    /// Ranks the sequences proposed for \p scene and its own with \p settings.
    /// Ignored while a ranking runs.
    void rank(std::shared_ptr<const Scene> scene, const TrialSettings& settings);
    /// Asks the running ranking to stop after its current trial.
    void cancel() { cancel_ = true; }

  signals:
    /// How many sequences there are to try, once they are proposed; \p rejected were not
    /// admissible.
    void proposed(int count, int rejected);
    /// \p done of \p count trials have ended.
    void progress(int done, int count);
    /// The ranking, best first (also after a cancel: the trials that ran).
    void ranked(const std::vector<mex::BundleTrial>& trials, bool cancelled);

  protected:
    void run() override;

  private:
    std::shared_ptr<const Scene> scene_;
    TrialSettings settings_;
    std::atomic<bool> cancel_{false};
};

}  // namespace mex

Q_DECLARE_METATYPE(std::vector<mex::BundleTrial>)

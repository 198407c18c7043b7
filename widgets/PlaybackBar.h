#pragma once
/// \file PlaybackBar.h
/// Video-like playback controls for a path: play/pause, step back and
/// forward, a scrub slider, speed 0.25x to 8x, loop, and the time.

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace mex {

/// The playback bar. It keeps the position (a fraction of the path) and
/// reports it; what is drawn there is the owner's business.
class PlaybackBar : public QWidget {
    Q_OBJECT
  public:
    /// Slider steps over the whole path.
    static constexpr int kSliderSteps = 1000;

    /// A bar with nothing to play (disabled).
    explicit PlaybackBar(QWidget* parent = nullptr);

    /// Sets what plays: \p seconds at 1x, with \p keyframes (fractions in
    /// [0, 1], e.g. the waypoints) as stops for stepping; back to the start.
    /// Zero seconds disables the bar.
    void setTrack(double seconds, const std::vector<double>& keyframes = {});
    /// Length of the track at 1x in seconds.
    double duration() const { return duration_; }
    /// Current position as a fraction of the track.
    double position() const { return position_; }
    /// Moves to \p fraction (clamped) and reports it.
    void setPosition(double fraction);
    /// Whether it is playing.
    bool isPlaying() const { return timer_.isActive(); }
    /// Playback speed factor.
    double speed() const { return speed_; }
    /// Sets the speed factor (0.25 to 8; the nearest offered one).
    void setSpeed(double factor);
    /// Whether playback starts over at the end.
    bool loops() const;
    /// Sets whether playback starts over at the end.
    void setLoop(bool loop);
    /// The scrub slider (0..kSliderSteps).
    QSlider* slider() const { return slider_; }

  public slots:
    /// Starts playing (from the start if at the end).
    void play();
    /// Pauses.
    void pause();
    /// Plays if paused, pauses if playing.
    void togglePlay();
    /// Moves to the next keyframe (or 1 % further).
    void stepForward();
    /// Moves to the previous keyframe (or 1 % back).
    void stepBack();

  signals:
    /// The position changed to \p fraction of the track.
    void positionChanged(double fraction);
    /// Playing started or stopped.
    void playingChanged(bool playing);

  private:
    void tick();
    void showPosition();

    QToolButton *playButton_, *backButton_, *forwardButton_, *loopButton_;
    QSlider* slider_;
    QComboBox* speedBox_;
    QLabel* timeLabel_;
    QTimer timer_;
    QElapsedTimer clock_;
    double duration_ = 0.0, position_ = 0.0, speed_ = 1.0;
    std::vector<double> keyframes_;
};

}  // namespace mex

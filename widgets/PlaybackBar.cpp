#include "PlaybackBar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProxyStyle>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <algorithm>
#include <cmath>

namespace mex {

namespace {
const double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};

QString clockText(double seconds) {
    return QString::number(std::max(0.0, seconds), 'f', 2);
}

/// A slider style under which a click on the groove jumps there, as in a
/// video player, instead of paging by a tenth.
class SeekOnClickStyle : public QProxyStyle {
  public:
    int styleHint(StyleHint hint, const QStyleOption* option, const QWidget* widget,
                  QStyleHintReturn* returned) const override {
        if (hint == QStyle::SH_Slider_AbsoluteSetButtons)
            return Qt::LeftButton | Qt::MiddleButton;
        return QProxyStyle::styleHint(hint, option, widget, returned);
    }
};
}  // namespace

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
    auto button = [this](QStyle::StandardPixmap icon, const QString& tip) {
        auto* b = new QToolButton(this);
        b->setIcon(style()->standardIcon(icon));
        b->setToolTip(tip);
        b->setAutoRaise(true);
        return b;
    };
    backButton_ = button(QStyle::SP_MediaSeekBackward, tr("Step back"));
    playButton_ = button(QStyle::SP_MediaPlay, tr("Play (Space)"));
    playButton_->setObjectName(QStringLiteral("playButton"));
    forwardButton_ = button(QStyle::SP_MediaSeekForward, tr("Step forward"));
    loopButton_ = button(QStyle::SP_BrowserReload, tr("Loop"));
    loopButton_->setCheckable(true);
    loopButton_->setChecked(true);

    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setObjectName(QStringLiteral("playbackSlider"));
    slider_->setRange(0, kSliderSteps);
    slider_->setPageStep(kSliderSteps / 10);
    slider_->setToolTip(tr("Click or drag to scrub through the path"));
    // The default-constructed proxy follows the application's style without
    // owning it; the slider's parent owns the proxy.
    auto* seek = new SeekOnClickStyle;
    seek->setParent(slider_);
    slider_->setStyle(seek);

    speedBox_ = new QComboBox(this);
    speedBox_->setObjectName(QStringLiteral("speedBox"));
    speedBox_->setToolTip(tr("Playback speed"));
    for (double s : kSpeeds)
        speedBox_->addItem(QStringLiteral("%1\u00d7").arg(s), s);
    speedBox_->setCurrentIndex(2);

    timeLabel_ = new QLabel(this);
    timeLabel_->setObjectName(QStringLiteral("timeLabel"));
    timeLabel_->setMinimumWidth(timeLabel_->fontMetrics().horizontalAdvance("00.00 / 00.00 s  "));
    timeLabel_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    layout->setSpacing(4);
    for (QWidget* w : {static_cast<QWidget*>(backButton_), static_cast<QWidget*>(playButton_),
                       static_cast<QWidget*>(forwardButton_)})
        layout->addWidget(w);
    layout->addWidget(slider_, 1);
    layout->addWidget(timeLabel_);
    layout->addWidget(speedBox_);
    layout->addWidget(loopButton_);

    timer_.setInterval(16);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &PlaybackBar::tick);
    connect(playButton_, &QToolButton::clicked, this, &PlaybackBar::togglePlay);
    connect(backButton_, &QToolButton::clicked, this, &PlaybackBar::stepBack);
    connect(forwardButton_, &QToolButton::clicked, this, &PlaybackBar::stepForward);
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        position_ = static_cast<double>(v) / kSliderSteps;
        showPosition();
        emit positionChanged(position_);
    });
    connect(speedBox_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this](int i) { speed_ = speedBox_->itemData(i).toDouble(); });
    setTrack(0.0);
}

void PlaybackBar::setTrack(double seconds, const std::vector<double>& keyframes) {
    pause();
    duration_ = std::max(0.0, seconds);
    keyframes_ = keyframes;
    std::sort(keyframes_.begin(), keyframes_.end());
    setEnabled(duration_ > 0.0);
    position_ = 0.0;
    const QSignalBlocker block(slider_);
    slider_->setValue(0);
    showPosition();
}

void PlaybackBar::setPosition(double fraction) {
    position_ = std::clamp(fraction, 0.0, 1.0);
    {
        const QSignalBlocker block(slider_);
        slider_->setValue(static_cast<int>(std::lround(position_ * kSliderSteps)));
    }
    showPosition();
    emit positionChanged(position_);
}

void PlaybackBar::setSpeed(double factor) {
    int best = 0;
    for (int i = 0; i < speedBox_->count(); ++i)
        if (std::abs(kSpeeds[i] - factor) < std::abs(kSpeeds[best] - factor))
            best = i;
    speedBox_->setCurrentIndex(best);
}

bool PlaybackBar::loops() const {
    return loopButton_->isChecked();
}

void PlaybackBar::setLoop(bool loop) {
    loopButton_->setChecked(loop);
}

void PlaybackBar::play() {
    if (duration_ <= 0.0 || isPlaying())
        return;
    if (position_ >= 1.0)
        setPosition(0.0);
    clock_.start();
    timer_.start();
    playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
    playButton_->setToolTip(tr("Pause (Space)"));
    emit playingChanged(true);
}

void PlaybackBar::pause() {
    if (!isPlaying())
        return;
    timer_.stop();
    playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    playButton_->setToolTip(tr("Play (Space)"));
    emit playingChanged(false);
}

void PlaybackBar::togglePlay() {
    if (isPlaying())
        pause();
    else
        play();
}

void PlaybackBar::stepForward() {
    pause();
    for (double k : keyframes_)
        if (k > position_ + 1e-9) {
            setPosition(k);
            return;
        }
    setPosition(keyframes_.empty() ? position_ + 0.01 : 1.0);
}

void PlaybackBar::stepBack() {
    pause();
    for (auto k = keyframes_.rbegin(); k != keyframes_.rend(); ++k)
        if (*k < position_ - 1e-9) {
            setPosition(*k);
            return;
        }
    setPosition(keyframes_.empty() ? position_ - 0.01 : 0.0);
}

void PlaybackBar::tick() {
    // Advance by the wall time really passed, so a slow frame does not slow
    // the motion down.
    const double dt = clock_.restart() / 1000.0;
    double next = position_ + dt * speed_ / duration_;
    if (next >= 1.0) {
        if (loops()) {
            next = std::fmod(next, 1.0);
        } else {
            setPosition(1.0);
            pause();
            return;
        }
    }
    setPosition(next);
}

void PlaybackBar::showPosition() {
    timeLabel_->setText(
        tr("%1 / %2 s").arg(clockText(position_ * duration_), clockText(duration_)));
}

}  // namespace mex

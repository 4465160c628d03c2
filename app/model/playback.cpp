#include "model/playback.h"

#include <algorithm>
#include <cmath>

namespace app {

void advancePlayback(Playback& playback, double wallSeconds, double duration) {
    duration = std::max(0.0, duration);
    if (playback.playing && duration > 0.0) {
        playback.time += std::max(0.0, wallSeconds) * playback.rate;
        if (playback.time >= duration) {
            if (playback.loop) {
                playback.time = std::fmod(playback.time, duration);
            } else {
                playback.time = duration;
                playback.playing = false;
            }
        }
    } else if (playback.playing) {
        playback.playing = false;  // nothing to play
    }
    playback.time = std::clamp(playback.time, 0.0, duration);
}

void togglePlay(Playback& playback, double duration) {
    if (playback.playing) {
        playback.playing = false;
        return;
    }
    if (duration <= 0.0) return;
    if (playback.time >= duration) playback.time = 0.0;
    playback.playing = true;
}

void stopPlayback(Playback& playback) {
    playback.playing = false;
    playback.time = 0.0;
}

}  // namespace app

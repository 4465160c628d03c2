#pragma once

namespace app {

// The animation clock of the editor: play/pause, stop, loop, rate. Pure.
struct Playback {
    // Current animation time in seconds, in [0, duration].
    double time = 0.0;
    bool playing = false;
    // When playing reaches the end: true starts over at 0, false stops at the end.
    bool loop = true;
    // Animation seconds per wall-clock second, in [0.05, 20].
    double rate = 1.0;
};

// Advance `playback` by `wallSeconds` (>= 0) of real time for an animation of `duration` seconds;
// clamps time into [0, duration] even when paused (the path may have become shorter).
void advancePlayback(Playback& playback, double wallSeconds, double duration);
// Toggle play/pause; playing from the very end (not looping) restarts at 0.
void togglePlay(Playback& playback, double duration);
// Pause and go back to t = 0.
void stopPlayback(Playback& playback);

}  // namespace app

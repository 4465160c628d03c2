#!/usr/bin/env bash
# Tests of `camera-editor render` (run under Xvfb: each GL run starts its own xvfb-run).
#   render_test.sh MODE EDITOR CHECKER SCENE WORKDIR
# MODE:
#   frames      PNG frames: one per `sample` row, numbered from frame_000000.png, right size, not
#               blank, progress on stderr; a second, shorter render removes the stale frames
#   video       OUT.mp4: ffprobe counts one frame per `sample` row (exit 77, skipped, without ffmpeg)
#   screenshot  frame k of `render --size (viewport size)` equals the editor's screenshot with
#               --look-through --time k/fps, pixel for pixel over the viewport (its HUD text rows
#               left out); a frame of another time does not
#   chunks      --frames: 0:40 rendered once and as 0:13, 13:27, 27:40 gives the same files, byte
#               for byte, numbered alike; a chunk before the end leaves later frames alone;
#               --png-level 9 decodes to the same pixels as the default level
#   usage       bad usage and input: odd video size, missing ffmpeg, no keyframes, bad options
set -euo pipefail
mode=$1 editor=$2 checker=$3 scene=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
export XDG_CONFIG_HOME="$work/config"
xvfb() { timeout 300 "$(dirname "$0")/../support/with_xvfb.sh" "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
rows() { "$editor" sample "$scene" --fps "$1" | tail -n +2 | wc -l; }

case $mode in
frames)
    fps=4
    n=$(rows $fps)
    [ "$n" -gt 2 ] || fail "sample printed only $n rows"
    xvfb "$editor" render "$scene" --fps $fps --size 320x180 -o "$work/frames" 2> "$work/stderr.txt"
    cat "$work/stderr.txt"
    count=$(find "$work/frames" -name 'frame_*.png' | wc -l)
    [ "$count" -eq "$n" ] || fail "$count PNG frames, sample printed $n rows"
    for ((k = 0; k < n; ++k)); do
        [ -s "$(printf '%s/frames/frame_%06d.png' "$work" $k)" ] || fail "frame $k missing"
    done
    [ -z "$(find "$work/frames" -name '*.tmp')" ] || fail "temporary files left"
    grep -q "frame $n of $n, time left" "$work/stderr.txt" || fail "no progress line 'frame $n of $n' on stderr"
    # A failed draw leaves one colour (the sky it was cleared to, or black). Legitimate frames can
    # have few: the path ends facing a building wall (frame 163: sky and wall, 2 colours), so each
    # frame needs 2 and the median frame 200 (measured: ~900 at this size).
    "$checker" nonblank --size 320x180 --min-colours 2 --median-colours 200 "$work"/frames/frame_*.png
    # A shorter render into the same folder: frames past its end are removed.
    m=$(rows 1)
    xvfb "$editor" render "$scene" --fps 1 --size 64x36 -o "$work/frames" 2> /dev/null
    count=$(find "$work/frames" -name 'frame_*.png' | wc -l)
    [ "$count" -eq "$m" ] || fail "after a render of $m frames into the same folder, $count frames are there"
    echo "frames: $n frames at $fps fps (= sample rows), then $m"
    ;;
video)
    command -v ffmpeg > /dev/null && command -v ffprobe > /dev/null || { echo "ffmpeg not installed: skipped"; exit 77; }
    fps=5
    n=$(rows $fps)
    xvfb "$editor" render "$scene" --fps $fps --size 320x180 -o "$work/flythrough.mp4" 2> "$work/stderr.txt"
    cat "$work/stderr.txt"
    test -s "$work/flythrough.mp4" || fail "no video"
    [ -z "$(find "$work" -name '.flythrough.partial-*')" ] || fail "temporary video left"
    frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$work/flythrough.mp4")
    size=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=s=x:p=0 "$work/flythrough.mp4")
    [ "$frames" -eq "$n" ] || fail "ffprobe counts $frames frames, sample printed $n rows"
    [ "$size" = 320x180 ] || fail "video is $size"
    # The video's first frame looks like the PNG frame 0 (lossy: compare loosely).
    xvfb "$editor" render "$scene" --fps $fps --size 320x180 -o "$work/frames" 2> /dev/null
    ffmpeg -v error -i "$work/flythrough.mp4" -frames:v 1 "$work/video0.png"
    "$checker" compare "$work/video0.png" "$work/frames/frame_000000.png" --at 0,0 --max-diff 40 --max-bad-fraction 0.02
    echo "video: $frames frames = sample rows"
    ;;
screenshot)
    fps=4
    n=$(rows $fps)
    shot=$work/editor.png
    # Which k: a frame in the middle of the path, where the view is busy.
    k=$((n / 2))
    t=$(awk -v k=$k -v f=$fps 'BEGIN { printf "%.17g", k / f }')
    xvfb "$editor" --screenshot "$shot" --frames 3 --look-through --time "$t" "$scene" > "$work/viewport.txt"
    read -r word x y w h < "$work/viewport.txt"
    [ "$word" = viewport ] || fail "the editor printed no viewport line: $(cat "$work/viewport.txt")"
    for v in $x $y $w $h; do [[ $v =~ ^[0-9]+$ ]] || fail "viewport $x $y $w $h is not whole pixels"; done
    echo "editor viewport at $x,$y size ${w}x$h, time $t = frame $k of $n at $fps fps"
    xvfb "$editor" render "$scene" --fps $fps --size "${w}x$h" -o "$work/frames" 2> /dev/null
    frame=$(printf '%s/frames/frame_%06d.png' "$work" $k)
    "$checker" nonblank --size "${w}x$h" "$frame"
    # The HUD text ("Path camera t = ...") is drawn in the top 24 rows of the viewport. Boxes and
    # sky come out identical; the ground grid's anti-aliased lines (fwidth, computed per 2x2 pixel
    # quad) differ slightly where the editor's viewport starts on an odd framebuffer row: allow a
    # channel difference of 8 everywhere and larger ones on 0.1% of the pixels (measured: 2 pixels).
    "$checker" compare "$shot" "$frame" --at "$x,$y" --skip-top 24 --max-diff 8 --max-bad-fraction 0.001 \
        --diff "$work/difference.png"
    # The comparison tells poses apart: the frames 1/fps before and after are not the screenshot
    # (about 18% of their pixels differ by more than 8).
    for j in $((k - 1)) $((k + 1)); do
        other=$(printf '%s/frames/frame_%06d.png' "$work" $j)
        if "$checker" compare "$shot" "$other" --at "$x,$y" --skip-top 24 --max-diff 8 --max-bad-fraction 0.001; then
            fail "frame $j also matches the screenshot of frame $k"
        fi
    done
    echo "screenshot: frame $k equals the editor's view at t = $t"
    ;;
chunks)
    fps=1
    n=$(rows $fps)
    [ "$n" -ge 40 ] || fail "the demo has only $n frames at $fps fps"
    xvfb "$editor" render "$scene" --fps $fps --size 160x90 --frames 0:40 -o "$work/whole" 2> /dev/null
    for range in 13:27 0:13 27:40; do
        xvfb "$editor" render "$scene" --fps $fps --size 160x90 --frames $range -o "$work/chunks" 2> /dev/null
    done
    count=$(find "$work/whole" -name 'frame_*.png' | wc -l)
    [ "$count" -eq 40 ] || fail "--frames 0:40 wrote $count frames"
    for ((k = 0; k < 40; ++k)); do
        f=$(printf 'frame_%06d.png' $k)
        cmp -s "$work/whole/$f" "$work/chunks/$f" || fail "$f of the chunked render differs from the whole render's"
    done
    [ "$(find "$work/chunks" -name 'frame_*.png' | wc -l)" -eq 40 ] || fail "the chunks wrote other frames than 0..39"
    # A chunk that ends before the path's end leaves frames after it (another chunk's) in place.
    xvfb "$editor" render "$scene" --fps $fps --size 160x90 --frames 5:6 -o "$work/chunks" 2> /dev/null
    [ -e "$work/chunks/frame_000039.png" ] || fail "a chunk removed frames after its range"
    # The same frames from the whole render without --frames; a smaller file at level 9, same pixels.
    xvfb "$editor" render "$scene" --fps $fps --size 160x90 --png-level 9 -o "$work/level9" 2> /dev/null
    [ "$(find "$work/level9" -name 'frame_*.png' | wc -l)" -eq "$n" ] || fail "the whole render did not write $n frames"
    "$checker" compare "$work/level9/frame_000020.png" "$work/whole/frame_000020.png" --at 0,0 --max-diff 0
    ! cmp -s "$work/level9/frame_000020.png" "$work/whole/frame_000020.png" || fail "--png-level 9 wrote the same bytes as level 1"
    echo "chunks: 0:40 = 0:13 + 13:27 + 27:40 byte for byte"
    ;;
usage)
    expect() {  # expect CODE MESSAGE-PART COMMAND...
        local code=$1 text=$2 rc=0; shift 2
        "$@" > "$work/out.txt" 2> "$work/err.txt" || rc=$?
        [ "$rc" -eq "$code" ] || fail "exit $rc (want $code) from: $* ($(head -c 300 "$work/err.txt"))"
        grep -qF -- "$text" "$work/err.txt" || fail "no '$text' in the message of: $* ($(head -c 300 "$work/err.txt"))"
    }
    expect 2 "even width and height" "$editor" render "$scene" --fps 10 --size 321x180 -o "$work/odd.mp4"
    expect 2 "render needs --fps" "$editor" render "$scene" --size 320x180 -o "$work/f"
    expect 2 "render needs -o" "$editor" render "$scene" --fps 10
    expect 2 "render needs a FILE" "$editor" render --fps 10 -o "$work/f"
    expect 2 "--size must be WxH" "$editor" render "$scene" --fps 10 --size 0x10 -o "$work/f"
    expect 2 "--fps must be a positive number" "$editor" render "$scene" --fps -1 -o "$work/f"
    expect 2 "--png-level must be 0 .. 12" "$editor" render "$scene" --fps 10 --png-level 13 -o "$work/f"
    expect 2 "--preset must be an x264 preset" "$editor" render "$scene" --fps 10 --preset quick -o "$work/f.mp4"
    expect 2 "--crf must be 0 .. 51" "$editor" render "$scene" --fps 10 --crf 52 -o "$work/f.mp4"
    expect 2 "--frames must be A:B" "$editor" render "$scene" --fps 10 --frames 5:5 -o "$work/f"
    expect 2 "--frames must be A:B" "$editor" render "$scene" --fps 10 --frames 7 -o "$work/f"
    expect 1 "are not within the path's" "$editor" render "$scene" --fps 1 --frames 40:100 -o "$work/f"
    expect 1 "ffmpeg is not on PATH" env PATH=/nonexistent "$editor" render "$scene" --fps 10 --size 320x180 -o "$work/v.mp4"
    echo '{"version": 1, "keyframes": []}' > "$work/empty.json"
    expect 1 "no keyframes" "$editor" render "$work/empty.json" --fps 10 -o "$work/f"
    expect 1 "error:" "$editor" render "$work/missing.json" --fps 10 -o "$work/f"
    "$editor" render --help | grep -q "usage: camera-editor render" || fail "no render --help"
    "$editor" --help | grep -q "camera-editor render" || fail "render not in --help"
    [ ! -e "$work/v.mp4" ] && [ ! -e "$work/odd.mp4" ] || fail "a refused render left a file"
    echo "usage: ok"
    ;;
*) echo "unknown mode $mode" >&2; exit 2 ;;
esac

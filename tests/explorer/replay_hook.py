"""Recorded-run explorer script used by check_explorer_runs.py: before the window opens it
draws only the second run; at the first frame it seeks to 1.2 s; key c writes the explorer's
state, key v shows both runs overlaid, key u opens the first folder once more."""
import json
import sys

out = sys.argv[1]
ex = bs.explorer()
ex.shown = [1]
ex.overlay = False
frames = [0]


@bs.on_frame
def first(e):
    frames[0] += 1
    if frames[0] == 1:
        e.time = 1.2


@bs.on_key("c", help="dump the explorer's state for the test")
def dump(e):
    with open(out + "/replay_state.json", "w") as f:
        json.dump({"runs": e.runs, "dirs": e.dirs, "time": e.time, "end": e.end,
                   "overlay": e.overlay, "shown": e.shown, "playing": e.playing,
                   "speed": e.speed, "frames": frames[0]}, f)


@bs.on_key("u", help="open the first run's folder once more")
def more(e):
    e.open(e.dirs[0])
    try:
        e.open(e.dirs[0] + "/no_such_run")
    except Exception as err:  # InputError: refused, nothing changed
        with open(out + "/open_error.txt", "w") as f:
            f.write(str(err))


@bs.on_key("v", help="both runs overlaid")
def both(e):
    e.shown = [0, 1]
    e.overlay = True

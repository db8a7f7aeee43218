"""Explorer script of the soak (tests/soak/soak.py): in a loop, every few frames, it changes the
clutch torque (a live change), the wave frequency and the initial pendulum angle (each restarts the
run) and now and then resets; the soak driver adds pauses, resets and PNG / MP4 captures through
the window (keys and the panel's buttons). Writes the frame count to OUT/explorer_frames.txt."""
import sys

out = sys.argv[1]
frame = [0]


@bs.on_frame
def cycle(sim):
    frame[0] += 1
    n = frame[0]
    if n % 25 == 0:
        sim.set("pto.torque", 0.05 + 0.05 * (n // 25 % 7))
    if n % 90 == 0:
        sim.set("waves.frequency_hz", 0.6 + 0.1 * (n // 90 % 8))
    if n % 140 == 0:
        sim.set("pendulum.initial_angle", -1.0 + 0.25 * (n // 140 % 9))
    if n % 400 == 0:
        sim.reset()
    if n % 50 == 0:
        with open(out + "/explorer_frames.txt", "w") as f:
            f.write(str(n))

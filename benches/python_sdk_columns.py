"""The official Python SDK writing the transforms of the bench's SLERP lesson, column by column:
the reference the end_to_end bench sets quatlesson's recordings beside.

    python benches/python_sdk_columns.py FRAMES OUT.rrd W X Y Z

Writes one `Transform3D` quaternion per animation frame, SLERP from the identity to (W, X, Y, Z)
over FRAMES frames, with the same three timelines as quatlesson (step, frame, time), in one
`send_columns` call, to OUT.rrd. Every frame is written: this is what the SDK does with the
motion as it comes.
"""

import sys

import numpy as np
import rerun as rr


def main() -> None:
    frames = int(sys.argv[1])
    out = sys.argv[2]
    goal = np.array([float(c) for c in sys.argv[3:7]])  # w, x, y, z

    # SLERP from the identity: q(t) = (cos(tθ/2), sin(tθ/2) â), for t = k / frames, k = 0..frames.
    half = np.arccos(np.clip(goal[0], -1.0, 1.0))
    axis = goal[1:] / np.linalg.norm(goal[1:])
    t = np.arange(frames + 1) / frames
    xyzw = np.empty((frames + 1, 4))
    xyzw[:, :3] = np.sin(t * half)[:, None] * axis
    xyzw[:, 3] = np.cos(t * half)

    ticks = np.arange(frames + 1)
    steps = np.where(ticks == 0, 0, 1)
    seconds = 3.0 + 1.0 + 1.5 * np.maximum(frames / 60.0, 1.0) * t

    rec = rr.RecordingStream("quatlesson-python-reference", recording_id=f"python-{frames}")
    rec.save(out)
    rec.send_columns(
        "world/frames/body",
        indexes=[
            rr.TimeColumn("step", sequence=steps),
            rr.TimeColumn("frame", sequence=ticks),
            rr.TimeColumn("time", duration=seconds),
        ],
        columns=rr.Transform3D.columns(quaternion=xyzw.astype(np.float32)),
    )
    rec.flush()
    rec.disconnect()


if __name__ == "__main__":
    main()

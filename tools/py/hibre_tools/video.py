"""hibre video LOG: an MP4 of a run: the top view (the world, the robot, its
laser points, its path, the target) beside the camera frame with the tracked
features, one video frame per camera frame, at the logged rate or faster.

Encoded by ffmpeg (Debian's, which ./hibre installs) through matplotlib."""
import argparse
import bisect
import math
import os
import shutil
import sys

from . import draw, logio, rundata
from . import image as image_frame

LASER = "HIBRE_HW/laser"


def laser_points(m, pose):
    """World (x, y) of the valid beams of a scan_t or hw_laser_t at a robot pose.
    The laser sits at the base's centre, facing ahead (hibre-sim's default mount)."""
    x, y, th = pose
    valid = getattr(m, "valid", None)
    valid = list(valid) if valid is not None else None  # lcm-gen decodes boolean arrays as map()
    pts = []
    for i, r in enumerate(m.ranges):
        ok = valid[i] if valid is not None else (math.isfinite(r) and 0 < r < m.range_max)
        if ok:
            a = th + m.angle_min + i * m.angle_increment
            pts.append((x + r * math.cos(a), y + r * math.sin(a)))
    return pts


def collect(path, types):
    """One pass: camera frames (kept encoded), truth poses, scans and features by frame."""
    clock = logio.RunClock(types)
    frames, truth_t, poses, scans, features = [], [], [], [], {}
    has_scan = False
    for e in logio.Log(path):
        t = clock.advance(e)
        if e.channel == rundata.CAMERA:
            frames.append((t, bytes(e.data)))
        elif e.channel == rundata.TRUTH:
            m = types.decode(e.data)
            if m is not None:
                truth_t.append(t)
                poses.append((m.x, m.y, m.theta))
        elif e.channel in (rundata.SCAN, LASER):
            if e.channel == LASER and has_scan:
                continue
            m = types.decode(e.data)
            if m is None:
                continue
            if e.channel == rundata.SCAN and not has_scan:
                has_scan, scans = True, []  # the driver's validated scans replace the raw ones
            scans.append((t, m))
        elif e.channel == rundata.FEATURES:
            m = types.decode(e.data)
            if m is not None and m.n_points:
                features[m.frame_utime] = [(p.u, p.v, bool(p.valid)) for p in m.points]
    return frames, truth_t, poses, scans, features


def latest(ts, t):
    i = bisect.bisect_right(ts, t) - 1
    return i if i >= 0 else None


def render(path, out, speed, types):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FFMpegWriter
    frames, truth_t, poses, scans, features = collect(path, types)
    if not poses:
        raise SystemExit(f"hibre video: {path}: no ground truth (HIBRE_SIM/truth) to draw")
    if not frames:  # no camera: a top view only, at 10 frames per second of the run
        frames = [(truth_t[0] + k * 0.1, None) for k in range(int((truth_t[-1] - truth_t[0]) / 0.1) + 1)]
    rate = (len(frames) - 1) / max(frames[-1][0] - frames[0][0], 1e-9) if len(frames) > 1 else 10.0
    fps = max(1.0, rate * speed)
    ctx = rundata.run_context(path)
    fig, (top, cam) = plt.subplots(1, 2, figsize=(12.8, 5.4))
    draw.world_top_view(top, ctx["world"])
    path_line, = top.plot([], [], color="tab:blue", lw=1.2, label="path")
    laser, = top.plot([], [], ".", color="tab:orange", ms=2, label="laser")
    robot = [None]
    top.legend(fontsize=7, loc="upper left")
    scan_t = [s[0] for s in scans]
    img_t = types["image_t"]
    first = img_t.decode(frames[0][1]) if frames[0][1] else None
    size = (first.width, first.height) if first else (640, 480)
    image = cam.imshow([[0] * size[0]] * size[1], cmap="gray", vmin=0, vmax=255, extent=(0, size[0], size[1], 0))
    draw.image_plane(cam, size)
    ok_pts, bad_pts = cam.plot([], [], "o", mfc="none", mec="tab:green", ms=10, ls="")[0], \
        cam.plot([], [], "x", color="tab:red", ms=10, ls="")[0]
    title = fig.suptitle("")
    writer = FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    with writer.saving(fig, out, dpi=100):
        for t, data in frames:
            i = latest(truth_t, t)
            if i is None:
                continue
            x, y, th = poses[i]
            path_line.set_data([p[0] for p in poses[:i + 1]], [p[1] for p in poses[:i + 1]])
            if robot[0] is not None:
                robot[0].remove()
            robot[0] = draw.robot_marker(top, x, y, th, color="tab:blue")
            j = latest(scan_t, t)
            pts = laser_points(scans[j][1], poses[i]) if j is not None else []
            laser.set_data([p[0] for p in pts], [p[1] for p in pts])
            if data is not None:
                img = img_t.decode(data)
                try:
                    pixels = image_frame.gray_pixels(img)
                except image_frame.FrameError as err:  # one bad frame: said, and the last one kept
                    print(f"{path}: camera frame at {t:.3f} s: {err}", file=sys.stderr)
                else:
                    image.set_data(memoryview(pixels).cast("B", (img.height, img.width)))
                pts = features.get(img.utime, [])
                ok_pts.set_data([p[0] for p in pts if p[2]], [p[1] for p in pts if p[2]])
                bad_pts.set_data([p[0] for p in pts if not p[2]], [p[1] for p in pts if not p[2]])
            title.set_text(f"{os.path.basename(os.path.dirname(os.path.abspath(path)))}   t = {t:6.2f} s")
            writer.grab_frame()
    plt.close(fig)
    return len(frames), fps


def main(argv=None):
    p = argparse.ArgumentParser(prog="hibre video", description=__doc__.split("\n\n")[0])
    p.add_argument("log", help="a run's run.lcmlog")
    p.add_argument("--out", help="the MP4 file (default: run.mp4 beside the log)")
    p.add_argument("--speed", type=float, default=1.0, help="times the logged rate (default 1)")
    args = p.parse_args(sys.argv[1:] if argv is None else argv)
    if not os.path.isfile(args.log):
        p.error(f"{args.log}: no such file")
    if not args.speed > 0:
        p.error("--speed must be > 0")
    if shutil.which("ffmpeg") is None:
        print("hibre video: ffmpeg is not installed (./hibre installs Debian's ffmpeg as root; "
              "else: sudo apt-get install ffmpeg)", file=sys.stderr)
        return 1
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.log)), "run.mp4")
    n, fps = render(args.log, out, args.speed, logio.Types())
    print(f"{out}: {n} frames at {fps:.1f} frames/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

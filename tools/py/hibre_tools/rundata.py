"""What the plots and the video draw, taken from a run's log: plain series
(lists of numbers) per channel, and the run's world and limits from its
folder. No drawing here, so that tests compare these series with the log."""
import json
import os
from dataclasses import dataclass, field

from . import logio

TRUTH, ODOMETRY, MOTORS = "HIBRE_SIM/truth", "HIBRE/base/odometry", "HIBRE_HW/motors"
FEATURES, SERVO, SCAN, CAMERA = "HIBRE/tracker/features", "HIBRE/servo/servo", "HIBRE/sick/scan", "HIBRE_HW/camera"
WALL = "HIBRE/servo/wall"
WANTED = {TRUTH, ODOMETRY, MOTORS, FEATURES, SERVO, WALL}


@dataclass
class Series:
    t: list = field(default_factory=list)
    rows: list = field(default_factory=list)  # one dict per message

    def column(self, key):
        return [r[key] for r in self.rows]


@dataclass
class RunData:
    name: str
    truth: Series = field(default_factory=Series)      # x, y, theta, v, w, collision
    odometry: Series = field(default_factory=Series)   # v, w, q_ri, q_le
    motors: Series = field(default_factory=Series)     # q_ri, q_le, q_pan
    features: Series = field(default_factory=Series)   # points [(u, v, valid)], lost, state
    servo: Series = field(default_factory=Series)      # lambdas, mu, s_star_px, state
    wall: Series = field(default_factory=Series)       # the line tasks: task, state, distance, e, blending
    image_size: tuple = (640, 480)
    damaged: bool = False


def row_of(channel, m):
    """The fields a figure needs from one decoded message."""
    if channel == TRUTH:
        return {"x": m.x, "y": m.y, "theta": m.theta, "v": m.v, "w": m.w, "collision": bool(m.collision)}
    if channel == ODOMETRY:
        return {"v": m.v, "w": m.w, "q_ri": m.q_ri, "q_le": m.q_le}
    if channel == MOTORS:
        return {"q_ri": m.q_ri, "q_le": m.q_le, "q_pan": m.q_pan}
    if channel == FEATURES:
        return {"points": [(p.u, p.v, bool(p.valid)) for p in m.points], "lost": bool(m.lost_this_frame),
                "state": m.state, "u0": m.u0, "v0": m.v0}
    if channel == SERVO:
        # mu (eq. 11-12) and avoid's activity once the servo blends; absent before.
        return {"lambdas": list(m.lambdas), "mu": getattr(m, "mu", None), "state": m.state,
                "s_star_px": [list(p) for p in m.s_star_px], "error_max_px": m.error_max_px,
                "blending": bool(getattr(m, "blending", False))}
    if channel == WALL:
        if m.task == "idle":
            return None
        return {"task": m.task, "state": m.state, "wall_distance_m": m.wall_distance_m,
                "wall_angle": m.wall_angle, "e": list(m.e), "blending": bool(m.blending), "mu": m.mu}
    return None


def load(path, types=None, warn=None):
    """Reads the log at `path` (up to any damage) into a RunData."""
    types = types or logio.Types()
    clock = logio.RunClock(types)
    log = logio.Log(path, warn)
    data = RunData(os.path.basename(os.path.dirname(os.path.abspath(path))) or path)
    sizes = None
    for e in log:
        t = clock.advance(e)
        if e.channel == CAMERA and sizes is None:
            img = types.decode(e.data)
            if img is not None:
                sizes = (img.width, img.height)
        if e.channel not in WANTED:
            continue
        m = types.decode(e.data)
        if m is None:
            continue
        row = row_of(e.channel, m)
        if row is None:
            continue
        series = {TRUTH: data.truth, ODOMETRY: data.odometry, MOTORS: data.motors,
                  FEATURES: data.features, SERVO: data.servo, WALL: data.wall}[e.channel]
        series.t.append(t)
        series.rows.append(row)
    data.image_size = sizes or data.image_size
    data.damaged = log.damaged
    return data


def feature_tracks(data):
    """Per point index: the (u, v) of the frames where it was valid, in order."""
    tracks = {}
    for r in data.features.rows:
        for i, (u, v, valid) in enumerate(r["points"]):
            if valid:
                tracks.setdefault(i, []).append((u, v))
    return tracks


def lost_times(data):
    return [t for t, r in zip(data.features.t, data.features.rows) if r["lost"]]


def desired_points(data):
    for r in reversed(data.servo.rows):
        if r["s_star_px"]:
            return r["s_star_px"]
    return []


def task_starts(data):
    """(t, name) where each servo task began, in order: the line tasks from
    the wall poster (FollowWall, TurnCorner), GotoObject where the servo
    poster first says servoing after a stretch of not."""
    marks, last = [], None
    for t, r in zip(data.wall.t, data.wall.rows):
        if r["task"] != last and r["state"] not in ("done", "failed", "stopped"):
            marks.append((t, r["task"]))
            last = r["task"]
        elif r["state"] in ("done", "failed", "stopped"):
            last = None
    servoing = False
    for t, r in zip(data.servo.t, data.servo.rows):
        now = r["state"] == "servoing"
        if now and not servoing:
            marks.append((t, "GotoObject"))
        servoing = now
    return sorted(marks)


def avoid_times(data):
    """The times at which AVOID drove with the task (eq. 11 applied): the wall
    poster's `blending` in the line tasks, the servo poster's in GotoObject."""
    return sorted([t for t, r in zip(data.wall.t, data.wall.rows) if r["blending"]] +
                  [t for t, r in zip(data.servo.t, data.servo.rows) if r["blending"]])


def run_context(log_path):
    """The run's world (walls, circles, polygons, targets, start) and wheel
    speed limit, from the run folder's summary.json and mission.yaml; empty
    when those are missing (a log alone is still plotted)."""
    import yaml
    run_dir = os.path.dirname(os.path.abspath(log_path))
    ctx = {"world": {}, "wheel_speed_max": 5.0, "wall_distances": []}  # 5.0: the robot model's default limit
    mission, world_file = {}, None
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            world_file = json.load(f).get("world")
    except (OSError, ValueError):
        pass
    try:
        with open(os.path.join(run_dir, "mission.yaml")) as f:
            mission = yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError):
        pass
    if not (world_file and os.path.isfile(world_file)) and isinstance(mission, dict) and mission.get("world"):
        src = os.environ.get("HIBRE_SOURCE_DIR", os.path.join(os.path.dirname(logio.lcmtypes_dir()), "..", ".."))
        world_file = os.path.join(src, "sim", "worlds", f"{mission['world']}.yaml")
    try:
        with open(world_file) as f:
            ctx["world"] = yaml.safe_load(f) or {}
    except (OSError, TypeError, yaml.YAMLError):
        pass
    # Each FollowWall's d* (its wall_distance_m), in the mission's order.
    ctx["wall_distances"] = [(t.get("args") or {}).get("wall_distance_m")
                             for t in ((mission.get("tasks") or []) if isinstance(mission, dict) else [])
                             if isinstance(t, dict) and t.get("service") == "FollowWall"]
    for m in (mission.get("modules") or []) if isinstance(mission, dict) else []:
        if isinstance(m, dict) and m.get("name") == "base":
            limit = (m.get("parameters") or {}).get("max_wheel_speed", 0)
            if isinstance(limit, (int, float)) and limit > 0:
                ctx["wheel_speed_max"] = float(limit)
    return ctx

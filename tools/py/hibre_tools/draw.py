"""Drawing pieces shared by the plots and the video: the world seen from
above (walls, circles, polygons, the target, the start) and the image plane."""
import math

from matplotlib.patches import Circle, Polygon, Rectangle


def world_top_view(ax, world):
    """Walls, obstacles, targets and the start of a world file (sim/worlds/*.yaml)."""
    for w in world.get("walls") or []:
        (x0, y0), (x1, y1) = w["from"], w["to"]
        ax.plot([x0, x1], [y0, y1], color="0.3", lw=2, solid_capstyle="butt")
    for c in world.get("circles") or []:
        ax.add_patch(Circle(tuple(c["centre"]), c["radius"], color="0.5"))
    for p in world.get("polygons") or []:
        ax.add_patch(Polygon(p["vertices"], closed=True, color="0.5"))
    for i, t in enumerate(world.get("targets") or []):
        x, y = t["centre"][0], t["centre"][1]
        half = t.get("width", 0.4) / 2
        yaw = t.get("yaw", 0.0)
        # The target's board seen from above: a segment across its facing direction.
        dx, dy = -math.sin(yaw) * half, math.cos(yaw) * half
        ax.plot([x - dx, x + dx], [y - dy, y + dy], color="tab:red", lw=4,
                label="target" if i == 0 else None)
    start = (world.get("robot") or {}).get("start")
    if start:
        ax.plot(start["x"], start["y"], marker="o", color="tab:green", ms=8, ls="", label="start")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def image_plane(ax, size):
    """Axes of the image plane: pixels, v down, with the image border."""
    w, h = size
    ax.add_patch(Rectangle((0, 0), w, h, fill=False, color="k", lw=1.5))
    ax.set_xlim(-0.05 * w, 1.05 * w)
    ax.set_ylim(1.05 * h, -0.05 * h)
    ax.set_aspect("equal")
    ax.set_xlabel("u (px)")
    ax.set_ylabel("v (px)")


def robot_marker(ax, x, y, theta, size=0.3, **kw):
    """A triangle at the robot's pose, pointing where it faces."""
    pts = [(x + size * math.cos(theta), y + size * math.sin(theta)),
           (x + 0.5 * size * math.cos(theta + 2.4), y + 0.5 * size * math.sin(theta + 2.4)),
           (x + 0.5 * size * math.cos(theta - 2.4), y + 0.5 * size * math.sin(theta - 2.4))]
    return ax.add_patch(Polygon(pts, closed=True, **kw))

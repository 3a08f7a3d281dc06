"""An independent check of a run with agents: it moves the agents itself (from the
scenario's waypoints and triggers, read from the files, not from the C++), puts the
ego's footprint where trace.csv says it was, and finds every contact and each
agent's least distance by its own geometry (circle or rectangle against the
footprint's rectangle). Nothing here calls parkstack's code."""
import csv
import math


def _leg_heading(a, b):
    h = math.atan2(b["y"] - a["y"], b["x"] - a["x"])
    return h + math.pi if b.get("reverse") else h


def agent_pose(agent, elapsed):
    """(x, y, heading, present) of an agent `elapsed` seconds after it started (negative: not yet)."""
    w = agent["waypoints"]
    heading = agent.get("heading_rad")
    if heading is None:
        heading = _leg_heading(w[0], w[1]) if len(w) > 1 else 0.0
    x, y = w[0]["x"], w[0]["y"]
    if elapsed <= 0:
        return x, y, heading, True
    t = elapsed
    for i, p in enumerate(w):
        if i > 0:
            q = w[i - 1]
            length = math.hypot(p["x"] - q["x"], p["y"] - q["y"])
            leg = length / p["speed_mps"]
            heading = _leg_heading(q, p)
            if t < leg:
                f = t / leg
                return q["x"] + f * (p["x"] - q["x"]), q["y"] + f * (p["y"] - q["y"]), heading, True
            t -= leg
            x, y = p["x"], p["y"]
        if t < p.get("wait_s", 0.0):
            return x, y, heading, True
        t -= p.get("wait_s", 0.0)
    return x, y, heading, agent.get("at_end", "stay") != "leave"


def start_time(agent, rows):
    """When the agent starts, from the ego's rows (t, x, y, gear) as trace.csv has them."""
    s = agent.get("start", {"time_s": 0.0})
    delay = s.get("delay_s", 0.0)
    if "time_s" in s:
        return s["time_s"] + delay
    for r in rows:
        if "ego_near" in s and math.hypot(r["x"] - s["ego_near"][0], r["y"] - s["ego_near"][1]) <= s["distance_m"]:
            return r["t"] + delay
        if "ego_gear" in s and r["gear"] == (1 if s["ego_gear"] == "forward" else -1):
            return r["t"] + delay
    return None


def _rectangle(cx, cy, heading, back, front, half_width):
    """Corners of a rectangle from `back` to `front` along the heading and half_width each side of (cx, cy)."""
    c, s = math.cos(heading), math.sin(heading)
    out = []
    for a, b in ((back, -half_width), (front, -half_width), (front, half_width), (back, half_width)):
        out.append((cx + c * a - s * b, cy + s * a + c * b))
    return out


def _point_segment(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    L = ax * ax + ay * ay
    f = 0.0 if L == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / L))
    return math.hypot(p[0] - a[0] - f * ax, p[1] - a[1] - f * ay)


def _inside(p, poly):
    sign = None
    for i in range(4):
        a, b = poly[i], poly[(i + 1) % 4]
        cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        if sign is None:
            sign = cross >= 0
        elif (cross >= 0) != sign:
            return False
    return True


def _segments_cross(a, b, c, d):
    def orient(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    return orient(a, b, c) * orient(a, b, d) < 0 and orient(c, d, a) * orient(c, d, b) < 0


def rectangles_distance(p, q):
    if any(_inside(v, q) for v in p) or any(_inside(v, p) for v in q):
        return 0.0
    for i in range(4):
        for j in range(4):
            if _segments_cross(p[i], p[(i + 1) % 4], q[j], q[(j + 1) % 4]):
                return 0.0
    return min(min(_point_segment(v, q[j], q[(j + 1) % 4]) for v in p for j in range(4)),
               min(_point_segment(v, p[j], p[(j + 1) % 4]) for v in q for j in range(4)))


def circle_distance(centre, radius, poly):
    if _inside(centre, poly):
        return 0.0
    return max(0.0, min(_point_segment(centre, poly[j], poly[(j + 1) % 4]) for j in range(4)) - radius)


def check(car, agents, trace_csv):
    """Per agent: its start, least distance and the first row (time) in contact, from the trace alone."""
    rows = []
    with open(trace_csv) as f:
        for r in csv.DictReader(f):
            rows.append({"t": float(r["t"]), "x": float(r["x"]), "y": float(r["y"]), "heading": float(r["heading"]),
                         "gear": int(float(r["gear"]))})
    out = []
    for a in agents:
        start = start_time(a, rows)
        least, first_contact = math.inf, None
        for r in rows:
            x, y, h, present = agent_pose(a, r["t"] - start if start is not None else -1.0)
            if not present:
                continue
            ego = _rectangle(r["x"], r["y"], r["heading"], -car["rear_overhang"], car["length"] - car["rear_overhang"],
                             car["width"] / 2)
            if a["kind"] == "pedestrian":
                d = circle_distance((x, y), a.get("radius_m", 0.3), ego)
            else:
                d = rectangles_distance(_rectangle(x, y, h, -a["length_m"] / 2, a["length_m"] / 2, a["width_m"] / 2), ego)
            least = min(least, d)
            if d <= 0.0 and first_contact is None:
                first_contact = r["t"]
        out.append({"name": a["name"], "start_s": start, "min_distance_m": least, "contact_t": first_contact})
    return out

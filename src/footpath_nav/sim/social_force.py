"""Reactive pedestrians: a social force model whose interaction between agents is Karamouzas,
Skinner and Guy's anticipatory power law (Phys. Rev. Lett. 113, 238701, 2014), walls and
obstacles as in Helbing and Molnar's social force model (Phys. Rev. E 51, 4282, 1995).

Each walker is driven toward its next waypoint at its own speed (relaxation time TAU), pushed by
the others and the robot with the energy E = K / tau^2 * exp(-tau / TAU0) of the time tau to
their collision (if each kept its velocity), and pushed from walls and obstacles by
U0 / R_WALL * exp(-d / R_WALL) of its distance d to them. The power law makes people anticipate:
they turn aside early for a robot crossing ahead and let one that stands pass by, where the 1995
model's repulsion of distance alone brings them to a stop against it. A symmetric head-on meeting
has no side to turn to; people keep to one side there (KEEP_RIGHT), and so do these walkers.

The scripted Pedestrian of core.py stays the worst case: blind to the robot.
"""
import math

K = 1.5  # m^2/s^2: the power law's strength (Karamouzas et al.)
TAU0 = 3.0  # s: the horizon beyond which a collision time no longer matters
TAU = 0.5  # s: relaxation toward the desired velocity
U0 = 1.0  # m^2/s^2: strength of the repulsion of walls and obstacles
R_WALL = 0.1  # m: its range, from the walker's body (the 1995 model's 10 and 0.2 are from a point)
PERSONAL_SPACE = 0.3  # m: added to the radii in the collision time (people pass a robot wide)
KEEP_RIGHT = math.radians(15.0)  # the avoidance turned this far to the walker's right
MAX_ACCEL = 5.0  # m/s^2: a person's push and brake, the cap of the avoidance force
CONTACT_ACCEL = 10.0  # m/s^2 apart while two bodies overlap (tau is 0 there)
MAX_SPEED_FACTOR = 1.3  # a pushed walker may hurry up to this times its own speed
SENSING = 10.0  # m: agents further off are not reacted to
REACHED = 0.3  # m: a waypoint this close counts as reached (a walker pushed aside still gets there)


class Agent:
    """What a walker sees of another agent: a disc and its velocity."""

    def __init__(self, x, y, vx, vy, radius):
        self.x, self.y, self.vx, self.vy, self.radius = x, y, vx, vy, radius


def avoidance(px, py, vx, vy, radius, o):
    """The power law's force (m/s^2) on an agent at (px, py) moving at (vx, vy) from agent o:
    -dE/dx of E(tau), tau the time to collision of the two discs; zero when they do not close."""
    x, y = px - o.x, py - o.y
    ux, uy = vx - o.vx, vy - o.vy
    if x * x + y * y < (radius + o.radius) ** 2:  # overlapping: apart, hard
        d = math.hypot(x, y)
        return (CONTACT_ACCEL * x / d, CONTACT_ACCEL * y / d) if d > 1e-9 else (CONTACT_ACCEL, 0.0)
    r = radius + o.radius + PERSONAL_SPACE
    c = max(x * x + y * y - r * r, 1e-6)  # inside the personal space: collision now, pushed hardest
    a = ux * ux + uy * uy
    b = x * ux + y * uy
    disc = b * b - a * c
    if a < 1e-9 or b >= 0.0 or disc <= 0.0:
        return 0.0, 0.0  # not closing, or passing clear
    D = math.sqrt(disc)
    tau = (-b - D) / a
    if tau <= 1e-6:
        tau = 1e-6
    # E = K tau^-2 exp(-tau/TAU0); F = -dE/dtau * grad tau, grad tau = (-u - (b u - a x) / D) / a
    mag = K * math.exp(-tau / TAU0) / (tau * tau) * (2.0 / tau + 1.0 / TAU0) / a
    return (mag * (-ux - (b * ux - a * x) / D), mag * (-uy - (b * uy - a * y) / D))


def _segment_distance(px, py, a, b):
    """Distance from (px, py) to segment ab and the unit vector from the segment to the point."""
    ax, ay = a
    bx, by = b
    ex, ey = bx - ax, by - ay
    L2 = ex * ex + ey * ey
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((px - ax) * ex + (py - ay) * ey) / L2))
    qx, qy = ax + t * ex, ay + t * ey
    d = math.hypot(px - qx, py - qy)
    if d < 1e-9:
        return 0.0, (-ey / math.sqrt(L2), ex / math.sqrt(L2)) if L2 > 0 else (1.0, 0.0)
    return d, ((px - qx) / d, (py - qy) / d)


def static_boundaries(world):
    """The world's walls and glass as segments (with half their thickness) and its other
    obstacles as discs, for the walkers' boundary repulsion."""
    segments, discs = [], []
    for o in world.get("obstacles", []):
        if o.get("p0") is not None and o.get("p1") is not None:
            segments.append((tuple(o["p0"][:2]), tuple(o["p1"][:2]), 0.5 * float(o.get("thickness") or 0.1)))
        elif o.get("pos") is not None:
            size = o.get("size") or (0.3, 0.3)
            if o.get("type") in ("tree", "plant", "pillar"):
                r = float(size[0])
            else:
                r = 0.5 * math.hypot(float(size[0]), float(size[1]) if len(size) > 1 else float(size[0]))
            discs.append((tuple(o["pos"][:2]), r))
    return segments, discs


class SocialForcePedestrian:
    """Walks its waypoints as core.Pedestrian does (there and back, or round when `loop`; `delay`
    before setting off; standing `pause` s at each waypoint), but as a social-force agent that
    makes way for the robot and the other walkers. Stateful: advance() moves it by one step."""

    reactive = True

    def __init__(self, spec, boundaries=((), ())):
        self.wp = [tuple(float(c) for c in p[:2]) for p in spec["waypoints"]]
        self.speed, self.loop, self.delay = float(spec["speed"]), bool(spec["loop"]), float(spec["delay"])
        self.pause = float(spec.get("pause", 0.0))
        self.radius = float(spec.get("radius", 0.25))
        self.path = self.wp + ([self.wp[0]] if self.loop else self.wp[-2::-1])
        self.segments, self.discs = boundaries
        self.x, self.y = self.path[0]
        self.vx = self.vy = 0.0
        self.yaw = math.atan2(self.path[1][1] - self.y, self.path[1][0] - self.x)
        self.target = 1
        self.stand_until = None  # s: standing at a waypoint until then

    def pose(self, t=None):
        """Where it is now (x, y, yaw); a reactive walker has no timeline to look up."""
        return self.x, self.y, self.yaw

    def position_ahead(self, t, seconds):
        """Where it will be `seconds` after now if it keeps its velocity (standing: where it stands)."""
        return self.x + self.vx * seconds, self.y + self.vy * seconds

    def as_agent(self):
        return Agent(self.x, self.y, self.vx, self.vy, self.radius)

    def _walking(self, t):
        return t >= self.delay and (self.stand_until is None or t >= self.stand_until)

    def force(self, t, others):
        """The acceleration (m/s^2) the model gives it now among `others` (Agents)."""
        if self._walking(t):
            tx, ty = self.path[self.target]
            dx, dy = tx - self.x, ty - self.y
            d = math.hypot(dx, dy)
            want = (self.speed * dx / d, self.speed * dy / d) if d > 1e-9 else (0.0, 0.0)
        else:
            want = (0.0, 0.0)
        fx, fy = (want[0] - self.vx) / TAU, (want[1] - self.vy) / TAU
        ax = ay = 0.0
        for o in others:
            if math.hypot(o.x - self.x, o.y - self.y) > SENSING:
                continue
            f = avoidance(self.x, self.y, self.vx, self.vy, self.radius, o)
            ax, ay = ax + f[0], ay + f[1]
        mag = math.hypot(ax, ay)
        if mag > MAX_ACCEL:
            ax, ay = ax * MAX_ACCEL / mag, ay * MAX_ACCEL / mag
        c, s = math.cos(KEEP_RIGHT), math.sin(KEEP_RIGHT)  # counter-clockwise: a brake turns right
        fx, fy = fx + c * ax - s * ay, fy + s * ax + c * ay
        for a, b, half in self.segments:
            d, (nx, ny) = _segment_distance(self.x, self.y, a, b)
            push = U0 / R_WALL * math.exp(-max(d - half - self.radius, 0.0) / R_WALL)
            fx, fy = fx + push * nx, fy + push * ny
        for (cx, cy), r in self.discs:
            dx, dy = self.x - cx, self.y - cy
            d = math.hypot(dx, dy)
            if d < 1e-9:
                continue
            push = U0 / R_WALL * math.exp(-max(d - r - self.radius, 0.0) / R_WALL)
            fx, fy = fx + push * dx / d, fy + push * dy / d
        return fx, fy

    def advance(self, t, dt, force):
        """One step of dt to time t with the acceleration `force` (computed for all walkers
        before any moves, so the update does not depend on their order)."""
        if t < self.delay:
            return
        self.vx += force[0] * dt
        self.vy += force[1] * dt
        speed = math.hypot(self.vx, self.vy)
        cap = MAX_SPEED_FACTOR * self.speed
        if speed > cap:
            self.vx, self.vy = self.vx * cap / speed, self.vy * cap / speed
        if not self._walking(t) and speed < 0.05:
            self.vx = self.vy = 0.0  # standing still, not drifting
        self.x += self.vx * dt
        self.y += self.vy * dt
        if math.hypot(self.vx, self.vy) > 0.05:
            self.yaw = math.atan2(self.vy, self.vx)
        if self.stand_until is not None and t >= self.stand_until:
            self.stand_until = None
        tx, ty = self.path[self.target]
        if self.stand_until is None and math.hypot(tx - self.x, ty - self.y) < REACHED:
            self.target = self.target + 1 if self.target + 1 < len(self.path) else 1
            if self.pause > 0:
                self.stand_until = t + self.pause


def robot_agent(x, y, yaw, v, length, width):
    """The robot as the walkers see it: the disc round its box, moving at v along its heading."""
    return Agent(x, y, v * math.cos(yaw), v * math.sin(yaw), 0.5 * math.hypot(length, width))


def advance_walkers(walkers, robot, t, dt):
    """Moves every reactive walker one step: forces first, for all, then the moves."""
    reactive = [w for w in walkers if getattr(w, "reactive", False)]
    if not reactive:
        return
    agents = {id(w): (w.as_agent() if getattr(w, "reactive", False) else _scripted_agent(w, t, dt)) for w in walkers}
    forces = [w.force(t, [robot] + [a for k, a in agents.items() if k != id(w)]) for w in reactive]
    for w, f in zip(reactive, forces):
        w.advance(t, dt, f)


def _scripted_agent(w, t, dt):
    x0, y0, _ = w.pose(t - dt)
    x1, y1, _ = w.pose(t)
    return Agent(x1, y1, (x1 - x0) / dt, (y1 - y0) / dt, float(getattr(w, "radius", 0.25)))

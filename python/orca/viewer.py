"""A live web view of a controller, on viser (its web client ships in its
wheel: the page works with no internet access). It draws the robot (its
URDF's visual meshes, through Pinocchio's viser visualizer), each Cartesian
and CoM target as a frame with a gizmo and number fields that move the
task's reference, the contact forces as arrows, the centre of mass and its
support polygon, and live plots of the tasks' errors and of the torques
against their limits; buttons pause, resume, step, restart and push.

From one's own loop:

    viewer = orca.viewer.Viewer(controller)      # http://127.0.0.1:8080
    while True:
        ...                                      # the state in
        controller.update(t, dt)
        viewer.update(t)                         # draws at 30 Hz; blocks while paused (t may be omitted)

`orca sim SCENARIO.yaml --viewer` runs a scenario under it (pushes and
restart then act on the simulation). The server listens on 127.0.0.1 unless
asked otherwise.
"""

import threading
import time as _time

import numpy as np

from . import _orca
from .math import quaternion_matrix

FRAME_RATE = 30.0  # Hz at which the view is redrawn
PLOT_SECONDS = 5.0  # how much history the plots show
PUSH_DURATION = 0.1  # s over which a push's impulse is applied
FORCE_SCALE = 1e-3  # m per N for the contact force arrows


def _quaternion_wxyz(rotation):
    """A rotation matrix as a unit quaternion [w, x, y, z]."""
    import pinocchio as pin

    q = pin.Quaternion(np.asarray(rotation, dtype=float))
    return np.array([q.w, q.x, q.y, q.z])


def _convex_hull(points):
    """The convex hull of 2-D points, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(set(map(tuple, np.round(points, 9))))
    if len(pts) < 3:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


class _RobotMeshes:
    """The robot's visual meshes, posed from the orca model's state."""

    def __init__(self, server, robot):
        import pinocchio as pin
        from pinocchio.visualize import ViserVisualizer

        urdf = _orca.robot.resolvePackageUri(robot.getUrdfUrl())
        roots = list(_orca.robot.packageSearchRoots())
        floating = robot.isFloatingBase()
        if floating:
            model, collision, visual = pin.buildModelsFromUrdf(urdf, package_dirs=roots,
                                                               root_joint=pin.JointModelFreeFlyer())
        else:
            model, collision, visual = pin.buildModelsFromUrdf(urdf, package_dirs=roots)
        self.model, self.robot = model, robot
        self.visualizer = ViserVisualizer(model, collision, visual)
        self.visualizer.initViewer(viewer=server, loadModel=True)
        # Where each of orca's joints (and each <mimic> follower) sits in Pinocchio's q.
        names = list(robot.getJointNames())
        self._driven = []  # (index in q, index in orca's joint positions)
        self._followers = []  # (index in q, leader's index, multiplier, offset)
        mimics = {m.name: m for m in robot.getMimicJoints()}
        for j in range(1, model.njoints):
            name, joint = model.names[j], model.joints[j]
            if joint.nq != 1:
                continue
            if name in names:
                self._driven.append((joint.idx_q, names.index(name)))
            elif name in mimics and mimics[name].leader in names:
                m = mimics[name]
                self._followers.append((joint.idx_q, names.index(m.leader), m.multiplier, m.offset))
        self._root_link = None
        if floating:
            self._root_link = next(f.name for f in model.frames
                                   if f.parentJoint == 1 and f.type == pin.FrameType.BODY)
        self.q = pin.neutral(model)

    def display(self):
        q_orca = np.asarray(self.robot.getJointPos())
        for iq, i in self._driven:
            self.q[iq] = q_orca[i]
        for iq, leader, multiplier, offset in self._followers:
            self.q[iq] = multiplier * q_orca[leader] + offset
        if self._root_link is not None:
            pose = self.robot.getTransform(self._root_link)
            w, x, y, z = _quaternion_wxyz(pose[:3, :3])
            self.q[:7] = [*pose[:3, 3], x, y, z, w]
        self.visualizer.display(self.q)

    def links(self):
        """The URDF's links (what a simulation can push)."""
        import pinocchio as pin

        return [f.name for f in self.model.frames if f.type == pin.FrameType.BODY]

    def set_visible(self, visible):
        self.visualizer.displayVisuals(visible)


class _Target:
    """A task's reference shown as a gizmo and three number fields; moving
    either sets the reference (and hands the task to the user: a scenario's
    trajectory no longer drives it)."""

    def __init__(self, viewer, task, kind):
        self.viewer, self.task, self.kind = viewer, task, kind
        server, name = viewer.server, task.getName()
        self._set = None  # the world pose the user gave, if any
        position, wxyz = self.reference()
        self.gizmo = server.scene.add_transform_controls(
            f"/targets/{name}", scale=0.15, position=position, wxyz=wxyz, disable_rotations=(kind == "com"))
        with server.gui.add_folder(f"Target {name}"):
            self.field = server.gui.add_vector3("position", tuple(position), step=0.001)
        self._shown, self._shown_wxyz = position, wxyz  # what the gizmo and the fields show
        self.gizmo.on_update(self._dragged)
        self.field.on_update(self._typed)

    def reference(self):
        """The task's reference in the world: what the user set, once set (the
        servo's world pose is only recomputed at the next update)."""
        if self._set is not None:
            return self._set
        if self.kind == "com":
            return np.asarray(self.task.getDesiredPosition(), dtype=float), np.array([1.0, 0.0, 0.0, 0.0])
        pose = np.asarray(self.task.servoController().getDesiredPoseInWorld())
        return pose[:3, 3].copy(), _quaternion_wxyz(pose[:3, :3])

    def _dragged(self, event):
        position, wxyz = np.array(self.gizmo.position), np.array(self.gizmo.wxyz)
        if event.phase == "end" or (np.allclose(position, self._shown, atol=1e-6)
                                    and np.allclose(wxyz, self._shown_wxyz, atol=1e-6)):
            return  # nothing moved (or the view's own placing of the gizmo)
        self.move(position, wxyz)

    def _typed(self, _event):
        position = np.array(self.field.value, dtype=float)
        if np.allclose(position, self._shown, atol=1e-6):
            return  # the view's own update of the field
        self.move(position, np.array(self.gizmo.wxyz))

    def move(self, position, wxyz):
        """Sets the task's reference to this world pose (the CoM: its position)."""
        with self.viewer.lock:
            self.viewer.held_tasks.add(self.task.getName())
            if self.kind == "com":
                self.task.setDesired(position, np.zeros(3), np.zeros(3))
            else:
                servo = self.task.servoController()
                world = np.eye(4)
                world[:3, :3], world[:3, 3] = quaternion_matrix(wxyz), position
                base = servo.getBaseFrame()
                if base:
                    world = np.linalg.solve(self.task.getRobotModel().getTransform(base), world)
                servo.setDesiredPose(world)
            self._set = (np.array(position, dtype=float), np.array(wxyz, dtype=float))
        self.show()

    def show(self):
        """The gizmo and the fields where the reference is (a trajectory moves it)."""
        position, wxyz = self.reference()
        if np.allclose(position, self._shown, atol=1e-6) and np.allclose(wxyz, self._shown_wxyz, atol=1e-6):
            return
        self._shown, self._shown_wxyz = position, wxyz
        self.gizmo.position, self.gizmo.wxyz = tuple(position), tuple(wxyz)
        self.field.value = tuple(float(p) for p in position)


class Viewer:
    """The live view of `controller` (see the module's comment), served on
    host:port (the next free port if that one is taken: see .url). `speed`
    paces update() to that many times real time (0: as fast as it comes).
    `simulation` (an orca.mujoco_bridge.MujocoSimulation, or anything with
    a body to push) shows the push controls, whose pushes take_pushes()
    hands over; `restartable` shows the restart button, after which
    update() returns False."""

    def __init__(self, controller, port=8080, host="127.0.0.1", speed=1.0, simulation=None, restartable=False):
        import viser
        import viser.uplot

        self.controller = controller
        self.robot = controller.getRobotModel()
        self.speed = speed
        self.simulation = simulation
        self.restartable = restartable
        self.lock = threading.RLock()  # the GUI's callbacks run on viser's threads
        self.held_tasks = set()
        self.paused = False
        self.restart_requested = False
        self._steps = 0
        self._pushes = []
        self._last_draw = -1.0
        self._wall_start = None
        self._clock_start = None
        self.server = viser.ViserServer(host=host, port=port, verbose=False)
        self.port = self.server.get_port()
        self.url = f"http://{host}:{self.port}"
        self.server.scene.add_grid("/ground", width=4.0, height=4.0, cell_size=0.1)
        self.meshes = _RobotMeshes(self.server, self.robot)

        tasks = list(controller.getTasks())
        self.targets = {}
        for task in tasks:
            if isinstance(task, _orca.task.CartesianTask) and task.servoController() is not None:
                self.targets[task.getName()] = _Target(self, task, "cartesian")
            elif isinstance(task, _orca.task.CoMTask):
                self.targets[task.getName()] = _Target(self, task, "com")
        self.contacts = [c for c in controller.getConstraints() if isinstance(c, _orca.constraint.FrictionContact)]
        self._com = self.server.scene.add_icosphere("/com", radius=0.02, color=(30, 90, 255))
        self._support = self.server.scene.add_line_segments("/support_polygon", np.zeros((1, 2, 3)),
                                                            colors=(20, 170, 60), thickness=0.005)
        self._forces = self.server.scene.add_arrows("/contact_forces", np.zeros((1, 2, 3)), colors=(230, 40, 40),
                                                    shaft_radius=0.006, head_radius=0.015, head_length=0.03)
        self.collision_constraints = [c for c in controller.getConstraints()
                                      if isinstance(c, _orca.constraint.CollisionAvoidanceConstraint)]
        for c in self.collision_constraints:
            if isinstance(c, _orca.constraint.ObstacleAvoidanceConstraint):
                for obstacle in c.getObstacles():
                    self._add_obstacle(obstacle)
        self._closest = self.server.scene.add_line_segments("/closest_pairs", np.zeros((1, 2, 3)),
                                                            colors=(230, 30, 30), thickness=0.004)
        self._add_controls()
        # The camera: beside the robot, looking at its centre of mass.
        com = np.asarray(self.robot.getCenterOfMassPosition(), dtype=float)
        distance = max(1.0, 2.5 * abs(com[2]))  # a humanoid is seen whole, an arm close
        self.server.initial_camera.look_at = tuple(com)
        self.server.initial_camera.position = tuple(com + distance * np.array([1.4, 1.1, 0.5]))
        self._errors = [target.task for target in self.targets.values()]  # the plotted tasks: those with a target
        self._history = {"t": [], "errors": [], "torque": []}
        x = np.zeros(1)
        no_time = {"x": viser.uplot.Scale(time=False)}
        self._error_plot = self.server.gui.add_uplot(
            (x,) + tuple(np.zeros(1) for _ in self._errors),
            (viser.uplot.Series(label="t"),) + tuple(viser.uplot.Series(label=t.getName(), stroke=c, width=2)
                                                     for t, c in zip(self._errors, self._colours())),
            title="task errors (m, rad)", scales=no_time, aspect=1.6)
        self._torque_plot = self.server.gui.add_uplot(
            (x, np.zeros(1)), (viser.uplot.Series(label="t"),
                               viser.uplot.Series(label="max |tau| / limit", stroke="red", width=2)),
            title="torque against its limit", scales=no_time, aspect=1.6)
        self.draw(0.0)

    @staticmethod
    def _colours():
        palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf"]
        while True:
            yield from palette

    def _add_controls(self):
        gui = self.server.gui
        with gui.add_folder("Run"):
            self.pause_button = gui.add_button("Pause")
            self.resume_button = gui.add_button("Resume")
            self.step_button = gui.add_button("Step")
            self.pause_button.on_click(lambda _: self.pause())
            self.resume_button.on_click(lambda _: self.resume())
            self.step_button.on_click(lambda _: self.step())
            self.restart_button = gui.add_button("Restart", visible=self.restartable)
            self.restart_button.on_click(lambda _: self.restart())
            self.time_field = gui.add_text("time (s)", "0.000", disabled=True)
        with gui.add_folder("Push", visible=self.simulation is not None):
            bodies = self.meshes.links()
            self.push_body = gui.add_dropdown("body", bodies, initial_value=bodies[-1] if bodies else None)
            self.push_direction = gui.add_vector3("direction", (0.0, 1.0, 0.0), step=0.1)
            self.push_impulse = gui.add_number("impulse (N.s)", 5.0, min=0.0, step=0.1)
            self.push_button = gui.add_button("Push")
            self.push_button.on_click(lambda _: self.push(self.push_body.value, self.push_direction.value,
                                                          self.push_impulse.value))

    # -- what the buttons do (also callable from Python) ---------------------
    def pause(self):
        self.paused = True

    def resume(self):
        self.paused = False
        self._wall_start = None  # real-time pacing starts again from here

    def step(self):
        """While paused: one more cycle."""
        self._steps += 1

    def restart(self):
        self.restart_requested = True
        self.paused = False

    def push(self, body, direction, impulse):
        """A force on `body` along `direction` giving `impulse` (N.s) over PUSH_DURATION."""
        direction = np.asarray(direction, dtype=float)
        norm = np.linalg.norm(direction)
        if norm == 0 or impulse <= 0:
            return
        with self.lock:
            self._pushes.append((body, direction / norm * impulse / PUSH_DURATION, PUSH_DURATION))

    def take_pushes(self):
        """The pushes asked for since the last call: [(body, force, duration)]."""
        with self.lock:
            pushes, self._pushes = self._pushes, []
        return pushes

    # -- each cycle ---------------------------------------------------------
    def update(self, t=None):
        """After the controller's update at time t (s; None: the time since
        the first update, by the wall clock, and no pacing): waits while
        paused (a step lets one cycle through), keeps to `speed` times real
        time, and redraws at FRAME_RATE. Returns False once a restart is
        asked for."""
        if t is None:
            if self._clock_start is None:
                self._clock_start = _time.perf_counter()
            return self._update(_time.perf_counter() - self._clock_start, pace=False)
        return self._update(t, pace=True)

    def _update(self, t, pace):
        if self.paused:
            self.draw(t)
            while self.paused and self._steps == 0 and not self.restart_requested:
                _time.sleep(0.01)
            if self._steps:
                self._steps -= 1
        if self.restart_requested:
            return False
        now = _time.perf_counter()
        if pace and self.speed > 0:
            if self._wall_start is None:
                self._wall_start = (now, t)
            wall0, t0 = self._wall_start
            ahead = (t - t0) / self.speed - (now - wall0)
            if ahead > 0:
                _time.sleep(ahead)
        if now - self._last_draw >= 1.0 / FRAME_RATE:
            self._last_draw = now
            self.draw(t)
        return True

    def draw(self, t):
        with self.lock, self.server.atomic():
            self.meshes.display()
            for target in self.targets.values():
                target.show()
            self._com.position = tuple(self.robot.getCenterOfMassPosition())
            self._draw_contacts()
            self._draw_closest_pairs()
            self._record(t)
            self.time_field.value = f"{t:.3f}"

    def _draw_contacts(self):
        """Each active contact's force as an arrow from below the ground to its
        point (a reaction, drawn where no leg hides it), and the support
        polygon: the hull of the soles' corners and the point contacts."""
        active = [c for c in self.contacts if c.getState() in (_orca.common.TaskState.Activated,
                                                               _orca.common.TaskState.Activating)]
        arrows, support = [], []
        for contact in active:
            point = np.asarray(contact.getContactPosition(), dtype=float)
            force = np.asarray(contact.getWrench(), dtype=float)[:3]
            arrows.append([point - FORCE_SCALE * force, point])
            support += self._support_points(contact, point)
        self._forces.points = np.array(arrows) if arrows else np.zeros((1, 2, 3))
        hull = _convex_hull(np.array(support)[:, :2]) if support else np.zeros((0, 2))
        if len(hull) >= 2:
            height = min(p[2] for p in support)
            ground = np.column_stack([hull, np.full(len(hull), height)])
            self._support.points = np.stack([ground, np.roll(ground, -1, axis=0)], axis=1)
        else:
            self._support.points = np.zeros((1, 2, 3))

    def _add_obstacle(self, obstacle):
        """An obstacle of an ObstacleAvoidanceConstraint, translucent orange."""
        shape = _orca.constraint.ObstacleShape
        pose = np.asarray(obstacle.pose, dtype=float)
        size = np.asarray(obstacle.size, dtype=float)
        name = f"/obstacles/{obstacle.name}"
        placed = dict(wxyz=_quaternion_wxyz(pose[:3, :3]), position=tuple(pose[:3, 3]))
        colour, opacity = (230, 115, 25), 0.6
        if obstacle.shape == shape.Sphere:
            self.server.scene.add_icosphere(name, radius=float(size[0]), color=colour, opacity=opacity, **placed)
        elif obstacle.shape == shape.Box:
            self.server.scene.add_box(name, dimensions=tuple(size), color=colour, opacity=opacity, **placed)
        elif obstacle.shape in (shape.Capsule, shape.Cylinder):
            import trimesh

            make = trimesh.creation.capsule if obstacle.shape == shape.Capsule else trimesh.creation.cylinder
            mesh = make(radius=float(size[0]), height=float(size[1]))
            self.server.scene.add_mesh_simple(name, mesh.vertices, mesh.faces, color=colour, opacity=opacity, **placed)
        else:
            import trimesh

            mesh = trimesh.load(_orca.robot.resolvePackageUri(obstacle.mesh), force="mesh")
            self.server.scene.add_mesh_simple(name, mesh.vertices * size, mesh.faces, color=colour,
                                              opacity=opacity, **placed)

    def _draw_closest_pairs(self):
        """The closest points of the pairs the collision constraints bound, joined by a red segment."""
        segments = [[p.first_point, p.second_point] for c in self.collision_constraints if c.isActive()
                    for p in c.getBoundedPairs()]
        self._closest.points = np.array(segments, dtype=float) if segments else np.zeros((1, 2, 3))

    def _support_points(self, contact, point):
        if not isinstance(contact, _orca.constraint.Contact):
            return [point]
        x_min, x_max, y_min, y_max = contact.getContactRectangle()
        if not np.all(np.isfinite([x_min, x_max, y_min, y_max])):
            return [point]
        pose = np.asarray(self.robot.getTransform(contact.getContactFrame()), dtype=float)
        return [pose[:3, :3] @ [x, y, 0.0] + pose[:3, 3] for x in (x_min, x_max) for y in (y_min, y_max)]

    def _record(self, t):
        history = self._history
        errors = []
        for task in self._errors:
            if isinstance(task, _orca.task.CoMTask):
                errors.append(float(np.linalg.norm(task.getPositionError())))
            else:  # the axes the task controls (metres and radians)
                error = np.asarray(task.servoController().getPoseError()) * np.asarray(task.getSelection())
                errors.append(float(np.linalg.norm(error)))
        limit = np.asarray(self.robot.getJointTorqueMax(), dtype=float)
        tau = np.abs(np.asarray(self.controller.getJointTorqueCommand()))
        ratio = float(np.max(np.where(limit > 0, tau / np.where(limit > 0, limit, 1), 0))) if tau.size else 0.0
        history["t"].append(t)
        history["errors"].append(errors)
        history["torque"].append(ratio)
        while history["t"] and history["t"][0] < t - PLOT_SECONDS:
            for key in history:
                history[key].pop(0)
        times = np.array(history["t"])
        errors = np.array(history["errors"]).reshape(len(times), len(self._errors))
        self._error_plot.data = (times,) + tuple(errors[:, i] for i in range(len(self._errors)))
        self._torque_plot.data = (times, np.array(history["torque"]))

    def close(self):
        self.server.stop()

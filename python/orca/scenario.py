"""Scenarios: a controller (robot + tasks + constraints, the C++ YAML format)
plus what the simulation does with it, run in closed loop in MuJoCo.

    robot: ...                  # as for orca.common.ControllerConfiguration
    controller: ...
    scenario:
      duration: 8.0             # s
      controller_period: 0.001  # s (1 kHz)
      simulation_timestep: 0.001
      drive_rate: 4000          # Hz, drives beside Torque mode (default: every simulation step)
      initial_posture: [...]    # default: robot.home_posture
      initial_base_pose:        # floating base: the base frame's pose in the world
        {position: [0, 0, 1.02], orientation: [1, 0, 0, 0]}
      trajectories:             # references through min-jerk segments
        - task: reach           # a CartesianTask: poses in its servo's base frame
          waypoints:
            - {position: [0.5, 0.2, 0.4], orientation: [0, 1, 0, 0], duration: 1.5, hold: 0.5}
        - task: posture         # a JointAccelerationTask: joint positions
          waypoints:
            - {joint_positions: [...], duration: 2.0}
        - task: com             # a CoMTask: positions in the world
          start: 1.0            # s; before it the task keeps its reference
          waypoints:            # offset: relative to where the task was at the start
            - {offset: [0.0, 0.08, 0.0], duration: 2.0, hold: 1.0}
      walk:                     # a biped's walk (orca.locomotion.WalkingController)
        {steps: 10, length: 0.15, turn: 0.0, start: 0.5, single_support: 0.8, double_support: 0.2,
         lift: 0.05, com: com, feet: [left_sole, right_sole], contacts: [left_foot, right_foot], torso: torso}
      events:                   # what an event activates starts inactive
        - {time: 2.0, activate: [name, ...]}
        - {time: 4.0, deactivate: [name, ...]}
        - {time: 3.0, push: {body: panda_link7, force: [0, 20, 0], duration: 0.1}}
        - {time: 4.0, exchange_priorities: [hand, posture], duration: 1.0}   # Generalized
        - {time: 6.0, priority: {higher: hand, lower: posture, value: 0.5}, duration: 1.0}
        - {time: 4.3, walk: {steps: 6, length: 0.15, turn: 0.3}}   # a new walk from the next step

The collision constraints' obstacles (ObstacleAvoidanceConstraint) are put
in MuJoCo's world, and the pairs of links a SelfCollisionConstraint checks
collide there, so that a crossing shows as a contact (Result.collisions);
Scenario.remove_constraints takes constraints out of the controller and
leaves the simulated world as it is.

Every key is checked: a mistake anywhere is reported with its YAML path.
"""

from __future__ import annotations

import dataclasses
import sys
import time as _time

import numpy as np

from . import _orca
from .math import quaternion_matrix
from .mujoco_bridge import MujocoSimulation

common = _orca.common
trajectory = _orca.trajectory


@dataclasses.dataclass
class Waypoint:
    target: np.ndarray  # 4x4 pose in the base frame, joint positions or a CoM position
    duration: float
    hold: float
    relative: bool = False  # target (a translation) is an offset from the trajectory's start


@dataclasses.dataclass
class TaskTrajectory:
    task: str
    kind: str  # "cartesian", "joint" or "com"
    waypoints: list
    start: float = 0.0

    @property
    def cartesian(self):
        return self.kind == "cartesian"


@dataclasses.dataclass
class Event:
    time: float
    activate: list
    deactivate: list
    push_body: str | None = None
    push_force: np.ndarray | None = None
    push_duration: float = 0.0
    exchange: list = dataclasses.field(default_factory=list)  # two task names
    priority: tuple | None = None  # (higher, lower, value)
    transition: float = 0.0
    walk: dict | None = None  # a new walk from the next step: steps, length, width, turn



def _whole(ratio):
    """Whether a ratio of periods is a whole number, at least 1 (to round-off)."""
    return ratio >= 1.0 - 1e-9 and abs(ratio - round(ratio)) < 1e-9

class Scenario:
    """A controller and the simulation it runs in (see the module's doc for the format)."""

    def __init__(self, document, configuration):
        self.document = document
        self.configuration = configuration
        self.robot = configuration.robot
        self.controller = configuration.controller

    @classmethod
    def from_file(cls, path):
        """Loads and checks a scenario; raises RuntimeError listing every problem."""
        scenario, problems = cls._load(common.ConfigurationDocument.fromFile(str(path)))
        if problems:
            scenario.document.throwIfProblems()
        return scenario

    @classmethod
    def check_file(cls, path):
        """Every problem of a scenario or controller file ([] when valid)."""
        return cls.inspect_file(path)[0]

    @classmethod
    def inspect_file(cls, path):
        """(problems, warnings, robot) of a scenario or controller file: what makes
        it invalid, what its robot description's load read differently from its
        letter (RobotModel.getLoadWarnings), and the robot (None if none loaded)."""
        scenario, problems = cls._load(common.ConfigurationDocument.fromFile(str(path)))
        return problems, scenario.load_warnings(), scenario.robot

    def load_warnings(self):
        return list(self.robot.getLoadWarnings()) if self.robot is not None and self.robot.isInitialized() else []

    @classmethod
    def _load(cls, document):
        root = document.root()
        configuration = common.ControllerConfiguration.fromNode(root)
        scenario = cls(document, configuration)
        node = root.child("scenario") if root.has("scenario") else None
        scenario._read(node)
        scenario._read_collision_world()
        if node is not None and configuration.controller is None:
            node.skipUnknownKeyCheck()  # nothing to check it against without a controller
        document.checkUnknownKeys()
        return scenario, list(document.problems())

    def _read(self, node):
        robot = self.robot
        ndof = robot.getNrOfDegreesOfFreedom() if robot is not None else -1
        self.duration = node.getDouble("duration", 5.0) if node else 5.0
        self.controller_period = node.getDouble("controller_period", 0.001) if node else 0.001
        self.simulation_timestep = node.getDouble("simulation_timestep", 0.001) if node else 0.001
        self.drive_rate = node.getDouble("drive_rate", 0.0) if node and node.has("drive_rate") else None
        self.floor = True  # the simulation's floor (a script may take it away)
        if node is not None:
            self._check_times(node)
        home = self.configuration.home_posture
        self.initial_posture = node.getVector("initial_posture", ndof, False, home) if node else home
        self.initial_base_pose = np.eye(4)
        if node is not None and node.has("initial_base_pose"):
            pose = node.child("initial_base_pose")
            self.initial_base_pose[:3, 3] = pose.getVector("position", 3, False, np.zeros(3))
            orientation = pose.getVector("orientation", 4, False, np.array([1.0, 0, 0, 0]))
            if not np.linalg.norm(orientation) > 0.0:
                pose.reportError("orientation", "expected a non-zero quaternion [w, x, y, z]")
            else:
                self.initial_base_pose[:3, :3] = quaternion_matrix(orientation)
        self.trajectories = []
        self.events = []
        self.walk = None
        if node is None or self.controller is None:
            return
        for traj_node in node.sequence("trajectories"):
            self._read_trajectory(traj_node, ndof)
        self.walk = self._read_walk(node.child("walk")) if node.has("walk") else None
        for event_node in node.sequence("events"):
            self._read_event(event_node)

    def _collision_constraints(self):
        return [c for c in self.controller.getConstraints()
                if isinstance(c, _orca.constraint.CollisionAvoidanceConstraint)] if self.controller else []

    def _read_collision_world(self):
        """The simulated world of the collision constraints, kept when they are removed."""
        self.obstacles, self.link_pairs = [], []
        for c in self._collision_constraints():
            if isinstance(c, _orca.constraint.ObstacleAvoidanceConstraint):
                self.obstacles += list(c.getObstacles())
            elif isinstance(c, _orca.constraint.SelfCollisionConstraint):
                self.link_pairs += [pair for pair in c.getLinkPairs() if pair not in self.link_pairs]

    def remove_constraints(self, names):
        """Takes these constraints out of the controller (the simulated world keeps
        their obstacles and checked pairs); RuntimeError for an unknown name."""
        for name in names:
            self.controller.getConstraint(name)  # raises, naming it, if unknown
            self.controller.removeConstraint(name)

    def _check_times(self, node):
        if not self.duration > 0.0:
            node.reportError("duration", f"expected a duration > 0 s, found {self.duration}")
            self.duration = 1.0
        if not self.controller_period > 0.0:
            node.reportError("controller_period", f"expected a period > 0 s, found {self.controller_period}")
            self.controller_period = 0.001
        # MuJoCo advances by whole steps per control period.
        ratio = self.controller_period / self.simulation_timestep if self.simulation_timestep > 0 else 0.0
        if not _whole(ratio):
            node.reportError("simulation_timestep", f"expected a timestep > 0 dividing controller_period "
                             f"({self.controller_period} s), found {self.simulation_timestep}")
            self.simulation_timestep = self.controller_period
        if self.drive_rate is not None:
            # The drives' law is evaluated on whole simulation steps, a whole
            # number of times per control period.
            per_period = self.controller_period * self.drive_rate
            steps = 1.0 / (self.drive_rate * self.simulation_timestep) if self.drive_rate > 0 else 0.0
            if not (_whole(per_period) and _whole(steps)):
                node.reportError("drive_rate", f"expected a rate (Hz) that is a whole multiple of the control rate "
                                 f"and whose period is whole simulation steps ({self.simulation_timestep} s), found "
                                 f"{self.drive_rate}")
                self.drive_rate = None

    def _read_trajectory(self, node, ndof):
        name = node.getString("task")
        try:
            task = self.controller.getTask(name)
        except RuntimeError as error:
            node.reportError("task", str(error))
            node.skipUnknownKeyCheck()
            return
        if isinstance(task, _orca.task.CartesianTask):
            kind = "cartesian"
        elif isinstance(task, _orca.task.JointAccelerationTask):
            kind = "joint"
        elif isinstance(task, _orca.task.CoMTask):
            kind = "com"
        else:
            node.reportError("task", f"'{name}' is a {type(task).__name__}; trajectories drive a CartesianTask, "
                             "a JointAccelerationTask or a CoMTask")
            node.skipUnknownKeyCheck()
            return
        start = node.getDouble("start", 0.0)
        if not start >= 0.0:
            node.reportError("start", f"expected a time >= 0 s, found {start}")
            start = 0.0
        waypoints = []
        for wp in node.sequence("waypoints"):
            duration = wp.getDouble("duration")
            if not duration > 0.0:
                wp.reportError("duration", f"expected a duration > 0 s, found {duration}")
                wp.skipUnknownKeyCheck()
                continue
            hold = wp.getDouble("hold", 0.0)
            if kind == "joint":
                waypoints.append(Waypoint(np.asarray(wp.getVector("joint_positions", ndof)), duration, hold))
                continue
            relative = wp.has("offset")
            if relative and wp.has("position"):
                wp.reportError("offset", "give a position or an offset, not both")
            translation = wp.getVector("offset" if relative else "position", 3, False, np.zeros(3))
            if kind == "com":
                waypoints.append(Waypoint(np.asarray(translation), duration, hold, relative))
                continue
            target = np.eye(4)
            target[:3, 3] = translation
            if wp.has("orientation"):
                q = wp.getVector("orientation", 4, False, np.array([1.0, 0, 0, 0]))
                target[:3, :3] = quaternion_matrix(q)
            else:
                target[:3, :3] = np.full((3, 3), np.nan)  # keep the orientation it has
            waypoints.append(Waypoint(target, duration, hold, relative))
        self.trajectories.append(TaskTrajectory(name, kind, waypoints, start))

    def _read_walk(self, node):
        """The walk's plan and parts; the objects it drives start inactive but the contacts."""
        walk = _Walk()
        walk.steps = node.getInt("steps", 4)
        walk.length = node.getDouble("length", 0.1)
        walk.width = node.getDouble("width", 0.0)  # 0: the feet's distance at the start
        walk.turn = node.getDouble("turn", 0.0)
        first = node.getChoice("first", ["right", "left"], 0)
        walk.first = _orca.locomotion.Side.Left if first == 1 else _orca.locomotion.Side.Right
        walk.start = node.getDouble("start", 0.5)
        timing = _orca.locomotion.WalkTiming()
        timing.single_support = node.getDouble("single_support", timing.single_support)
        timing.double_support = node.getDouble("double_support", timing.double_support)
        timing.start = node.getDouble("weight_shift", timing.start)
        timing.end = node.getDouble("end_hold", timing.end)
        walk.timing = timing
        walk.lift = node.getDouble("lift", 0.05)
        walk.dcm_gain = node.getDouble("dcm_gain", 3.0)
        names = {"com": node.getString("com", "com"), "torso": node.getString("torso", "")}
        feet = node.getStringList("feet") or ["left_sole", "right_sole"]
        contacts = node.getStringList("contacts") or ["left_foot", "right_foot"]
        for key, given in (("feet", feet), ("contacts", contacts)):
            if len(given) != 2:
                node.reportError(key, f"expected two names [left, right], found {len(given)}")
                return None
        for key, name in [("com", names["com"])] + [("feet", n) for n in feet] + [("contacts", n) for n in contacts] + \
                ([("torso", names["torso"])] if names["torso"] else []):
            if not self._has_object(name):
                node.reportError(key, f"no task or constraint named '{name}' in the controller")
                return None
        walk.parts = (self.controller.getTask(names["com"]), self.controller.getTask(feet[0]),
                      self.controller.getTask(feet[1]), self.controller.getConstraint(contacts[0]),
                      self.controller.getConstraint(contacts[1]),
                      self.controller.getTask(names["torso"]) if names["torso"] else None)
        walk.feet = feet
        return walk

    def _read_event(self, node):
        event = Event(node.getDouble("time"), node.getStringList("activate"), node.getStringList("deactivate"))
        for name in event.activate + event.deactivate:
            if not self._has_object(name):
                node.reportError("activate" if name in event.activate else "deactivate",
                                 f"no task or constraint named '{name}'")
        if node.has("push"):
            push = node.child("push")
            event.push_body = push.getString("body")
            event.push_force = push.getVector("force", 3)
            event.push_duration = push.getDouble("duration", 0.1)
        if node.has("walk"):
            if self.walk is None or not event.time > self.walk.start:
                node.reportError("walk", "a new walk replaces the scenario's walk under way: expected a walk key "
                                 "and a time after its start")
            else:
                walk = node.child("walk")
                event.walk = {"steps": walk.getInt("steps", self.walk.steps),
                              "length": walk.getDouble("length", self.walk.length),
                              "width": walk.getDouble("width", self.walk.width),
                              "turn": walk.getDouble("turn", 0.0)}
        event.exchange = node.getStringList("exchange_priorities")
        if node.has("priority"):
            priority = node.child("priority")
            event.priority = (priority.getString("higher"), priority.getString("lower"), priority.getDouble("value"))
        if event.exchange or event.priority:
            event.transition = node.getDouble("duration", 0.0)
            names = list(event.exchange) if event.exchange else list(event.priority[:2])
            key = "exchange_priorities" if event.exchange else "priority"
            if len(names) != 2:
                node.reportError(key, "expected two task names")
            else:
                try:  # unknown tasks, or a strategy without pairwise priorities
                    self.controller.getTaskPriority(*names)
                except RuntimeError as e:
                    node.reportError(key, str(e))
        self.events.append(event)

    def _has_object(self, name):
        for getter in (self.controller.getTask, self.controller.getConstraint):
            try:
                getter(name)
                return True
            except RuntimeError:
                pass
        return False

    # ------------------------------------------------------------------ run

    def run(self, progress=False, record_frames=None, log=None, viewer=None):
        """Runs the scenario; returns a Result. record_frames(sim) is called at its .fps (30 Hz by default);
        with `log` (a path), every cycle is recorded there (orca.runtime.CycleRecorder, CSV); with `viewer`
        (an orca.viewer.Viewer of this controller), the run is shown live, paced, paused and pushed by it,
        its dragged targets replace their trajectories, and it ends early if the viewer asks for a restart
        (Result.restarted)."""
        robot, controller = self.robot, self.controller
        ndof = robot.getNrOfDegreesOfFreedom()
        sim = MujocoSimulation(robot.getUrdfUrl(), robot.getJointNames(), robot.isFloatingBase(),
                               self.simulation_timestep, floor=self.floor, obstacles=self.obstacles,
                               link_pairs=self.link_pairs)
        collision_constraints = self._collision_constraints()
        collision_world = bool(self.obstacles or self.link_pairs)
        sim.set_state(self.initial_posture, world_H_base=self.initial_base_pose)
        sim.send_state_to(robot)
        if viewer is not None:
            viewer.simulation = sim
        # Everything starts active but what an event activates before anything
        # deactivates it.
        first_event = {}
        for event in sorted(self.events, key=lambda e: e.time):
            for name in event.activate:
                first_event.setdefault(name, ("activate", event.time))
            for name in event.deactivate:
                first_event.setdefault(name, ("deactivate", event.time))
        walking_feet = set(self.walk.feet) if self.walk else set()
        for obj in list(controller.getTasks()) + list(controller.getConstraints()):
            action, when = first_event.get(obj.getName(), ("deactivate", 0.0))
            if obj.getName() in walking_feet:
                continue  # a foot's task is the walk's, active while the foot swings
            if not (action == "activate" and when > 0.0):
                # The scenario starts in that state: no ramp (a robot standing
                # at t = 0 stands on its contacts at once).
                ramp = obj.getRampDuration()
                obj.setRampDuration(0.0)
                obj.activate()
                obj.setRampDuration(ramp)
        walker = None
        if self.walk is not None:
            walker = _orca.locomotion.WalkingController(*self.walk.parts)
            walker.setDcmGain(self.walk.dcm_gain)
        recorder = _orca.runtime.CycleRecorder(controller, str(log)) if log is not None else None
        references = [_Reference(self, t) for t in self.trajectories]
        cartesian_tasks = [t for t in controller.getTasks() if isinstance(t, _orca.task.CartesianTask)]
        com_tasks = [t for t in controller.getTasks() if isinstance(t, _orca.task.CoMTask)]
        contacts = [c for c in controller.getConstraints() if isinstance(c, _orca.constraint.FrictionContact)]
        steps = int(round(self.duration / self.controller_period))
        result = Result.allocate(steps, ndof, [t.getName() for t in cartesian_tasks],
                                 [c.getName() for c in contacts])
        if collision_world:
            result.collision_distance = np.full(steps, np.inf)
            result.constraint_distance = np.full(steps, np.inf)
            if collision_constraints:
                result.collision_margin = min(c.getMinimumDistance() for c in collision_constraints)
        touching = set()
        contact_states = {c.getName(): c.getState() for c in contacts}
        phase_index = -1
        if robot.isFloatingBase():
            result.base_height = np.zeros(steps)
            result.base_start = np.asarray(sim.base_state()[0])
        tau_max = robot.getJointTorqueMax()
        events = sorted(self.events, key=lambda e: e.time)
        push_until = -1.0
        next_frame = 0.0
        for k in range(steps):
            t = k * self.controller_period
            while events and events[0].time <= t + 1e-12:
                event = events.pop(0)
                for name in event.activate + event.deactivate:
                    obj = self._object(name)
                    obj.activate() if name in event.activate else obj.deactivate()
                    if isinstance(obj, _orca.constraint.FrictionContact):
                        result.contact_switches.append({"time": t, "contact": name,
                                                        "ramp": obj.getRampDuration(),
                                                        "activate": name in event.activate})
                if event.exchange:
                    controller.exchangeTaskPriorities(*event.exchange, event.transition)
                if event.priority:
                    controller.setTaskPriority(*event.priority, event.transition)
                if event.walk:
                    kept = walker.stepsKept(t)
                    new_walk = dict(event.walk, width=event.walk["width"] or self.walk.width_used)
                    walker.replace(walker.nextWalk(t, new_walk["steps"], new_walk["length"], new_walk["width"],
                                                   new_walk["turn"]), t)
                    result.walk = walker.plan()
                    result.walk_replacements.append({"time": t, "steps_kept": kept, **new_walk})
                if event.push_body:
                    sim.apply_external_force(event.push_body, event.push_force)
                    push_until = t + event.push_duration
                    result.pushes.append(_push(t, event.push_body, event.push_force, event.push_duration, robot))
            if push_until >= 0 and t >= push_until:
                sim.clear_external_forces()
                push_until = -1.0
            for reference in references:
                if viewer is None or reference.task.getName() not in viewer.held_tasks:
                    reference.update(t)

            begin = _time.perf_counter()
            sim.send_state_to(robot)
            if walker is not None:
                if not walker.hasPlan() and t >= self.walk.start - 1e-12:
                    result.walk = self.walk.plan_from(robot)
                    walker.walk(result.walk, self.walk.timing, self.walk.lift, t)
                walker.update(t)
            ok = controller.update(t, self.controller_period)
            torque = controller.getJointTorqueCommand()
            result.controller_time[k] = _time.perf_counter() - begin
            if recorder is not None:
                recorder.record(t)
            if viewer is not None:
                for body, force, duration in viewer.take_pushes():
                    sim.apply_external_force(body, force)
                    push_until = t + duration
                    result.pushes.append(_push(t, body, force, duration, robot))
                if not viewer.update(t):
                    result.restarted = True
                    break

            result.time[k] = t
            result.failures[k] = not ok
            result.torque[k] = torque
            result.joint_position[k] = robot.getJointPos()
            for i, task in enumerate(cartesian_tasks):
                error = task.servoController().getPoseError() * task.getSelection()  # the axes it controls
                result.position_error[k, i] = np.linalg.norm(error[:3])
                result.orientation_error[k, i] = np.linalg.norm(error[3:])
            if com_tasks:
                result.com_error[k] = np.linalg.norm(com_tasks[0].getPositionError())
            for i, contact in enumerate(contacts):
                result.contact_position[k, i] = contact.getContactPosition()
                # How far the contact point slid: the velocity of the robot's point
                # there, integrated (a rolling ball's contact point moves, its slip not).
                twist = robot.getFrameVelocity(contact.getContactFrame())
                centre = robot.getTransform(contact.getContactFrame())[:3, 3]
                velocity = twist[:3] + np.cross(twist[3:], result.contact_position[k, i] - centre)
                previous = result.contact_slip[k - 1, i] if k > 0 else np.zeros(3)
                result.contact_slip[k, i] = previous + velocity * self.controller_period
                result.contact_established[k, i] = contact.getState() == common.TaskState.Activated
            result.com_position[k] = robot.getCenterOfMassPosition()
            result.com_height[k] = result.com_position[k, 2]
            for reference in references:
                reference.check_waypoint(t, result)
            if record_frames is not None and t >= next_frame:
                record_frames(sim)
                next_frame += 1.0 / getattr(record_frames, "fps", 30.0)
            if walker is not None:
                # The walk's contact switches, as the events' are recorded.
                for contact in contacts:
                    state = contact.getState()
                    if state != contact_states[contact.getName()] and state in (common.TaskState.Activating,
                                                                                common.TaskState.Deactivating):
                        result.contact_switches.append({"time": t, "contact": contact.getName(),
                                                        "ramp": contact.getRampDuration(),
                                                        "activate": state == common.TaskState.Activating})
                    contact_states[contact.getName()] = state
                if walker.hasPlan():
                    phase_index = self._record_landing(walker, t, phase_index, result)
            if result.base_height is not None:
                result.base_height[k] = sim.base_state()[0][2, 3]
            if collision_world:
                # The closest pairs the constraints bound, for the video.
                sim.overlay_segments = [(p.first_point, p.second_point) for c in collision_constraints
                                        if c.isActive() for p in c.getBoundedPairs()]
                result.constraint_distance[k] = min((c.getSmallestDistance() for c in collision_constraints
                                                     if c.isActive()), default=np.inf)
            sim.step_drives(controller, self.controller_period, 1.0 / self.drive_rate if self.drive_rate else None)
            if collision_world:
                result.collision_distance[k] = sim.smallest_distance()
                found = sim.collision_contacts()
                result.collision_contact_cycles += bool(found)
                for pair in found:
                    if frozenset(pair) not in touching:
                        touching.add(frozenset(pair))
                        result.collision_contacts.append({"time": t, "geoms": list(pair)})
            if progress and (k % max(1, steps // 50) == 0 or k == steps - 1):
                _progress_bar(k + 1, steps)
        if progress:
            sys.stderr.write("\n")
        if recorder is not None:
            recorder.close()
            result.log_dropped_cycles = recorder.getDroppedCycles()
        if robot.isFloatingBase():
            result.base_end = np.asarray(sim.base_state()[0])
        result.torque_limit = np.asarray(tau_max)
        result.position_min = np.asarray(robot.getJointPosMin())
        result.position_max = np.asarray(robot.getJointPosMax())
        return result

    def _record_landing(self, walker, t, recorded, result):
        """At the end of each double support, where its footstep's foot stands
        against the plan; returns the last phase recorded."""
        schedule = walker.pattern().schedule()
        phases = schedule.phases()
        local = t - walker.startTime()
        current = next(i for i in range(len(phases) - 1, -1, -1) if phases[i].begin <= local) if local >= 0 else 0
        for i in range(recorded + 1, current):
            if phases[i].kind != _orca.locomotion.WalkSchedule.Kind.Double:
                continue
            step = walker.plan().steps()[phases[i].step]
            contact = self.walk.parts[3 if step.side == _orca.locomotion.Side.Left else 4]
            pose = np.asarray(self.robot.getTransform(contact.getContactFrame()))
            planned = np.asarray(step.pose)
            result.landings.append({
                "step": phases[i].step, "time": t,
                "side": "left" if step.side == _orca.locomotion.Side.Left else "right",
                "position_error": float(np.linalg.norm(pose[:3, 3] - planned[:3, 3])),
                "yaw_error": float(abs(np.remainder(_yaw(pose) - _yaw(planned) + np.pi, 2 * np.pi) - np.pi)),
            })
        return max(recorded, current - 1)

    def _object(self, name):
        try:
            return self.controller.getTask(name)
        except RuntimeError:
            return self.controller.getConstraint(name)


def _push(t, body, force, duration, robot):
    """What Result.pushes says of a push."""
    impulse = float(np.linalg.norm(force)) * duration
    return {"time": t, "body": body, "force": [float(f) for f in force], "duration": duration, "impulse": impulse,
            # what it would change the whole robot's velocity by
            "velocity_change": impulse / robot.getTotalMass()}


class _Reference:
    """Feeds a task's servo the min-jerk segments through its waypoints."""

    def __init__(self, scenario, traj):
        self.traj = traj
        self.task = scenario.controller.getTask(traj.task)
        self.robot = scenario.robot
        self.segment = -1
        self.segment_start = 0.0
        self.generator = None
        self.origin = None  # where the task was when the trajectory started
        self.checked = set()
        self.resolved = {}  # waypoint index -> its target, orientation and offset filled in
        self.ends = []
        end = traj.start
        for wp in traj.waypoints:
            end += wp.duration + wp.hold
            self.ends.append(end)

    def _current_target(self):
        if self.traj.kind == "cartesian":
            servo = self.task.servoController()
            return np.linalg.inv(self._base()) @ self.robot.getTransform(servo.getControlFrame())
        if self.traj.kind == "com":
            return np.asarray(self.robot.getCenterOfMassPosition())
        return np.asarray(self.robot.getJointPos())

    def _base(self):
        servo = self.task.servoController()
        return np.eye(4) if not servo.getBaseFrame() else self.robot.getTransform(servo.getBaseFrame())

    def _resolve(self, wp):
        end = wp.target.copy()
        if self.traj.kind == "cartesian":
            if wp.relative:
                end[:3, 3] = self.origin[:3, 3] + end[:3, 3]
            if np.isnan(end[:3, :3]).any():
                end[:3, :3] = self.origin[:3, :3]
        elif self.traj.kind == "com" and wp.relative:
            end = self.origin + end
        return end

    def _start_segment(self, index, t):
        if self.origin is None:
            self.origin = self._current_target()
        wp = self.traj.waypoints[index]
        start = self.previous if self.segment >= 0 else self.origin
        end = self._resolve(wp)
        if self.traj.kind == "cartesian":
            self.generator = trajectory.MinJerkPoseTrajectory(start, end, wp.duration)
        else:
            self.generator = trajectory.MinJerkTrajectory(start, end, wp.duration)
        self.segment, self.segment_start, self.previous = index, t, end
        self.resolved[index] = end

    def update(self, t):
        waypoints = self.traj.waypoints
        if t + 1e-12 < self.traj.start or not waypoints:
            return
        index = min(int(np.searchsorted(self.ends, t, side="right")), len(waypoints) - 1)
        if index > self.segment:
            self._start_segment(index, t)
        position, velocity, acceleration = self.generator.evaluate(t - self.segment_start)
        if self.traj.kind == "cartesian":
            self.task.servoController().setDesired(position, velocity, acceleration)
        else:
            self.task.setDesired(position, velocity, acceleration)

    def check_waypoint(self, t, result):
        """At the end of each waypoint's hold, records how far the task is from it."""
        for index, end in enumerate(self.ends):
            if index in self.checked or t + 1e-9 < end - 1e-3:
                continue
            if index not in self.resolved:
                continue  # (its segment has not started: a waypoint shorter than a control period)
            self.checked.add(index)
            target = self.resolved[index]
            record = {"task": self.traj.task, "index": index, "time": t}
            if self.traj.kind == "cartesian":
                servo = self.task.servoController()
                error = _orca.math.poseError(self._base() @ target, self.robot.getTransform(servo.getControlFrame()))
                record.update(position_error=float(np.linalg.norm(error[:3])),
                              orientation_error=float(np.linalg.norm(error[3:])))
            elif self.traj.kind == "com":
                record["position_error"] = float(np.linalg.norm(target - self.robot.getCenterOfMassPosition()))
            else:
                record["joint_error"] = float(np.max(np.abs(np.asarray(target) - np.asarray(self.robot.getJointPos()))))
            result.waypoints.append(record)


@dataclasses.dataclass
class _Walk:
    """A scenario's walk: the plan's numbers, its timing and the objects it drives."""

    steps: int = 4
    length: float = 0.1
    width: float = 0.0
    turn: float = 0.0
    first: object = None
    start: float = 0.5
    timing: object = None
    lift: float = 0.05
    dcm_gain: float = 3.0
    parts: tuple = ()
    feet: list = dataclasses.field(default_factory=list)

    width_used: float = 0.0  # the first plan's

    def plan_from(self, robot):
        """The footstep plan from where the contacts hold the feet now."""
        left, right = (np.asarray(robot.getTransform(c.getContactFrame())) for c in self.parts[3:5])
        self.width_used = self.width if self.width > 0.0 else float(np.linalg.norm(left[:2, 3] - right[:2, 3]))
        return _orca.locomotion.FootstepPlan.walk(left, right, self.steps, self.length, self.width_used, self.turn,
                                                  self.first)


def _yaw(pose):
    return float(np.arctan2(pose[1, 0], pose[0, 0]))


@dataclasses.dataclass
class Result:
    """What a run recorded, one row per control cycle."""

    time: np.ndarray
    failures: np.ndarray
    torque: np.ndarray
    joint_position: np.ndarray
    controller_time: np.ndarray
    task_names: list
    position_error: np.ndarray
    orientation_error: np.ndarray
    waypoints: list
    contact_names: list
    contact_position: np.ndarray  # (cycles, contacts, 3): each contact point (a frame's origin, a ball's bottom)
    contact_established: np.ndarray  # (cycles, contacts): the contact fully active (ramp done)
    com_error: np.ndarray  # the first CoMTask's |c_des - c| (0 without one)
    com_height: np.ndarray
    pushes: list
    contact_switches: list
    com_position: np.ndarray | None = None  # (cycles, 3)
    contact_slip: np.ndarray | None = None  # (cycles, contacts, 3): the contact points' velocity, integrated
    torque_limit: np.ndarray | None = None
    # The collision constraints' world: MuJoCo's smallest distance between the
    # robot and the obstacles or between its checked links, per cycle (inf far
    # away), orca's (the constraints' smallest queried), the contacts there.
    collision_distance: np.ndarray | None = None
    constraint_distance: np.ndarray | None = None
    collision_contact_cycles: int = 0
    collision_contacts: list = dataclasses.field(default_factory=list)  # the first of each pair: time, geoms
    collision_margin: float | None = None  # the smallest minimum distance of the constraints
    # A walk: its plan, each footstep where it landed (at the end of its
    # double support), the base's pose at the start and at the end.
    walk: object = None
    landings: list = dataclasses.field(default_factory=list)
    walk_replacements: list = dataclasses.field(default_factory=list)  # time, steps kept, the new walk's numbers
    base_start: np.ndarray | None = None
    base_end: np.ndarray | None = None
    base_height: np.ndarray | None = None
    position_min: np.ndarray | None = None
    position_max: np.ndarray | None = None
    log_dropped_cycles: int = 0  # cycles the log (run(log=...)) dropped, its buffer full
    restarted: bool = False  # the viewer asked for a restart: the run ended early

    # After a push ends, the time given to the robot to recover before its
    # tracking counts again.
    PUSH_RECOVERY = 1.0  # s
    # A contact switch lasts its ramp, and this long after it.
    SWITCH_SETTLING = 0.2  # s

    @classmethod
    def allocate(cls, steps, ndof, task_names, contact_names=()):
        n, c = len(task_names), len(contact_names)
        return cls(np.zeros(steps), np.zeros(steps, dtype=bool), np.zeros((steps, ndof)), np.zeros((steps, ndof)),
                   np.zeros(steps), task_names, np.zeros((steps, n)), np.zeros((steps, n)), [],
                   list(contact_names), np.zeros((steps, c, 3)), np.zeros((steps, c), dtype=bool),
                   np.zeros(steps), np.zeros(steps), [], [], com_position=np.zeros((steps, 3)),
                   contact_slip=np.zeros((steps, c, 3)))

    def outside_pushes(self):
        """Cycles that are neither in a push nor in the recovery after one."""
        mask = np.ones(len(self.time), dtype=bool)
        for push in self.pushes:
            end = push["time"] + push["duration"] + self.PUSH_RECOVERY
            mask &= ~((self.time >= push["time"]) & (self.time < end))
        return mask

    def contact_drift(self):
        """Per contact: the largest distance its point slid since each spell of
        full activation began (m): the displacement of a held frame, the slip
        of a rolling ball."""
        drift = {}
        for i, name in enumerate(self.contact_names):
            largest, anchor = 0.0, None
            for k in range(len(self.time)):
                if not self.contact_established[k, i]:
                    anchor = None
                    continue
                if anchor is None:
                    anchor = self.contact_slip[k, i].copy()
                largest = max(largest, float(np.linalg.norm(self.contact_slip[k, i] - anchor)))
            drift[name] = largest
        return drift

    def torque_steps(self):
        """|tau_k - tau_k-1|, the largest over the joints, per cycle (N.m)."""
        steps = np.zeros(len(self.time))
        if len(self.time) > 1:
            steps[1:] = np.max(np.abs(np.diff(self.torque, axis=0)), axis=1)
        return steps

    def metrics(self):
        """The summary: tracking, limits, failures and controller time."""
        limit = np.where(np.isfinite(self.torque_limit), self.torque_limit, np.inf)
        torque_ratio = np.max(np.abs(self.torque), axis=0) / limit
        below = np.maximum(self.position_min - self.joint_position, 0.0)
        above = np.maximum(self.joint_position - self.position_max, 0.0)
        times_us = 1e6 * self.controller_time
        tracking = {}
        outside = self.outside_pushes()
        for i, name in enumerate(self.task_names):
            tracking[name] = {
                "position_error_rms": float(np.sqrt(np.mean(self.position_error[:, i] ** 2))),
                "position_error_final": float(self.position_error[-1, i]),
                "orientation_error_rms": float(np.sqrt(np.mean(self.orientation_error[:, i] ** 2))),
                "orientation_error_final": float(self.orientation_error[-1, i]),
                "position_error_max": float(np.max(self.position_error[:, i])),
                "orientation_error_max": float(np.max(self.orientation_error[:, i])),
            }
            if self.pushes and outside.any():
                tracking[name]["position_error_max_outside_pushes"] = float(np.max(self.position_error[outside, i]))
                tracking[name]["orientation_error_max_outside_pushes"] = float(
                    np.max(self.orientation_error[outside, i]))
        metrics = {
            "cycles": int(len(self.time)),
            "duration": float(self.time[-1] + (self.time[1] - self.time[0] if len(self.time) > 1 else 0.0)),
            "solve_failures": int(np.count_nonzero(self.failures)),
            "tracking": tracking,
            "waypoints": self.waypoints,
            "peak_torque_over_limit": float(np.max(torque_ratio)),
            "peak_torque_over_limit_per_joint": [float(r) for r in torque_ratio],
            "max_joint_position_limit_violation": float(max(np.max(below), np.max(above))),
            "max_torque_step": float(np.max(self.torque_steps())),
            "push_recovery_s": self.PUSH_RECOVERY,
            "controller_time_us": {
                "median": float(np.median(times_us)),
                "p99": float(np.percentile(times_us, 99)),
                "max": float(np.max(times_us)),
            },
        }
        if np.any(self.com_error):
            metrics["com_error_max_outside_pushes"] = float(np.max(self.com_error[outside])) if outside.any() else 0.0
            metrics["com_error_max"] = float(np.max(self.com_error))
            metrics["min_com_height"] = float(np.min(self.com_height))
        if self.contact_names:
            metrics["contact_drift_max"] = self.contact_drift()
        if self.pushes:
            metrics["pushes"] = self.pushes
        if self.walk is not None:
            plan = self.walk
            n = plan.size()
            left, right = np.asarray(plan.footAfter(_orca.locomotion.Side.Left, n)), np.asarray(
                plan.footAfter(_orca.locomotion.Side.Right, n))
            start_middle = 0.5 * (np.asarray(plan.start(_orca.locomotion.Side.Left))[:2, 3] +
                                  np.asarray(plan.start(_orca.locomotion.Side.Right))[:2, 3])
            planned = 0.5 * (left[:2, 3] + right[:2, 3]) - start_middle
            reached = self.base_end[:2, 3] - self.base_start[:2, 3]
            planned_turn = np.remainder(_yaw(left) - _yaw(np.asarray(plan.start(_orca.locomotion.Side.Left))) + np.pi,
                                        2 * np.pi) - np.pi
            reached_turn = np.remainder(_yaw(self.base_end) - _yaw(self.base_start) + np.pi, 2 * np.pi) - np.pi
            metrics["walk"] = {
                "steps": n,
                "landings": self.landings,
                "max_landing_position_error": max((x["position_error"] for x in self.landings), default=0.0),
                "max_landing_yaw_error": max((x["yaw_error"] for x in self.landings), default=0.0),
                "planned_distance": float(np.linalg.norm(planned)),
                "distance": float(np.linalg.norm(reached)),
                "planned_turn": float(planned_turn),
                "turn": float(reached_turn),
                "base_height_drop_max": float(self.base_height[0] - np.min(self.base_height)),
            }
            if self.walk_replacements:
                steps = self.torque_steps()
                for replacement in self.walk_replacements:
                    # The change of torque at the replacement, over its cycle and the next 50 ms.
                    window = (self.time >= replacement["time"]) & (self.time <= replacement["time"] + 0.05)
                    replacement["max_torque_step"] = float(np.max(steps[window]))
                metrics["walk"]["replacements"] = self.walk_replacements
        if self.collision_distance is not None:
            metrics["collision"] = {
                "contact_cycles": int(self.collision_contact_cycles),
                "first_contacts": self.collision_contacts[:10],
                "min_distance": float(np.min(self.collision_distance)),
                "min_distance_by_constraints": float(np.min(self.constraint_distance)),
                "minimum_distance_set": self.collision_margin,
            }
        if self.contact_switches:
            steps = self.torque_steps()
            for switch in self.contact_switches:
                window = (self.time >= switch["time"]) & (
                    self.time <= switch["time"] + switch["ramp"] + self.SWITCH_SETTLING)
                switch["max_torque_step"] = float(np.max(steps[window])) if window.any() else 0.0
            metrics["contact_switches"] = self.contact_switches
        return metrics


def _progress_bar(done, total, width=40):
    filled = int(width * done / total)
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {100 * done // total:3d}%")
    sys.stderr.flush()

"""Closed-loop simulation of an ORCA-controlled robot in MuJoCo.

The URDF the controller uses is compiled by MuJoCo (``package://`` paths
resolved the way ORCA resolves them), with a free joint for a floating base,
a floor, and one torque actuator per actuated joint. State is read in the
controller's conventions and torques are applied as they are.
"""

from __future__ import annotations

import re
from pathlib import Path

import mujoco
import numpy as np

from . import _orca
from .mujoco_spec import make_compilable

_PACKAGE_URI = re.compile(r"package://([^/\"'\s]+)")


def load_urdf_text(urdf_url: str) -> str:
    """The URDF text with every ``package://NAME`` replaced by its directory."""
    path = _orca.robot.resolvePackageUri(urdf_url)
    text = Path(path).read_text()
    resolved = {}

    def resolve(match):
        name = match.group(1)
        if name not in resolved:
            resolved[name] = _orca.robot.resolvePackageUri("package://" + name)
        return resolved[name]

    return _PACKAGE_URI.sub(resolve, text)


def _quaternion_to_matrix(q):
    matrix = np.zeros(9)
    mujoco.mju_quat2Mat(matrix, np.asarray(q, dtype=float))
    return matrix.reshape(3, 3)


class MujocoSimulation:
    """A robot in MuJoCo, driven by joint torques.

    joint_names: the controller's degrees of freedom, in its order (each gets a
    motor). floating_base: adds a free joint to the root link. timestep: MuJoCo's
    integration step (s); ``step`` advances by whole steps per control period.
    joint_limits=False removes MuJoCo's end stops, so that a test sees what
    the controller alone does at the limits. ``obstacles`` (orca.constraint.
    Obstacle) are placed in the world, where the robot touches them;
    ``link_pairs`` (pairs of link names) are the pairs of the robot's own
    links that collide (none by default), so that a self-collision shows as a
    contact. ``adjustments`` says what of the
    description MuJoCo could not take as it is and how it is simulated
    instead (see mujoco_spec), one sentence each.
    """

    # Robot geoms touch the floor but not each other (the controller knows no
    # self-collision, and adjacent meshes of real arms often overlap).
    _ROBOT_CONTYPE, _ROBOT_CONAFFINITY = 2, 1
    _FLOOR_CONTYPE, _FLOOR_CONAFFINITY = 1, 2
    # A stiffer contact than MuJoCo's default (time constant 0.02 s): the
    # controller models rigid contacts, and under a humanoid's weight the
    # default lets a foot sink by most of a millimetre. 5 ms stays above the
    # 2 timesteps MuJoCo needs at 1 kHz.
    _CONTACT_SOLREF = [0.005, 1.0]
    # How far apart (m) the distances between the robot and the obstacles and
    # between its checked links are measured.
    _DISTANCE_REACH = 0.05

    def __init__(self, urdf_url, joint_names, floating_base=False, timestep=0.001, floor=True,
                 joint_limits=True, obstacles=(), link_pairs=()):
        spec = mujoco.MjSpec.from_string(load_urdf_text(urdf_url))
        self.adjustments = make_compilable(spec)
        # Every link keeps its body (MuJoCo fuses a URDF's welded links into
        # their parents by default): a push or a reading names the link.
        spec.compiler.fusestatic = False
        spec.option.timestep = timestep
        # Elliptic friction cones with a frictional impedance ten times the
        # normal one: MuJoCo's soft contacts then hold a foot the way the
        # controller's rigid model does (a Go1 pushed at 0.3 m/s let its ball
        # feet creep 3.7 mm with the default pyramid, 0.55 mm with these).
        spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
        spec.option.impratio = 10.0
        for joint in spec.joints:
            # Pinocchio's model has no joint damping, friction or armature:
            # keep the simulated robot the same so tracking tests the controller.
            for field in ("damping", "frictionloss", "armature"):
                # (scalars or small arrays, depending on MuJoCo's version)
                setattr(joint, field, np.zeros_like(np.asarray(getattr(joint, field), dtype=float)))
            if not joint_limits:  # no end stops: only the controller keeps the joints in range
                joint.limited = mujoco.mjtLimited.mjLIMITED_FALSE
        for equality in spec.equalities:
            # A URDF <mimic> joint is a joint equality in MuJoCo, as it is a
            # follower of its leader in the controller's model: kept, as stiff
            # as the contacts, and with the impedance near 1 so that the
            # follower's acceleration is the leader's times the ratio.
            if equality.type == mujoco.mjtEq.mjEQ_JOINT:
                equality.solref = self._CONTACT_SOLREF
                equality.solimp[:2] = [0.9999, 0.9999]
        for geom in spec.geoms:
            geom.contype, geom.conaffinity = self._ROBOT_CONTYPE, self._ROBOT_CONAFFINITY
            geom.solref = self._CONTACT_SOLREF
        if floating_base:
            spec.worldbody.first_body().add_freejoint()
        robot_geoms = self._name_geoms(spec)
        obstacle_names = [self._add_obstacle(spec, obstacle) for obstacle in obstacles]
        checked_pairs = []
        for link_a, link_b in link_pairs:
            for geom_a in robot_geoms.get(link_a, []):
                for geom_b in robot_geoms.get(link_b, []):
                    spec.add_pair(geomname1=geom_a, geomname2=geom_b, solref=self._CONTACT_SOLREF)
                    checked_pairs.append((geom_a, geom_b))
        if floor:
            spec.worldbody.add_geom(
                name="floor",
                type=mujoco.mjtGeom.mjGEOM_PLANE,
                size=[20.0, 20.0, 0.1],
                contype=self._FLOOR_CONTYPE,
                conaffinity=self._FLOOR_CONAFFINITY,
                rgba=[0.8, 0.8, 0.8, 1.0],
                solref=self._CONTACT_SOLREF,
            )
            spec.worldbody.add_light(pos=[0, 0, 4], dir=[0, 0, -1], diffuse=[0.7, 0.7, 0.7])
        simulated = {joint.name for joint in spec.joints}
        missing = [name for name in joint_names if name not in simulated]
        if missing:
            raise ValueError(f"the MuJoCo bridge simulates one-dof joints of the same names as the controller's, "
                             f"and MuJoCo's model of '{urdf_url}' has no joint {', '.join(missing)} "
                             f"(a planar or floating joint below the root is not bridged)")
        for name in joint_names:
            spec.add_actuator(name=name + "_motor", target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        geom_id = lambda name: self.model.geom(name).id  # noqa: E731
        self._obstacle_geoms = {geom_id(name) for name in obstacle_names}
        self._robot_geoms = [geom_id(g) for geoms in robot_geoms.values() for g in geoms]
        self._checked_pairs = [(geom_id(a), geom_id(b)) for a, b in checked_pairs]
        self._checked_set = set(self._checked_pairs)
        self._measured_pairs = np.array(
            [(g, o) for o in self._obstacle_geoms for g in self._robot_geoms] + self._checked_pairs,
            dtype=int).reshape(-1, 2)
        self.floating_base = floating_base
        self.joint_names = list(joint_names)
        self._qpos = np.array([self.model.joint(n).qposadr[0] for n in joint_names], dtype=int)
        self._qvel = np.array([self.model.joint(n).dofadr[0] for n in joint_names], dtype=int)
        self._root_body = self.model.body(1).id if self.model.nbody > 1 else 0
        # The followers of joint equalities (mimic joints): (follower's qpos
        # and dof address, leader's, polynomial coefficients).
        self._followers = []
        for eq in range(self.model.neq):
            if self.model.eq_type[eq] == mujoco.mjtEq.mjEQ_JOINT and self.model.eq_active0[eq]:
                follower, leader = self.model.eq_obj1id[eq], self.model.eq_obj2id[eq]
                self._followers.append((self.model.jnt_qposadr[follower], self.model.jnt_dofadr[follower],
                                        self.model.jnt_qposadr[leader], self.model.jnt_dofadr[leader],
                                        self.model.eq_data[eq, :5].copy()))

    @staticmethod
    def _name_geoms(spec):
        """Names every robot geom "<link>/<i>" (the URDF leaves them unnamed);
        returns them per link."""
        per_link = {}
        for body in spec.bodies:
            if body.name == "world":
                continue
            for i, geom in enumerate(body.geoms):
                if not geom.name:
                    geom.name = f"{body.name}/{i}"
                per_link.setdefault(body.name, []).append(geom.name)
        return per_link

    def _add_obstacle(self, spec, obstacle):
        shape = _orca.constraint.ObstacleShape
        size = np.asarray(obstacle.size, dtype=float)
        pose = np.asarray(obstacle.pose)
        quaternion = np.zeros(4)
        mujoco.mju_mat2Quat(quaternion, pose[:3, :3].flatten())
        name = "obstacle/" + obstacle.name
        geom = dict(name=name, pos=pose[:3, 3], quat=quaternion, contype=self._FLOOR_CONTYPE,
                    conaffinity=self._FLOOR_CONAFFINITY, rgba=[0.9, 0.45, 0.1, 0.6], solref=self._CONTACT_SOLREF)
        if obstacle.shape == shape.Sphere:
            geom.update(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[size[0], 0, 0])
        elif obstacle.shape == shape.Box:
            geom.update(type=mujoco.mjtGeom.mjGEOM_BOX, size=0.5 * size)
        elif obstacle.shape == shape.Capsule:
            geom.update(type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[size[0], 0.5 * size[1], 0])
        elif obstacle.shape == shape.Cylinder:
            geom.update(type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[size[0], 0.5 * size[1], 0])
        else:
            spec.add_mesh(name=name, file=_orca.robot.resolvePackageUri(obstacle.mesh), scale=size)
            geom.update(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name)
        spec.worldbody.add_geom(**geom)
        return name

    def collision_contacts(self):
        """The robot touching an obstacle or two of its checked links touching, as (geom, geom) names."""
        found = []
        for contact in self.data.contact[:self.data.ncon]:
            g1, g2 = int(contact.geom1), int(contact.geom2)
            if ((g1 in self._obstacle_geoms) != (g2 in self._obstacle_geoms)
                    or (g1, g2) in self._checked_set or (g2, g1) in self._checked_set):
                found.append((self.model.geom(g1).name, self.model.geom(g2).name))
        return found

    def smallest_distance(self):
        """MuJoCo's smallest signed distance between the robot and the obstacles and
        between its checked links (m; inf beyond _DISTANCE_REACH). Only the
        pairs whose bounding spheres come that near are measured."""
        pairs = self._measured_pairs
        if len(pairs) == 0:
            return np.inf
        centres, radii = self.data.geom_xpos, self.model.geom_rbound
        gaps = np.linalg.norm(centres[pairs[:, 0]] - centres[pairs[:, 1]], axis=1) - radii[pairs[:, 0]] - radii[pairs[:, 1]]
        smallest = np.inf
        for a, b in pairs[gaps < self._DISTANCE_REACH]:
            smallest = min(smallest, mujoco.mj_geomDistance(self.model, self.data, int(a), int(b),
                                                            self._DISTANCE_REACH, None))
        return smallest if smallest < self._DISTANCE_REACH else np.inf

    @property
    def time(self):
        return self.data.time

    def set_state(self, joint_pos, joint_vel=None, world_H_base=None):
        """Places the robot (joint positions in rad or m, base pose 4x4) and runs the kinematics."""
        self.data.qpos[self._qpos] = joint_pos
        self.data.qvel[self._qvel] = 0.0 if joint_vel is None else joint_vel
        if self.floating_base:
            pose = np.eye(4) if world_H_base is None else np.asarray(world_H_base)
            quaternion = np.zeros(4)
            mujoco.mju_mat2Quat(quaternion, pose[:3, :3].flatten())
            self.data.qpos[0:3] = pose[:3, 3]
            self.data.qpos[3:7] = quaternion
            self.data.qvel[0:6] = 0.0
        for follower_q, follower_v, leader_q, leader_v, c in self._followers:
            # q_f = c0 + c1 q + c2 q^2 + ..., and its rate.
            x, dx = self.data.qpos[leader_q], self.data.qvel[leader_v]
            self.data.qpos[follower_q] = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * c[4])))
            self.data.qvel[follower_v] = dx * (c[1] + x * (2 * c[2] + x * (3 * c[3] + x * 4 * c[4])))
        mujoco.mj_forward(self.model, self.data)

    def joint_state(self):
        """(joint positions, joint velocities) in the controller's order."""
        return self.data.qpos[self._qpos].copy(), self.data.qvel[self._qvel].copy()

    def base_state(self):
        """(world_H_base 4x4, base velocity [linear; angular] at its origin in world axes).

        MuJoCo's free joint gives the linear velocity in world axes but the
        angular velocity in the body frame: rotate it to the world.
        """
        pose = np.eye(4)
        rotation = _quaternion_to_matrix(self.data.qpos[3:7])
        pose[:3, :3] = rotation
        pose[:3, 3] = self.data.qpos[0:3]
        velocity = np.concatenate([self.data.qvel[0:3], rotation @ self.data.qvel[3:6]])
        return pose, velocity

    def send_state_to(self, robot):
        """robot.setRobotState from the simulated state, in the controller's conventions.

        The free joint moves the root link, so the robot's base frame must be it.
        """
        q, qd = self.joint_state()
        if self.floating_base:
            if robot.getBaseFrame() != self.model.body(self._root_body).name:
                raise RuntimeError(f"the MuJoCo bridge gives the state of the root link "
                                   f"'{self.model.body(self._root_body).name}', but the robot's base frame is "
                                   f"'{robot.getBaseFrame()}'")
            pose, velocity = self.base_state()
            robot.setRobotState(pose, q, velocity, qd, np.asarray(self.model.opt.gravity, dtype=float))
        else:
            robot.setRobotState(q, qd)

    def apply_external_force(self, body, force, torque=(0.0, 0.0, 0.0)):
        """A force (N) and torque (N.m) in world axes at the body's centre of mass, until cleared."""
        body_id = self.model.body(body).id
        self.data.xfrc_applied[body_id, :3] = force
        self.data.xfrc_applied[body_id, 3:] = torque

    def clear_external_forces(self):
        self.data.xfrc_applied[:] = 0.0

    def step_drives(self, controller, duration, drive_period=None):
        """Runs the controller's last command for `duration` seconds as its drives
        would, by its CommandMode (Controller.getDriveTorque: the torque itself,
        the joint impedance law, position or velocity servos with the
        controller's drive gains, within the torque limits), evaluated from the
        simulated state every `drive_period` seconds (default: every MuJoCo
        step; 0.25 ms for 4 kHz drives)."""
        if controller.getCommandMode() == _orca.optim.CommandMode.Torque:
            return self.step(controller.getJointTorqueCommand(), duration)
        timestep = self.model.opt.timestep
        substeps = max(1, int(round((drive_period or timestep) / timestep)))
        steps = max(1, int(round(duration / timestep)))
        for k in range(steps):
            if k % substeps == 0:
                self.data.ctrl[:] = controller.getDriveTorque(self.data.qpos[self._qpos], self.data.qvel[self._qvel])
            mujoco.mj_step(self.model, self.data)

    def step(self, torque, duration):
        """Applies the joint torques for `duration` seconds (whole MuJoCo steps)."""
        self.data.ctrl[:] = torque
        steps = max(1, int(round(duration / self.model.opt.timestep)))
        for _ in range(steps):
            mujoco.mj_step(self.model, self.data)

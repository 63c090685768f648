"""PlaCo's side of bench/python/peers.py: the two scenarios written with
PlaCo's DynamicsSolver, run in PlaCo's own virtual environment (PlaCo pins
Pinocchio 3.8, which cannot share a process with orca's Pinocchio 4).

The driver starts this script with the venv's python and speaks to it in
JSON lines, one request on stdin, one answer on stdout:

  {"setup": NAME, "scenario": SCENARIO, "params": {...}, "back_to_back": B}  -> {}
  {"run": NAME, "count": N, "timed": T}       -> {"times": [us, ...]}  ([] when not timed)
  {"report": NAME}                            -> {"tracking": {...}, "failures": F, "qp": "..."}

NAME is one contestant, B its Runner's back_to_back (cycles.py); a request
that failed is answered {"error": "traceback"}. It ends at the end of its
input. Anything PlaCo or Pinocchio print goes to stderr, so
that stdout carries the answers only.
"""

import json
import os
import sys
import traceback

import numpy as np
import placo

import panda_reach
import talos_balance
from cycles import DT, Runner, TrackingError

# orca's global regularisation of its variables (library.md): PlaCo's torque
# regularisation (its torque_cost, 1e-3 by default) is set to it.
ORCA_GLOBAL_REGULARISATION = 1e-8


def qp_size(solver):
    """What PlaCo's QP solver got on the last solve."""
    problem = solver.problem
    return (f"qpmad: {problem.n_variables} variables ({problem.fixed_variables} fixed, {problem.determined_variables} "
            f"eliminated by equalities, {problem.free_variables} free), {problem.n_inequalities} inequalities, "
            f"{problem.slack_variables} slacks")


def load_robot(urdf_path):
    """PlaCo's model of the robot: Pinocchio's, always below a free flyer.
    Its collision pairs are not needed (no collision avoidance here)."""
    return placo.RobotWrapper(urdf_path, placo.Flags.ignore_collisions)


def enable_limits(solver, robot, braking_acceleration):
    """Torque, velocity and position limits. PlaCo keeps a joint able to brake
    at `qdd_safe` before its position limit, as orca's limits do at their
    braking capacity."""
    solver.enable_torque_limits(True)
    solver.enable_velocity_limits(True)
    solver.enable_joint_limits(True)
    for joint in robot.joint_names():
        solver.set_qdd_safe(joint, braking_acceleration)


def set_gains(task, kp, kd):
    task.kp = kp
    task.kd = kd


class PlacoCycle:
    """The timed part of a cycle, the same for every PlaCo scenario: the
    state written (by the scenario's _write_state), the kinematics, the
    solve, the joints' torques read."""

    def cycle(self, t):
        self._write_state()
        self.robot.update_kinematics()
        self.result = self.solver.solve(False)
        self.tau = self.result.tau[6:]
        return self.result.success

    def qp_size(self):
        return qp_size(self.solver)


class PlacoPandaReach(PlacoCycle):
    """The Panda of panda_reach: hand frame task, posture, limits; the base
    of PlaCo's free flyer held still (mask_fbase)."""

    def __init__(self, params):
        self.robot = load_robot(params["urdf_path"])
        self.sim = panda_reach.PandaSimulation(params["urdf_path"])
        self.q = self.robot.state.q.copy()  # the free flyer at the world's origin, then the joints
        self.qd = np.zeros(self.robot.model.nv)
        self._write_state()
        self.robot.update_kinematics()
        self.start_pose = self.robot.get_T_world_frame(panda_reach.HAND)
        self.solver = self._make_solver()
        self.tracking = TrackingError()
        self.target = self.start_pose
        self.result = None

    def _make_solver(self):
        solver = placo.DynamicsSolver(self.robot)
        solver.dt = DT
        solver.mask_fbase(True)
        solver.torque_cost = ORCA_GLOBAL_REGULARISATION
        enable_limits(solver, self.robot, panda_reach.MAX_ACCELERATION)
        self.hand = solver.add_frame_task(panda_reach.HAND, self.start_pose)
        self.hand.configure("hand", "soft", panda_reach.HAND_WEIGHT, panda_reach.HAND_WEIGHT)
        set_gains(self.hand.position(), panda_reach.HAND_KP, panda_reach.HAND_KD)
        set_gains(self.hand.orientation(), panda_reach.HAND_KP, panda_reach.HAND_KD)
        posture = solver.add_joints_task()
        posture.set_joints(dict(zip(self.robot.joint_names(), panda_reach.HOME)))
        posture.configure("posture", "soft", panda_reach.POSTURE_WEIGHT)
        set_gains(posture, panda_reach.POSTURE_KP, panda_reach.POSTURE_KD)
        return solver

    def _write_state(self):
        self.q[7:] = self.sim.q
        self.qd[6:] = self.sim.v
        self.robot.state.q = self.q
        self.robot.state.qd = self.qd

    def before(self, t):
        self.target = panda_reach.hand_target(self.start_pose, t)
        self.hand.T_world_frame = self.target


    def after(self, dt):
        self.tracking.add(self.target[:3, 3], self.robot.get_T_world_frame(panda_reach.HAND)[:3, 3])
        self.sim.step(self.tau, dt)


class PlacoTalosBalance(PlacoCycle):
    """Talos of talos_balance: two planar contacts, CoM, torso orientation,
    posture, limits; the state following the solver's own accelerations."""

    def __init__(self, params):
        self.params = params
        self.robot = load_robot(params["urdf_path"])
        self.state = talos_balance.FloatingBaseState(params["urdf_path"], np.array(params["home_posture"]))
        self._write_state()
        self.robot.update_kinematics()
        self.com_start = self.robot.com_world()
        self.solver = self._make_solver()
        self.tracking = TrackingError()
        self.reference = None
        self.result = None

    def _make_solver(self):
        tasks, constraints = self.params["tasks"], self.params["constraints"]
        solver = placo.DynamicsSolver(self.robot)
        solver.dt = DT
        solver.torque_cost = ORCA_GLOBAL_REGULARISATION
        enable_limits(solver, self.robot, constraints["position_limits"]["max_acceleration"])
        for contact in (c for c in constraints.values() if c["type"] == "Contact"):
            self._add_contact(solver, contact, tasks["contact_forces"]["weight"])
        com = tasks["com"]
        self.com = solver.add_com_task(self.com_start)
        self.com.configure("com", "soft", com["weight"])
        set_gains(self.com, com["kp"], com["kd"])
        torso = tasks["torso"]  # orientation only (the YAML's selection)
        frame = torso["servo"]["control_frame"]
        orientation = solver.add_orientation_task(frame, self.robot.get_T_world_frame(frame)[:3, :3])
        orientation.configure("torso", "soft", torso["weight"])
        set_gains(orientation, torso["servo"]["kp"], torso["servo"]["kd"])
        posture = tasks["posture"]
        joints = solver.add_joints_task()
        joints.set_joints(dict(zip(self.robot.joint_names(), posture["desired_position"])))
        joints.configure("posture", "soft", posture["weight"])
        set_gains(joints, posture["kp"], posture["kd"])
        # (The YAML's angular momentum task has no counterpart in PlaCo's DynamicsSolver.)
        return solver

    def _add_contact(self, solver, contact, force_weight):
        """A sole on the floor: its frame held still by a hard frame task with
        no gains (the acceleration of a still contact is zero), and a
        unilateral planar contact with friction and the CoP in the rectangle."""
        frame = contact["contact_frame"]
        sole = solver.add_frame_task(frame, self.robot.get_T_world_frame(frame))
        sole.configure(frame, "hard", 1.0, 1.0)
        set_gains(sole.position(), 0.0, 0.0)
        set_gains(sole.orientation(), 0.0, 0.0)
        planar = solver.add_planar_contact(sole)
        x_min, x_max, y_min, y_max = contact["contact_rectangle"]
        planar.length, planar.width = x_max - x_min, y_max - y_min  # centred on the frame here
        # orca's pyramid of n faces is inscribed in the cone: |f_t| <= mu cos(pi / n) f_n along the
        # sole's axes for n = 4, where PlaCo bounds |f_x| and |f_y| by its mu f_n.
        planar.mu = contact["friction_coeff"] * np.cos(np.pi / contact["number_of_faces"])
        # orca's regularisation of the whole contact wrench.
        planar.weight_forces = force_weight
        planar.weight_moments = force_weight
        planar.weight_tangentials = 0.0

    def _write_state(self):
        self.robot.state.q = self.state.q
        self.robot.state.qd = self.state.v

    def before(self, t):
        self.reference = talos_balance.com_reference(self.com_start, t)
        self.com.target_world, self.com.dtarget_world, self.com.ddtarget_world = self.reference


    def after(self, dt):
        self.tracking.add(self.reference[0], self.robot.com_world())
        self.state.follow(self.result.qdd, dt)


SCENARIOS = {"panda_reach": PlacoPandaReach, "talos_balance": PlacoTalosBalance}


def answer(request, runners):
    if "setup" in request:
        contestant = SCENARIOS[request["scenario"]](request["params"])
        runners[request["setup"]] = Runner(contestant, request["back_to_back"])
        return {}
    if "run" in request:
        return {"times": runners[request["run"]].run(request["count"], request["timed"])}
    if "report" in request:
        runner = runners[request["report"]]
        return {"tracking": runner.contestant.tracking.summary(), "failures": runner.failures,
                "qp": runner.contestant.qp_size()}
    raise ValueError(f"unknown request {request}")


def main():
    # The answers get stdout's descriptor; whatever else is printed goes to stderr.
    answers = os.fdopen(os.dup(sys.stdout.fileno()), "w")
    os.dup2(sys.stderr.fileno(), sys.stdout.fileno())
    runners = {}
    for line in sys.stdin:
        try:
            reply = answer(json.loads(line), runners)
        except Exception:
            reply = {"error": traceback.format_exc()}
        answers.write(json.dumps(reply) + "\n")
        answers.flush()


if __name__ == "__main__":
    main()

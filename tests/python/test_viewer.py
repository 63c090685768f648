"""The live web view in a real browser: Debian's Chromium, headless, driven
by Playwright (no browser is downloaded), opens the page while a Panda runs
in MuJoCo under the controller. The robot must be drawn (the pixels the
robot's meshes cover change when they are hidden), a target moved through
the page's own number field must move the task's reference and the hand must
follow, and the page's push button must hand over the push asked for."""

import io
import shutil
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "python"))
from panda_controller import HOME, build_panda_controller  # noqa: E402

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
# Software WebGL in a headless browser.
BROWSER_FLAGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
                 "--no-sandbox", "--disable-dev-shm-usage"]


class PandaUnderTheView:
    """The Panda controller against MuJoCo at real time, its view served, in a thread."""

    def __init__(self):
        from orca.mujoco_bridge import MujocoSimulation
        from orca.viewer import Viewer

        self.robot, self.controller = build_panda_controller()
        self.controller.activateTasksAndConstraints()
        self.sim = MujocoSimulation(self.robot.getUrdfUrl(), self.robot.getJointNames(), timestep=0.001)
        self.sim.set_state(HOME)
        self.sim.send_state_to(self.robot)
        assert self.controller.update(0.0, 0.001)
        self.viewer = Viewer(self.controller, port=8123, speed=1.0, simulation=self.sim)
        self.failures = 0
        self.pushes = []  # (body, force) the loop received from the view
        self._stop = False
        self._thread = threading.Thread(target=self._loop, daemon=True)
        self._thread.start()

    def _loop(self):
        k = 0
        while not self._stop:
            t = k * 0.001
            self.sim.send_state_to(self.robot)
            self.failures += 0 if self.controller.update(t, 0.001) else 1
            for body, force, _ in self.viewer.take_pushes():
                self.pushes.append((body, force))
            self.sim.step(self.controller.getJointTorqueCommand(), 0.001)
            self.viewer.update(t)
            k += 1

    def close(self):
        self._stop = True
        self.viewer.resume()
        self._thread.join(timeout=10)
        self.viewer.close()


def while_paused(viewer, action):
    """Runs a page action with the run paused: the scene stops changing, and
    the software renderer leaves the page free to take the input."""
    viewer.pause()
    time.sleep(1.0)
    try:
        return action()
    finally:
        viewer.resume()


def screenshot(page, viewer):
    """The page, the run paused so that the software renderer keeps up."""
    viewer.pause()
    time.sleep(1.0)
    image = np.asarray(Image.open(io.BytesIO(page.screenshot(timeout=120000))).convert("RGB"), dtype=int)
    viewer.resume()
    return image


def test_the_page_draws_the_robot_and_moves_a_target():
    from playwright.sync_api import sync_playwright

    assert Path(CHROMIUM).exists(), "Debian's chromium is needed (scripts/install-system-packages.sh chromium)"
    run = PandaUnderTheView()
    viewer, servo = run.viewer, run.controller.getTask("hand").servoController()
    try:
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=BROWSER_FLAGS)
            page = browser.new_page(viewport={"width": 800, "height": 600})
            page.goto(viewer.url)
            page.wait_for_selector("canvas", timeout=60000)
            start = time.time()
            while not viewer.server.get_clients() and time.time() - start < 60:
                time.sleep(0.1)
            assert viewer.server.get_clients(), "the page never connected"
            time.sleep(3.0)

            # The robot is drawn: hiding its meshes changes the pixels it covers.
            shown = screenshot(page, viewer)
            viewer.meshes.set_visible(False)
            time.sleep(1.0)
            hidden = screenshot(page, viewer)
            viewer.meshes.set_visible(True)
            scene = (slice(150, 600), slice(0, 460))  # the 3-D view, left of the control panel
            robot_pixels = (np.abs(shown - hidden).sum(axis=2) > 60)[scene].sum()
            assert robot_pixels > 2000, f"only {robot_pixels} pixels of robot"
            colours = len(np.unique(shown[scene].reshape(-1, 3), axis=0))  # the grid, the robot, the gizmo
            assert colours > 50, f"a blank canvas ({colours} colours)"

            # The target moved through the page's own control: its x field.
            before = np.asarray(servo.getDesiredPoseInWorld())[:3, 3].copy()
            x_field = page.locator(f'[id="{viewer.targets["hand"].field._impl.uuid}"]')

            def type_x():
                x_field.fill(f"{before[0] + 0.1:.4f}", timeout=60000)
                x_field.press("Enter", timeout=60000)
            while_paused(viewer, type_x)
            deadline = time.time() + 20
            while time.time() < deadline:
                after = np.asarray(servo.getDesiredPoseInWorld())[:3, 3]
                if abs(after[0] - before[0] - 0.1) < 1e-3:
                    break
                time.sleep(0.1)
            assert after == pytest.approx(before + [0.1, 0.0, 0.0], abs=1e-3)
            time.sleep(3.0)  # the hand follows (3 s of real time, at 1 kHz)
            hand = run.robot.getTransform("panda_hand")[:3, 3]
            assert np.linalg.norm(hand - after) < 0.01, f"the hand is {np.linalg.norm(hand - after):.4f} m away"

            # The page's push button: 5 N.s along +y on the chosen body.
            push_button = page.locator(f'[id="{viewer.push_button._impl.uuid}"]')
            while_paused(viewer, lambda: push_button.click(timeout=60000))
            deadline = time.time() + 20
            while not run.pushes and time.time() < deadline:
                time.sleep(0.1)
            assert run.pushes, "the push never reached the loop"
            body, force = run.pushes[0]
            assert body == viewer.push_body.value
            assert np.asarray(force) * 0.1 == pytest.approx([0.0, 5.0, 0.0])
            browser.close()
        assert run.failures == 0
    finally:
        run.close()


def test_dragging_a_gizmo_moves_the_reference_position_and_orientation():
    """The messages the page sends while its gizmo is dragged, sent as it
    sends them (msgpack over the websocket, viser's subprotocol)."""
    import asyncio

    import msgspec
    import viser
    import websockets

    from orca.viewer import Viewer

    robot, controller = build_panda_controller()
    controller.activateTasksAndConstraints()
    assert controller.update(0.0, 0.001)
    viewer = Viewer(controller, port=8124, speed=0)
    servo = controller.getTask("hand").servoController()
    target = servo.getDesiredPoseInWorld()[:3, 3] + [0.05, -0.05, 0.1]
    turned = (0.0, 1.0, 0.0, 0.0)  # half a turn about x

    async def drag():
        async with websockets.connect(viewer.url.replace("http", "ws"), max_size=None,
                                      subprotocols=[f"viser-v{viser.__version__}"]) as ws:
            async def send(message):
                await ws.send(msgspec.msgpack.encode(message))
            # What the page sends first: its camera (the server then counts it as a client).
            await send({"type": "ViewerCameraMessage", "wxyz": (1.0, 0.0, 0.0, 0.0), "position": (1.0, 1.0, 1.0),
                        "fov": 1.0, "near": 0.01, "far": 100.0, "image_height": 480, "image_width": 640,
                        "look_at": (0.0, 0.0, 0.0), "up_direction": (0.0, 0.0, 1.0)})
            name = "/targets/hand"
            await send({"type": "TransformControlsDragStartMessage", "name": name, "owner": ""})
            await send({"type": "TransformControlsUpdateMessage", "name": name, "wxyz": turned,
                        "position": tuple(float(p) for p in target), "owner": ""})
            await send({"type": "TransformControlsDragEndMessage", "name": name, "owner": ""})
            for _ in range(50):
                if "hand" in viewer.held_tasks:
                    break
                await asyncio.sleep(0.1)
            await asyncio.sleep(0.5)  # the callbacks of the three messages run on viser's threads

    try:
        asyncio.run(drag())
        assert controller.update(0.001, 0.001)  # the servo's world pose is that of the last update
        desired = servo.getDesiredPoseInWorld()
        assert desired[:3, 3] == pytest.approx(target, abs=1e-9)
        assert desired[:3, :3] == pytest.approx(np.diag([1.0, -1.0, -1.0]), abs=1e-9)
        assert "hand" in viewer.held_tasks  # a scenario's trajectory no longer drives it
    finally:
        viewer.close()

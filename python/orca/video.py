"""Offscreen rendering of a simulation to a GIF or an MP4 (MuJoCo's renderer)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np


def _draw_segments(scene, segments, width=0.004, rgba=(1.0, 0.1, 0.1, 1.0)):
    """Adds each (p, q) segment to the scene as a thin red capsule: the closest
    pairs of the collision constraints."""
    for p, q in segments:
        if scene.ngeom >= scene.maxgeom:
            return
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3), np.zeros(9),
                            np.asarray(rgba, dtype=np.float32))
        mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, width, np.asarray(p, dtype=float),
                             np.asarray(q, dtype=float))
        scene.ngeom += 1


class VideoRecorder:
    """Called with the simulation at each frame time; finish() writes the file.

    The camera looks at the centre of the robot's bodies from a fixed
    direction, at a distance that fits the robot.
    """

    def __init__(self, path, width=400, height=300, fps=20, azimuth=135.0, elevation=-20.0):
        self.path = Path(path)
        if self.path.suffix.lower() not in (".gif", ".mp4"):
            raise RuntimeError(f"video file '{path}': expected a .gif or .mp4 name")
        self.width, self.height, self.fps = width, height, fps
        self.azimuth, self.elevation = azimuth, elevation
        self.frames = []
        self._renderer = None
        self._camera = None

    def __call__(self, sim):
        bodies = sim.data.xpos[1:] if sim.model.nbody > 1 else sim.data.xpos
        if self._renderer is None:
            self._renderer = mujoco.Renderer(sim.model, self.height, self.width)
            self._camera = mujoco.MjvCamera()
            # Fit the robot, not the floor (which dominates the model's own extent).
            size = max(0.5, float(np.ptp(bodies, axis=0).max()))
            self._camera.distance = 2.5 * size
            self._camera.azimuth, self._camera.elevation = self.azimuth, self.elevation
        # Follow the robot (a floating base moves).
        self._camera.lookat[:] = bodies.mean(axis=0)
        self._renderer.update_scene(sim.data, camera=self._camera)
        _draw_segments(self._renderer.scene, getattr(sim, "overlay_segments", ()))
        self.frames.append(self._renderer.render().copy())

    def finish(self):
        """Writes the frames; returns the path."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if not self.frames:
            raise RuntimeError("no frame was rendered")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self.path.suffix.lower() == ".gif":
            from PIL import Image

            images = [Image.fromarray(frame) for frame in self.frames]
            images[0].save(self.path, save_all=True, append_images=images[1:], duration=int(1000 / self.fps),
                           loop=0, optimize=True)
        else:
            import imageio.v3 as iio

            iio.imwrite(self.path, np.stack(self.frames), fps=self.fps, codec="libx264")
        return self.path

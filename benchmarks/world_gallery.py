"""A picture of the terrain grid, every kind from easy to hard, rendered by PyBullet and by MuJoCo.

Both engines build the same world description (``terrain="grid"``: a column per kind, rows at
difficulty 0, 0.5 and 1) and look at it from the same camera; PyBullet renders with its
TinyRenderer, MuJoCo with its own renderer (an OpenGL context: ``MUJOCO_GL=egl`` headless).
Run::

    MUJOCO_GL=egl python benchmarks/world_gallery.py --out docs/terrain_grid.png
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pybullet as pb

from env.quadruped_gym_env import QuadrupedGymEnv  # noqa: E402
from env.terrain import TILE_KINDS  # noqa: E402

TILE_M = 4.0
ROWS = 3


def grid_env(simulator: str) -> QuadrupedGymEnv:
    env = QuadrupedGymEnv(terrain="grid", simulator=simulator, robot_options={"visual_meshes": False},
                          terrain_options={"rows": ROWS, "tile_size_m": TILE_M, "border_m": 1.0, "curriculum": False,
                                           "kind_options": {"pyramid_stairs": {"platform_m": 1.0},
                                                            "pyramid_slopes": {"platform_m": 1.0}}})
    env.reset(seed=0)
    return env


def camera(env: QuadrupedGymEnv) -> dict:
    x0, x1, y0, y1 = env.terrain.world.extent()
    return {"target": [(x0 + x1) / 2 + 1.0, (y0 + y1) / 2, 0.0], "distance": 0.6 * (y1 - y0), "azimuth_deg": 0.0,
            "elevation_deg": -38.0}


def pybullet_image(width: int, height: int) -> np.ndarray:
    env = grid_env("pybullet")
    cam, cid = camera(env), env.client_id
    env.robot.reset(base_position=np.array([0.0, 0.0, -5.0]))  # out of the picture
    view = pb.computeViewMatrixFromYawPitchRoll(cam["target"], cam["distance"], cam["azimuth_deg"] - 90.0,
                                                cam["elevation_deg"], 0.0, 2, physicsClientId=cid)
    proj = pb.computeProjectionMatrixFOV(45.0, width / height, 0.1, 200.0, physicsClientId=cid)
    rgba = pb.getCameraImage(width, height, view, proj, renderer=pb.ER_TINY_RENDERER, physicsClientId=cid)[2]
    env.close()
    return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]


def mujoco_image(width: int, height: int) -> np.ndarray:
    import mujoco

    env = grid_env("mujoco")
    cam = camera(env)
    model, data = env.sim_handle()
    env.robot.reset(base_position=np.array([0.0, 0.0, -5.0]))
    model.vis.global_.offwidth, model.vis.global_.offheight = width, height
    model.vis.global_.fovy = 45.0
    renderer = mujoco.Renderer(model, height, width, max_geom=20000)
    view = mujoco.MjvCamera()
    view.lookat[:] = cam["target"]
    view.distance, view.azimuth, view.elevation = cam["distance"], cam["azimuth_deg"], cam["elevation_deg"]
    renderer.update_scene(data, camera=view)
    image = renderer.render()
    renderer.close()
    env.close()
    return image


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=Path("results/terrain_grid.png"))
    parser.add_argument("--size", type=int, nargs=2, default=(960, 600), metavar=("W", "H"))
    args = parser.parse_args(argv)
    width, height = args.size
    images = {"PyBullet": pybullet_image(width, height), "MuJoCo": mujoco_image(width, height)}
    fig, axes = plt.subplots(1, 2, figsize=(2 * width / 100, height / 100 + 0.6))
    kinds = ", ".join(TILE_KINDS)
    for ax, (name, image) in zip(axes, images.items()):
        ax.imshow(image)
        ax.set_title(f"{name}: difficulty 0, 0.5, 1 (near to far)")
        ax.axis("off")
    fig.suptitle(f"terrain='grid', one column per kind, right to left: {kinds}", fontsize=10)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

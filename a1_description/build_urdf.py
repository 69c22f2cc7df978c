"""Writes ``a1_description/a1.urdf`` from the published Unitree A1 parameters.

Geometry, masses and limits come from :mod:`env.a1`; the inertia tensors and
centre-of-mass offsets below are those of Unitree's public a1_description, given
for the FR leg and mirrored for the others (x mirrored for rear legs, y for left
legs). Only the diagonal of each inertia tensor is written: PyBullet turns a link's
inertial frame onto its principal axes when products of inertia are non-zero, and
for a free base that rotation leaks into the base orientation it reports (0.7° for
the A1 trunk). The products are at most 6 % of the diagonal terms. Collision shapes are primitives: a box trunk, a cylinder hip, box thigh and
calf, sphere feet. ``a1_meshes.urdf`` is the same robot with Unitree's A1 meshes as
visual geometry (the ``a1/meshes/*.obj`` that ship in ``pybullet_data``, found through
PyBullet's search path; their frames are those of this model's links to 1.2 mm), for the
GUI and videos: collision shapes, masses and inertias are the same text. Run ``python -m
a1_description.build_urdf`` after changing any constant; a test checks the shipped files
against this generator.
"""

from __future__ import annotations

from pathlib import Path

from env import a1
from env.a1 import (
    CALF_COM_M,
    CALF_INERTIA,
    HIP_COM_FR_M,
    HIP_INERTIA_FR,
    THIGH_COM_FR_M,
    THIGH_INERTIA_FR,
    TRUNK_COM_M,
    TRUNK_INERTIA,
)

FOOT_INERTIA = (9.6e-06, 0.0, 0.0, 9.6e-06, 0.0, 9.6e-06)

HIP_CYLINDER_M = (0.046, 0.04)  # radius, length (axis along y)
THIGH_BOX_M = (0.2, 0.0245, 0.034)
CALF_BOX_M = (0.2, 0.016, 0.016)

OUTPUT_PATH = Path(__file__).resolve().parent / "a1.urdf"
MESH_OUTPUT_PATH = Path(__file__).resolve().parent / "a1_meshes.urdf"

#: Per leg (FR, FL, RR, RL): the hip mesh's rotation and the thigh mesh (pybullet_data's a1.urdf).
HIP_MESH_RPY = ("3.14159265359 0 0", "0 0 0", "3.14159265359 3.14159265359 0", "0 3.14159265359 0")
THIGH_MESHES = ("thigh_mirror", "thigh", "thigh_mirror", "thigh")
MESH_DIR = "a1/meshes"


def _mirror(com, inertia, flip_x: bool, flip_y: bool):
    """Centre of mass and inertia of a link mirrored to another leg."""
    sx = -1.0 if flip_x else 1.0
    sy = -1.0 if flip_y else 1.0
    ixx, ixy, ixz, iyy, iyz, izz = inertia
    return (
        (com[0] * sx, com[1] * sy, com[2]),
        (ixx, ixy * sx * sy, ixz * sx, iyy, iyz * sy, izz),
    )


def _fmt(values) -> str:
    return " ".join(f"{v:.9g}" for v in values)


def _inertial(mass: float, com, inertia) -> str:
    ixx, _, _, iyy, _, izz = inertia
    ixy = ixz = iyz = 0.0
    return (
        f'    <inertial>\n      <origin rpy="0 0 0" xyz="{_fmt(com)}"/>\n'
        f'      <mass value="{mass:.9g}"/>\n'
        f'      <inertia ixx="{ixx:.9g}" ixy="{ixy:.9g}" ixz="{ixz:.9g}" '
        f'iyy="{iyy:.9g}" iyz="{iyz:.9g}" izz="{izz:.9g}"/>\n    </inertial>\n'
    )


def _shape(kind: str, geometry: str, xyz="0 0 0", rpy="0 0 0", material: str = "") -> str:
    mat = f'\n      <material name="{material}"/>' if material else ""
    return (
        f'    <{kind}>\n      <origin rpy="{rpy}" xyz="{xyz}"/>\n'
        f"      <geometry>{geometry}</geometry>{mat}\n    </{kind}>\n"
    )


def _link(name: str, inertial: str, geometry: str, xyz="0 0 0", rpy="0 0 0", material="",
          mesh: tuple[str, str] | None = None) -> str:
    """A link whose visual is its collision shape, or ``mesh`` (file stem, rpy) from :data:`MESH_DIR`."""
    visual = _shape("visual", geometry, xyz, rpy, material) if mesh is None else _shape(
        "visual", f'<mesh filename="{MESH_DIR}/{mesh[0]}.obj" scale="1 1 1"/>', rpy=mesh[1], material="a1")
    return (
        f'  <link name="{name}">\n'
        + visual
        + _shape("collision", geometry, xyz, rpy)
        + inertial
        + "  </link>\n"
    )


def _revolute(name: str, parent: str, child: str, xyz, axis: str, lower: float, upper: float) -> str:
    return (
        f'  <joint name="{name}" type="revolute">\n'
        f'    <origin rpy="0 0 0" xyz="{_fmt(xyz)}"/>\n'
        f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
        f'    <axis xyz="{axis}"/>\n    <dynamics damping="0" friction="0"/>\n'
        f'    <limit effort="{a1.TORQUE_LIMIT_NM:.9g}" lower="{lower:.9g}" upper="{upper:.9g}" '
        f'velocity="{a1.VELOCITY_LIMIT_RAD_S:.9g}"/>\n  </joint>\n'
    )


def _leg(index: int, meshes: bool = False) -> str:
    leg = a1.LEG_NAMES[index]
    rear = index >= 2
    left = a1.LEG_SIDE_SIGN[index] > 0
    hip_com, hip_inertia = _mirror(HIP_COM_FR_M, HIP_INERTIA_FR, rear, left)
    thigh_com, thigh_inertia = _mirror(THIGH_COM_FR_M, THIGH_INERTIA_FR, False, left)
    lower, upper = a1.JOINT_LOWER_RAD, a1.JOINT_UPPER_RAD
    radius, length = HIP_CYLINDER_M
    half_pi = "1.57079632679"
    thigh_offset = (0.0, a1.LEG_SIDE_SIGN[index] * a1.HIP_TO_THIGH_M, 0.0)
    parts = [
        _revolute(f"{leg}_hip_joint", "trunk", f"{leg}_hip", a1.HIP_OFFSETS_M[index], "1 0 0", lower[0], upper[0]),
        _link(
            f"{leg}_hip",
            _inertial(a1.HIP_MASS_KG, hip_com, hip_inertia),
            f'<cylinder length="{length}" radius="{radius}"/>',
            rpy=f"{half_pi} 0 0",
            material="dark",
            mesh=("hip", HIP_MESH_RPY[index]) if meshes else None,
        ),
        _revolute(f"{leg}_thigh_joint", f"{leg}_hip", f"{leg}_thigh", thigh_offset, "0 1 0", lower[1], upper[1]),
        _link(
            f"{leg}_thigh",
            _inertial(a1.THIGH_MASS_KG, thigh_com, thigh_inertia),
            f'<box size="{_fmt(THIGH_BOX_M)}"/>',
            xyz=f"0 0 {-a1.THIGH_LENGTH_M / 2:.9g}",
            rpy=f"0 {half_pi} 0",
            material="grey",
            mesh=(THIGH_MESHES[index], "0 0 0") if meshes else None,
        ),
        _revolute(
            f"{leg}_calf_joint", f"{leg}_thigh", f"{leg}_calf", (0.0, 0.0, -a1.THIGH_LENGTH_M), "0 1 0", lower[2], upper[2]
        ),
        _link(
            f"{leg}_calf",
            _inertial(a1.CALF_MASS_KG, CALF_COM_M, CALF_INERTIA),
            f'<box size="{_fmt(CALF_BOX_M)}"/>',
            xyz=f"0 0 {-a1.CALF_LENGTH_M / 2:.9g}",
            rpy=f"0 {half_pi} 0",
            material="dark",
            mesh=("calf", "0 0 0") if meshes else None,
        ),
        f'  <joint name="{leg}_foot_fixed" type="fixed">\n'
        f'    <origin rpy="0 0 0" xyz="0 0 {-a1.CALF_LENGTH_M:.9g}"/>\n'
        f'    <parent link="{leg}_calf"/>\n    <child link="{leg}_foot"/>\n  </joint>\n',
        _link(
            f"{leg}_foot",
            _inertial(a1.FOOT_MASS_KG, (0.0, 0.0, 0.0), FOOT_INERTIA),
            f'<sphere radius="{a1.FOOT_RADIUS_M}"/>',
            material="foot",
        ),
    ]
    return "".join(parts)


def build_urdf(meshes: bool = False) -> str:
    """The full URDF text of the A1 (with ``meshes``: Unitree's meshes as its visual geometry)."""
    header = (
        '<?xml version="1.0"?>\n'
        "<!-- Unitree A1, generated by a1_description/build_urdf.py from published parameters"
        + ("; visual meshes from pybullet_data's a1/meshes" if meshes else "") + ". -->\n"
        '<robot name="a1">\n'
        '  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>\n'
        '  <material name="dark"><color rgba="0.2 0.2 0.2 1"/></material>\n'
        '  <material name="foot"><color rgba="0.9 0.3 0.1 1"/></material>\n'
        + ('  <material name="a1"><color rgba="0.85 0.85 0.85 1"/></material>\n' if meshes else "")
    )
    trunk = _link(
        "trunk",
        _inertial(a1.TRUNK_MASS_KG, TRUNK_COM_M, TRUNK_INERTIA),
        f'<box size="{_fmt(a1.TRUNK_SIZE_M)}"/>',
        material="grey",
        mesh=("trunk", "0 0 0") if meshes else None,
    )
    legs = "".join(_leg(i, meshes) for i in range(a1.NUM_LEGS))
    return header + trunk + legs + "</robot>\n"


def main() -> None:
    OUTPUT_PATH.write_text(build_urdf())
    MESH_OUTPUT_PATH.write_text(build_urdf(meshes=True))
    print(f"wrote {OUTPUT_PATH} and {MESH_OUTPUT_PATH}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Writes our own OMPL.app-format problems: COLLADA meshes, .cfg and .path files.

Usage:  python3 assets/generate_omplapp.py [MESH_DIR [PROBLEM_DIR]]
        python3 assets/generate_omplapp.py --terrain DIR [CELLS]

MESH_DIR defaults to assets/omplapp and PROBLEM_DIR to scenes/omplapp next to
this script. Standard library only; deterministic output.

--terrain writes a large problem for `bench --collision`, not shipped: a
height field of 2 x CELLS^2 triangles (CELLS = 100 gives 20 000) as OBJ and a
.cfg flying the windows robot over it.

The meshes are written the way OMPL.app's own problem meshes are, so that a
loader placing them differently from OMPL.app gets a different problem:
  * planar problems: <up_axis>Z_UP</up_axis>, yet the plane is the file's x-z
    plane with the height along -y, and a node <matrix> scales by 100. assimp's
    default import (which OMPL.app uses) turns Z_UP to Y_UP, mapping file
    (x, y, z) to (x, z, -y), which lays the plane in x-y with heights up +z;
  * the robot is authored away from the origin: OMPL.app moves a robot by the
    mean of its vertices (its height kept for planar problems);
  * the spatial problem is Y_UP in centimetres (<unit meter="0.01">), so its
    numbers are 100 times the metres assimp returns.
"""

import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def fmt(v):
    s = "%.6f" % v
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def box(lo, hi):
    """Triangles (as vertex triples) of an axis-aligned box."""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    c = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (3, 0, 4, 7)]
    tris = []
    for a, b, cc, d in quads:
        tris.append((c[a], c[b], c[cc]))
        tris.append((c[a], c[cc], c[d]))
    return tris


def collada(tris, up, matrix=None, unit=None, colour=(0.6, 0.6, 0.65)):
    """A COLLADA 1.4.1 document with one mesh of triangles."""
    pos = []
    for t in tris:
        for v in t:
            pos.extend(v)
    n = len(tris) * 3
    asset = "    <asset>\n        <contributor><authoring_tool>Motion Explorer generate_omplapp.py" \
            "</authoring_tool></contributor>\n"
    if unit:
        asset += '        <unit meter="%s" name="%s"/>\n' % (fmt(unit[0]), unit[1])
    asset += "        <up_axis>%s</up_axis>\n    </asset>\n" % up
    node_matrix = ""
    if matrix:
        node_matrix = "                <matrix>%s</matrix>\n" % " ".join(fmt(v) for v in matrix)
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">\n'
        + asset +
        "    <library_effects>\n"
        '        <effect id="fx"><profile_COMMON><technique sid="common"><lambert><diffuse>'
        "<color>%s 1</color></diffuse></lambert></technique></profile_COMMON></effect>\n"
        "    </library_effects>\n"
        '    <library_materials><material id="mat"><instance_effect url="#fx"/></material>'
        "</library_materials>\n"
        "    <library_geometries>\n"
        '        <geometry id="geom"><mesh>\n'
        '            <source id="pos"><float_array id="pos-array" count="%d">%s</float_array>\n'
        '                <technique_common><accessor source="#pos-array" count="%d" stride="3">'
        '<param name="X" type="float"/><param name="Y" type="float"/>'
        '<param name="Z" type="float"/></accessor></technique_common></source>\n'
        '            <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>\n'
        '            <triangles count="%d" material="m"><input semantic="VERTEX" source="#verts" '
        'offset="0"/><p>%s</p></triangles>\n'
        "        </mesh></geometry>\n"
        "    </library_geometries>\n"
        "    <library_visual_scenes>\n"
        '        <visual_scene id="scene">\n'
        '            <node id="body" name="body">\n'
        + node_matrix +
        '                <instance_geometry url="#geom"><bind_material><technique_common>'
        '<instance_material symbol="m" target="#mat"/></technique_common></bind_material>'
        "</instance_geometry>\n"
        "            </node>\n"
        "        </visual_scene>\n"
        "    </library_visual_scenes>\n"
        '    <scene><instance_visual_scene url="#scene"/></scene>\n'
        "</COLLADA>\n"
    ) % (" ".join(fmt(c) for c in colour), len(pos), " ".join(fmt(v) for v in pos), n,
         len(tris), " ".join(str(i) for i in range(n)))


def planar_file(tris, scale=100.0):
    """World triangles (x, y in the plane, z up) as an OMPL.app planar file stores them."""
    return [tuple((x / scale, -z / scale, y / scale) for (x, y, z) in t) for t in tris]


SCALE100 = [100, 0, 0, 0, 0, 100, 0, 0, 0, 0, 100, 0, 0, 0, 0, 1]


def write(path, text):
    with open(path, "w", newline="\n") as f:
        f.write(text)


def terrain(out_dir, cells):
    """A bumpy height field of 2 * cells^2 triangles over [-3, 3]^2 and its problem."""
    os.makedirs(out_dir, exist_ok=True)
    n = cells + 1
    lines = ["# height field, %d triangles (assets/generate_omplapp.py --terrain)" % (2 * cells * cells)]
    for j in range(n):
        for i in range(n):
            x = -3.0 + 6.0 * i / cells
            y = -3.0 + 6.0 * j / cells
            z = -1.0 + 0.4 * math.sin(2.1 * x) * math.cos(1.7 * y)
            lines.append("v %s %s %s" % (fmt(x), fmt(y), fmt(z)))
    for j in range(cells):
        for i in range(cells):
            a = j * n + i + 1
            lines.append("f %d %d %d" % (a, a + 1, a + n + 1))
            lines.append("f %d %d %d" % (a, a + n + 1, a + n))
    write(os.path.join(out_dir, "terrain.obj"), "\n".join(lines) + "\n")
    robot = os.path.join(HERE, "omplapp", "windows_robot.dae")
    write(os.path.join(out_dir, "terrain.cfg"),
          "[problem]\nname = Terrain (%d triangles)\nrobot = %s\nworld = terrain.obj\n"
          "start.x = -2.5\nstart.y = -2.5\nstart.z = 0.0\nstart.axis.x = 0\nstart.axis.y = 0\n"
          "start.axis.z = 1\nstart.theta = 0\ngoal.x = 2.5\ngoal.y = 2.5\ngoal.z = 0.0\n"
          "goal.axis.x = 0\ngoal.axis.y = 0\ngoal.axis.z = 1\ngoal.theta = 0\n"
          "volume.min.x = -3\nvolume.min.y = -3\nvolume.min.z = -1.6\n"
          "volume.max.x = 3\nvolume.max.y = 3\nvolume.max.z = 1\n" % (2 * cells * cells, robot))


def main():
    if len(sys.argv) > 2 and sys.argv[1] == "--terrain":
        terrain(sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 100)
        return
    mesh_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "omplapp")
    prob_dir = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "scenes", "omplapp")
    os.makedirs(mesh_dir, exist_ok=True)
    os.makedirs(prob_dir, exist_ok=True)
    rel = os.path.relpath(mesh_dir, prob_dir).replace(os.sep, "/")

    # Planar: two pillars 3 x 3 x 2 at y = +-3 leave a gap |y| < 1.5 between
    # them and open sides beyond |y| > 4.5: three ways past them.
    pillars = box((-1.5, 1.5, 0.0), (1.5, 4.5, 2.0)) + box((-1.5, -4.5, 0.0), (1.5, -1.5, 2.0))
    write(os.path.join(mesh_dir, "pillars_planar_env.dae"),
          collada(planar_file(pillars), "Z_UP", SCALE100))
    # The robot, 1.6 x 0.8 x 1, authored with its centre at (5, 5, 0.5).
    car = box((4.2, 4.6, 0.0), (5.8, 5.4, 1.0))
    write(os.path.join(mesh_dir, "pillars_planar_robot.dae"),
          collada(planar_file(car), "Z_UP", SCALE100, colour=(0.9, 0.3, 0.15)))
    write(os.path.join(prob_dir, "pillars_planar.cfg"),
          "# Our own planar problem in OMPL.app's format (assets/generate_omplapp.py):\n"
          "# a 1.6 x 0.8 car passes two pillars, through the gap or around either.\n"
          "[problem]\n"
          "name = Pillars (OMPL.app format)\n"
          "robot = %s/pillars_planar_robot.dae\n"
          "world = %s/pillars_planar_env.dae\n"
          "start.x = -7.0\nstart.y = 0.0\nstart.theta = 0.0\n"
          "goal.x = 7.0\ngoal.y = 0.0\ngoal.theta = 0.0\n"
          "volume.min.x = -10.0\nvolume.min.y = -10.0\n"
          "volume.max.x = 10.0\nvolume.max.y = 10.0\n"
          "\n[benchmark]\ntime_limit = 10.0\nmem_limit = 1000.0\nrun_count = 10\n"
          "\n[planner]\nrrtconnect =\n" % (rel, rel))
    # Through the gap, turning a little on the way, as OMPL prints states.
    states = [(-7.0 + 2.0 * i, 0.3 * math.sin(i), 0.2 * math.sin(0.8 * i)) for i in range(8)]
    states[-1] = (7.0, 0.0, 0.0)
    write(os.path.join(prob_dir, "pillars_planar.path"),
          "".join("Compound state [\nRealVectorState [%s %s]\nSO2State [%s]\n]\n"
                  % (fmt(x), fmt(y), fmt(t)) for (x, y, t) in states))

    # Spatial, Y_UP in centimetres: a wall x in [-10, 10] cm with two square
    # windows 80 x 80 cm centred at y = +-100 cm, z = 0; a 50 x 30 x 30 cm box
    # robot authored with its centre at (0, 0, 250) cm.
    wall = []
    for (y0, y1, z0, z1) in [(-200, 200, 40, 200), (-200, 200, -200, -40),
                             (-200, -140, -40, 40), (-60, 60, -40, 40), (140, 200, -40, 40)]:
        wall += box((-10, y0, z0), (10, y1, z1))
    write(os.path.join(mesh_dir, "windows_env.dae"),
          collada(wall, "Y_UP", unit=(0.01, "centimeter")))
    write(os.path.join(mesh_dir, "windows_robot.dae"),
          collada(box((-25, -15, 235), (25, 15, 265)), "Y_UP", unit=(0.01, "centimeter"),
                  colour=(0.2, 0.5, 0.95)))
    write(os.path.join(prob_dir, "windows.cfg"),
          "# Our own spatial problem in OMPL.app's format (assets/generate_omplapp.py):\n"
          "# a box flies through either of two windows in a wall and turns on its way.\n"
          "[problem]\n"
          "name = Windows (OMPL.app format)\n"
          "robot = %s/windows_robot.dae\n"
          "world = %s/windows_env.dae\n"
          "start.x = -2.0\nstart.y = 0.0\nstart.z = 0.0\n"
          "start.axis.x = 0.0\nstart.axis.y = 0.0\nstart.axis.z = 1.0\nstart.theta = 0.0\n"
          "goal.x = 2.0\ngoal.y = 0.0\ngoal.z = 0.0\n"
          "goal.axis.x = 0.0\ngoal.axis.y = 1.0\ngoal.axis.z = 0.0\ngoal.theta = 1.5707963\n"
          "volume.min.x = -3.0\nvolume.min.y = -3.0\nvolume.min.z = -3.0\n"
          "volume.max.x = 3.0\nvolume.max.y = 3.0\nvolume.max.z = 3.0\n" % (rel, rel))
    q = math.sqrt(0.5)
    rows = [(-2, 0, 0, 0, 0, 0, 1), (-1, 1, 0, 0, 0, 0, 1), (1, 1, 0, 0, 0, 0, 1),
            (2, 0, 0, 0, q, 0, q)]
    write(os.path.join(prob_dir, "windows.path"),
          "".join(" ".join(fmt(v) for v in r) + "\n" for r in rows))


if __name__ == "__main__":
    main()

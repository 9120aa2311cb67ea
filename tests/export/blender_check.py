# Blender imports an exported glTF (docs/export.md) and its motion is the table's.
#   blender -b --python-exit-code 1 --python blender_check.py -- SCENE.gltf SCENE.table MEMBER CAMERA F1,F2,F3
# Asserts: one Blender object per glTF node; MEMBER's world position at the frames equals
# the table's (position + pivot, to 1e-4; glTF's +y up becomes Blender's +z up); CAMERA's
# lens is the table's lens angle at the first frame; the animation spans the table's frames.
import json
import math
import sys

import numpy

numpy.bool = bool  # Blender 3.4's importer uses numpy.bool, gone from numpy 1.24 (FACTS.md)

import bpy  # noqa: E402

gltf, table, member, camera, frames = sys.argv[sys.argv.index("--") + 1:]
frames = [int(f) for f in frames.split(",")]

objects, pivots, rows, fps, first, last, field = {}, {}, {}, 25.0, 1, 1, (36, 50)
columns = False
for line in open(table):
    w = line.split()
    if not w:
        continue
    if columns:
        rows[(int(w[0]), w[1])] = w  # table version 2: rows name their object
    elif w[0] == "object":
        objects[w[1]] = w[2]
    elif w[0] == "cast":
        pivots[w[1]] = [float(x) for x in w[2].split(",")]
    elif w[0] == "fps":
        fps = float(w[1])
    elif w[0] == "frames":
        first, last = int(w[1]), int(w[2])
    elif w[0] == "field":
        h, wd = w[1].split(":")
        field = (int(h), int(wd))
    elif w[0] == "columns":
        columns = True

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = round(fps)
bpy.ops.import_scene.gltf(filepath=gltf)

nodes = len(json.load(open(gltf))["nodes"])
assert len(bpy.data.objects) == nodes, f"{len(bpy.data.objects)} objects for {nodes} glTF nodes"

assert objects.get(member) == "cast", f"no cast member {member} in the table"
obj = bpy.data.objects[member]
pivot = pivots.get(member, [0, 0, 0])
for f in frames:
    scene.frame_set(f)
    w = rows[(f, member)]
    x, y, z = (float(w[2]) + pivot[0], float(w[3]) + pivot[1], float(w[4]) + pivot[2])
    got = obj.matrix_world.translation
    want = (x, z, y)  # y up becomes Blender's z up; Controller's z (negated by glTF) is its y
    for g, e in zip(got, want):
        assert abs(g - e) < 1e-4, f"{member} at frame {f}: Blender {tuple(got)}, table {want}"
    print(f"{member} frame {f}: {tuple(round(v, 6) for v in got)} = table {want}")

cam = bpy.data.objects[camera].data
zoom = float(rows[(first, camera)][7])
aspect = field[1] / field[0]
yfov = 2 * math.atan(math.tan(math.radians(zoom) / 2) / aspect)
lens = cam.sensor_height / 2 / math.tan(yfov / 2)
assert abs(cam.angle_y - yfov) < 1e-5, f"camera angle {cam.angle_y}, table {yfov}"
assert abs(cam.lens - lens) < 1e-3, f"camera lens {cam.lens} mm, table {lens} mm"
print(f"{camera}: lens {cam.lens:.4f} mm (vertical fov {math.degrees(yfov):.4f} degrees from {zoom} across)")

action = obj.animation_data.action
start, end = action.frame_range
assert round(start) == first and round(end) == last, f"frame range {start}..{end}, table {first}..{last}"
print(f"frames {start:.0f}..{end:.0f}; {nodes} nodes")

# The README's picture of an exported scene in Blender: imports a glTF written by
# `ctl export`, looks through one of its cameras at one frame and renders with Blender's
# own Cycles (docs/export.md).
#   ctl export examples/hit-the-show/room.ctl -o out/room.gltf
#   blender -b --python scripts/blender-shot.py -- out/room.gltf wide 100 docs/images/blender-room.png
# glTF lights fall off with the square of the distance and Controller's do not, and glTF
# has no ambient light: imported raw, a point or spot light of intensity I becomes
# 4π² I d² W (d its distance to the scene's centre: Controller's irradiance I there, with
# Blender's diffuse 1/π), a sun π I W/m², and a dim world light stands in for the
# ambient, so the picture is lit about as ctl's; everything else is as imported.
import math
import sys

import numpy

numpy.bool = bool  # Blender 3.4's importer and numpy 1.24 (FACTS.md)

import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402

gltf, camera, frame, out = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 25
bpy.ops.import_scene.gltf(filepath=gltf, convert_lighting_mode="RAW")
scene.camera = bpy.data.objects[camera]
scene.frame_set(int(frame))
centre = Vector((0, 0, 1))
for obj in bpy.data.objects:
    if obj.type == "LIGHT" and obj.data.type in ("POINT", "SPOT"):
        d2 = (obj.matrix_world.translation - centre).length_squared
        obj.data.energy *= 4 * math.pi ** 2 * d2
        obj.data.shadow_soft_size = 0
    elif obj.type == "LIGHT" and obj.data.type == "SUN":
        obj.data.energy *= math.pi
world = bpy.data.worlds.new("ambient")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs[1].default_value = 0.1
scene.world = world
scene.render.engine = "CYCLES"
scene.cycles.samples = 16
scene.cycles.device = "CPU"
scene.cycles.use_denoising = False
scene.render.resolution_x = 384
scene.render.resolution_y = 276
scene.render.resolution_percentage = 100
scene.render.filepath = out
bpy.ops.render.render(write_still=True)

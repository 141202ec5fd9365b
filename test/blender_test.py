# SPDX-License-Identifier: GPL-3.0-or-later
"""The Blender add-on in a real Blender, without a display (run by blender_test.sh):

  blender -b --factory-startup --python blender_test.py -- ADDON_ZIP MESH.obj TOOL_LABELS.seg PICTURE.png

Installs the add-on from its zip as Blender's preferences do, imports the OBJ, runs
Object > Segment into Parts at its defaults, and checks the face attribute `part` against the
tool's labels for the same faces; then one material per part, the parts separated into objects,
a cube of quads as one part, an error reported (not a crash) on a mesh without volume, and a
Workbench picture of the parts."""
import sys
import traceback

import bpy
import numpy as np

args = sys.argv[sys.argv.index("--") + 1 :]
addon_zip, obj_path, seg_path, picture = args


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def main():
    bpy.ops.preferences.addon_install(filepath=addon_zip, overwrite=True)
    bpy.ops.preferences.addon_enable(module="poisson_segmentation_addon")
    # The factory scene's cube, camera and light out of the way.
    bpy.ops.object.select_all(action="SELECT")
    bpy.ops.object.delete()

    # OBJ's axes as they are (no Y-up conversion): the tool read the same coordinates.
    bpy.ops.wm.obj_import(filepath=obj_path, forward_axis="Y", up_axis="Z")
    obj = bpy.context.selected_objects[0]
    bpy.context.view_layer.objects.active = obj
    expected = np.loadtxt(seg_path, dtype=np.int64)
    check(len(obj.data.polygons) == len(expected), f"{len(obj.data.polygons)} faces imported, {len(expected)} labels")

    check(bpy.ops.object.poisson_segment() == {"FINISHED"}, "the operator did not finish")
    part = np.empty(len(obj.data.polygons), dtype=np.int32)
    obj.data.attributes["part"].data.foreach_get("value", part)
    check(np.array_equal(part, expected), f"the attribute differs from the tool's labels on {np.sum(part != expected)} faces")
    parts = int(expected.max()) + 1
    check(len(obj.data.materials) == parts, f"{len(obj.data.materials)} materials for {parts} parts")
    index = np.empty(len(obj.data.polygons), dtype=np.int32)
    obj.data.polygons.foreach_get("material_index", index)
    check(np.array_equal(index, expected), "a face's material is not its part's")
    print(f"blender_test: {obj.name}: {len(part)} faces, {parts} parts, the tool's labels")

    # The picture: the parts in their materials' colours, Workbench.
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.color_type = "MATERIAL"
    scene.display.shading.light = "STUDIO"
    scene.render.resolution_x, scene.render.resolution_y = 800, 600
    scene.render.film_transparent = True
    # CGAL's meshes are Y-up: stood up on Blender's Z for the picture (after the comparison).
    obj.rotation_euler = (np.pi / 2, 0, 0)
    bpy.context.view_layer.update()
    corners = np.array([obj.matrix_world @ v.co for v in obj.data.vertices])
    centre, size = (corners.min(0) + corners.max(0)) / 2, np.linalg.norm(corners.max(0) - corners.min(0))
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    scene.camera = camera
    direction = np.array([0.3, 1.0, 0.35])  # its left side, a little from above
    camera.location = centre + 1.5 * size * direction / np.linalg.norm(direction)
    look = camera.location - __import__("mathutils").Vector(centre)
    camera.rotation_euler = look.to_track_quat("Z", "Y").to_euler()
    scene.render.filepath = picture
    bpy.ops.render.render(write_still=True)
    print(f"blender_test: wrote {picture}")

    # Separated: one object per part, the faces all kept.
    faces = len(obj.data.polygons)
    before = set(bpy.data.objects)
    check(bpy.ops.object.poisson_segment(separate=True) == {"FINISHED"}, "separating did not finish")
    pieces = [o for o in bpy.data.objects if o.type == "MESH" and (o is obj or o not in before)]
    check(len(pieces) == parts, f"{len(pieces)} objects for {parts} parts")
    check(sum(len(o.data.polygons) for o in pieces) == faces, "separating lost faces")

    # Quads (the polygon path): a cube is one part, one label per quad.
    bpy.ops.mesh.primitive_cube_add()
    cube = bpy.context.active_object
    check(bpy.ops.object.poisson_segment() == {"FINISHED"}, "the cube was not segmented")
    labels = np.empty(len(cube.data.polygons), dtype=np.int32)
    cube.data.attributes["part"].data.foreach_get("value", labels)
    check(len(labels) == 6 and not labels.any(), f"the cube's quads got {labels}")

    # A mesh without volume: the library's message as an error report, Blender still running.
    bpy.ops.mesh.primitive_plane_add()
    try:
        result = bpy.ops.object.poisson_segment()
    except RuntimeError as e:  # an operator's error report is an exception in background mode
        check("encloses no volume" in str(e), f"not the module's message: {e}")
        print(f"blender_test: a plane: {str(e).strip()}")
    else:
        raise AssertionError(f"a plane was segmented: {result}")


try:
    main()
except Exception:
    traceback.print_exc()
    sys.exit(1)
sys.exit(0)

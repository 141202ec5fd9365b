# SPDX-License-Identifier: GPL-3.0-or-later
"""Blender add-on: Object > Segment into Parts, by the Poisson equation (CGAL_ext).

Splits the active mesh object into parts (a torso and its limbs): an integer face attribute
`part`, one material per part, and optionally one object per part. The computation is the
Python package `poisson_segmentation` of this project, bundled in the add-on's zip (built for the
Python 3.11 of Debian's Blender 3.4) or installed where Blender's Python finds it."""

bl_info = {
    "name": "Poisson shape segmentation",
    "author": "CGAL_ext",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D Viewport > Object > Segment into Parts",
    "description": "Split a mesh into meaningful parts (Pan, Chen and Liu 2009)",
    "category": "Mesh",
}

import bpy
import numpy as np

try:  # the module bundled in the add-on's zip, else one on Blender's Python path
    from . import poisson_segmentation as ps
except ImportError:
    try:
        import poisson_segmentation as ps
    except ImportError:
        ps = None

# The library's defaults, shown in the operator's panel (without the module the operator only
# reports that it is missing, so the placeholders are never used).
_DEFAULTS = ps.defaults() if ps else {"voxel_resolution": 16, "exit_threshold": 0.0, "max_depth": 1, "threads": 0}


def srgb_to_linear(c):
    """Blender's colours are linear, the tool's (a PLY's bytes) sRGB: the same colour on screen."""
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def mesh_arrays(obj):
    """World-space vertices (n, 3) and the faces (triangles as an array, else a list of polygons)."""
    mesh = obj.data
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float64)
    mesh.vertices.foreach_get("co", co)
    co = co.reshape(-1, 3)
    m = np.array(obj.matrix_world, dtype=np.float64)
    vertices = co @ m[:3, :3].T + m[:3, 3]  # the shape as it is seen, its scale and shear included
    sizes = np.empty(len(mesh.polygons), dtype=np.int64)
    mesh.polygons.foreach_get("loop_total", sizes)
    loops = np.empty(len(mesh.loops), dtype=np.int64)
    mesh.loops.foreach_get("vertex_index", loops)
    if len(sizes) and np.all(sizes == 3):
        return vertices, loops.reshape(-1, 3)
    starts = np.empty(len(mesh.polygons), dtype=np.int64)
    mesh.polygons.foreach_get("loop_start", starts)
    return vertices, [loops[s : s + k] for s, k in zip(starts, sizes)]


def write_parts(obj, labels):
    """The `part` face attribute and one material per part."""
    mesh = obj.data
    if "part" in mesh.attributes:
        mesh.attributes.remove(mesh.attributes["part"])
    mesh.attributes.new("part", "INT", "FACE").data.foreach_set("value", labels.astype(np.int32))
    mesh.materials.clear()
    for label in range(int(labels.max()) + 1):
        name = f"{obj.name}.part_{label}"
        material = bpy.data.materials.get(name) or bpy.data.materials.new(name)
        material.diffuse_color = (*(srgb_to_linear(c / 255) for c in ps.part_colour(label)), 1.0)
        mesh.materials.append(material)
    mesh.polygons.foreach_set("material_index", labels.astype(np.int32))
    mesh.update()


class OBJECT_OT_poisson_segment(bpy.types.Operator):
    """Split the active mesh into parts by the Poisson equation: a face attribute `part` and a material per part"""

    bl_idname = "object.poisson_segment"
    bl_label = "Segment into Parts"
    bl_options = {"REGISTER", "UNDO"}

    max_depth: bpy.props.IntProperty(
        name="Depth", description="Levels of parts: 1 cuts the limbs off the body, 2 also cuts each part again",
        default=_DEFAULTS["max_depth"], min=1, max=6)
    voxel_resolution: bpy.props.IntProperty(
        name="Resolution", description="Voxels along the longest side of the bounding box",
        default=_DEFAULTS["voxel_resolution"], min=16, max=256)
    exit_threshold: bpy.props.FloatProperty(
        name="Exit threshold", description="How different a branch's signature must be to cut it off (higher: fewer parts)",
        default=_DEFAULTS["exit_threshold"], min=0.0, max=1.0)
    threads: bpy.props.IntProperty(
        name="Threads", description="Threads to compute with (0: every core)", default=_DEFAULTS["threads"], min=0, max=256)
    separate: bpy.props.BoolProperty(
        name="Separate parts", description="Make each part an object of its own", default=False)

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "MESH" and context.mode == "OBJECT"

    def execute(self, context):
        if ps is None:
            self.report({"ERROR"}, "the poisson_segmentation module is missing: install the add-on's zip built "
                                   "with the package, or the package's Python module")
            return {"CANCELLED"}
        obj = context.active_object
        if len(obj.data.polygons) == 0:
            self.report({"ERROR"}, f"{obj.name} has no faces")
            return {"CANCELLED"}
        vertices, faces = mesh_arrays(obj)
        try:
            labels = ps.segment(vertices, faces, max_depth=self.max_depth, voxel_resolution=self.voxel_resolution,
                                exit_threshold=self.exit_threshold, threads=self.threads)
        except (ValueError, TypeError, MemoryError) as e:
            self.report({"ERROR"}, f"{obj.name}: {e}")
            return {"CANCELLED"}
        write_parts(obj, labels)
        parts = int(labels.max()) + 1
        if self.separate and parts > 1:
            bpy.ops.object.select_all(action="DESELECT")
            obj.select_set(True)
            context.view_layer.objects.active = obj
            bpy.ops.object.mode_set(mode="EDIT")
            bpy.ops.mesh.select_all(action="SELECT")
            bpy.ops.mesh.separate(type="MATERIAL")
            bpy.ops.object.mode_set(mode="OBJECT")
        self.report({"INFO"}, f"{obj.name}: {parts} parts")
        return {"FINISHED"}


def menu_entry(self, context):
    self.layout.operator(OBJECT_OT_poisson_segment.bl_idname)


def register():
    bpy.utils.register_class(OBJECT_OT_poisson_segment)
    bpy.types.VIEW3D_MT_object.append(menu_entry)


def unregister():
    bpy.types.VIEW3D_MT_object.remove(menu_entry)
    bpy.utils.unregister_class(OBJECT_OT_poisson_segment)

# drape_blender.py: sew and drape an unseam garment in Blender's cloth simulator.
#
# Written by `unseam drape --blender` (crates/drape/src/blender.rs fills in DATA below; the
# template is crates/drape/assets/drape_blender.py). Run it from anywhere:
#
#     blender -b --factory-startup --python-exit-code 1 --python drape_blender.py
#
# It builds ONE mesh object `garment` from every piece (3D start positions, triangles, UVs, one
# material per piece textured with its print), adds every seam vertex pair as a loose edge and
# turns on the cloth modifier's sewing springs, which pull each loose edge to length zero. The
# rest lengths come from the flat pieces as cut (shape key `flat`, the cloth's rest shape), so
# nothing stretches when the start positions are not flat. The body proxy `body_proxy` (tapered
# capsules, the same figure as the built-in solver) and a floor are collision objects. After
# DATA["frames"] frames the settled garment is frozen into `garment_draped`, the scene is saved as
# drape_blender.blend and rendered (Cycles, CPU) to drape_blender.png, both next to this script.
# Texture paths in DATA are relative to this script's folder.
#
# Without Blender, `python3 drape_blender.py --check` prints the counts of the mesh it would
# build (vertices, faces, seam edges, UV loops, materials) as JSON and exits; the unseam tests
# use that.
#
# Coordinates: unseam/glTF have y up and the body facing +z; Blender has z up, so a point
# (x, y, z) becomes (x, -z, y), as Blender's glTF importer does (the body faces -y, towards the
# default front view). UVs: glTF v runs down from the image's top, Blender's up from its bottom.
#
# Needs Blender 3.0 or newer (bmesh.ops radius arguments; Cycles CPU).

import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = json.loads(r'''__UNSEAM_DATA__''')


def to_blender(p):
    """A point in unseam's frame (metres, y up, body facing +z) in Blender's (z up)."""
    return (p[0], -p[2], p[1])


def garment_arrays(data):
    """Vertices (Blender frame), flat rest vertices, seam edges, triangles, per-loop UVs and
    per-face material indices of the one garment mesh, pieces in order."""
    verts, rest, faces, loop_uvs, face_material = [], [], [], [], []
    base = []
    for k, piece in enumerate(data["pieces"]):
        n = len(piece["position"])
        if len(piece["rest"]) != n or len(piece["uv"]) != n:
            raise ValueError("piece %s: position, rest and uv lengths differ" % piece["name"])
        base.append(len(verts))
        verts.extend(to_blender(p) for p in piece["position"])
        # The flat piece in the x-z plane (mm -> m); only its edge lengths matter.
        rest.extend((x * 1e-3, 0.0, y * 1e-3) for x, y in piece["rest"])
        for tri in piece["triangles"]:
            if any(i < 0 or i >= n for i in tri):
                raise ValueError("piece %s: triangle %s out of range" % (piece["name"], tri))
            faces.append(tuple(base[k] + i for i in tri))
            for i in tri:
                u, v = piece["uv"][i]
                loop_uvs.extend((u, 1.0 - v))
            face_material.append(k)
    edges = []
    for pa, va, pb, vb in data["seams"]:
        edges.append((base[pa] + va, base[pb] + vb))
    return verts, rest, edges, faces, loop_uvs, face_material


def check():
    verts, rest, edges, faces, loop_uvs, face_material = garment_arrays(DATA)
    print(json.dumps({
        "vertices": len(verts),
        "rest_vertices": len(rest),
        "seam_edges": len(edges),
        "faces": len(faces),
        "uv_loops": len(loop_uvs) // 2,
        "materials": len(set(face_material)),
        "frames": DATA["frames"],
    }, sort_keys=True))


def material(bpy, piece):
    mat = bpy.data.materials.new(piece["name"])
    mat.use_nodes = True
    mat.use_backface_culling = False
    nodes = mat.node_tree.nodes
    bsdf = nodes.get("Principled BSDF")
    if bsdf is not None:
        bsdf.inputs["Roughness"].default_value = 1.0
    path = os.path.join(HERE, piece["texture"])
    if not os.path.isfile(path):
        print("drape_blender: %s: no texture %s, using grey" % (piece["name"], path))
        if bsdf is not None:
            bsdf.inputs["Base Color"].default_value = (0.6, 0.6, 0.6, 1.0)
        return mat
    tex = nodes.new("ShaderNodeTexImage")
    tex.image = bpy.data.images.load(path, check_existing=True)
    tex.extension = "EXTEND"
    if bsdf is not None:
        mat.node_tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
    return mat


def build_garment(bpy):
    verts, rest, edges, faces, loop_uvs, face_material = garment_arrays(DATA)
    mesh = bpy.data.meshes.new("garment")
    mesh.from_pydata(verts, edges, faces)
    mesh.update(calc_edges=True)
    uv = mesh.uv_layers.new(name="UVMap")
    uv.data.foreach_set("uv", loop_uvs)
    for piece in DATA["pieces"]:
        mesh.materials.append(material(bpy, piece))
    mesh.polygons.foreach_set("material_index", face_material)
    if hasattr(mesh, "shade_smooth"):
        mesh.shade_smooth()
    else:
        mesh.polygons.foreach_set("use_smooth", [True] * len(faces))
    obj = bpy.data.objects.new("garment", mesh)
    bpy.context.scene.collection.objects.link(obj)
    # Rest shape: the flat pieces as cut.
    obj.shape_key_add(name="start", from_mix=False)
    flat = obj.shape_key_add(name="flat", from_mix=False)
    flat.data.foreach_set("co", [c for p in rest for c in p])
    flat.value = 0.0
    cloth = obj.modifiers.new("Cloth", "CLOTH")
    s = cloth.settings
    c = DATA["cloth"]
    s.quality = c["quality"]
    s.mass = c["mass_kg"]
    s.air_damping = c["air_damping"]
    s.tension_stiffness = c["tension_stiffness"]
    s.compression_stiffness = c["compression_stiffness"]
    s.shear_stiffness = c["shear_stiffness"]
    s.bending_stiffness = c["bending_stiffness"]
    s.tension_damping = c["tension_damping"]
    s.compression_damping = c["compression_damping"]
    s.shear_damping = c["shear_damping"]
    s.bending_damping = c["bending_damping"]
    s.use_sewing_springs = True
    s.sewing_force_max = c["sewing_force_max"]
    s.shrink_min = c["shrink_min"]
    s.rest_shape_key = flat
    cs = cloth.collision_settings
    cs.use_collision = True
    cs.collision_quality = c["collision_quality"]
    cs.distance_min = c["collision_distance_m"]
    cs.use_self_collision = True
    cs.self_distance_min = c["self_distance_m"]
    cloth.point_cache.frame_start = 1
    cloth.point_cache.frame_end = DATA["frames"]
    return obj


def build_body(bpy):
    import bmesh
    from mathutils import Matrix, Vector

    bm = bmesh.new()
    seg = DATA["body"]["segments"]
    for cap in DATA["body"]["capsules"]:
        a = Vector(to_blender(cap["a"]))
        b = Vector(to_blender(cap["b"]))
        axis = b - a
        if axis.length > 1e-9:
            turn = Vector((0.0, 0.0, 1.0)).rotation_difference(axis.normalized()).to_matrix()
            m = Matrix.Translation((a + b) / 2.0) @ turn.to_4x4()
            bmesh.ops.create_cone(bm, cap_ends=True, segments=seg, radius1=cap["ra"],
                                  radius2=cap["rb"], depth=axis.length, matrix=m)
            ends = ((a, cap["ra"]), (b, cap["rb"]))
        else:
            ends = ((a, max(cap["ra"], cap["rb"])),)  # a sphere (the head)
        for centre, r in ends:
            bmesh.ops.create_uvsphere(bm, u_segments=seg, v_segments=seg // 2, radius=r,
                                      matrix=Matrix.Translation(centre))
    mesh = bpy.data.meshes.new("body_proxy")
    bm.to_mesh(mesh)
    bm.free()
    body = bpy.data.objects.new("body_proxy", mesh)
    bpy.context.scene.collection.objects.link(body)
    floor_z = DATA["body"]["floor_y"]
    h = DATA["body"]["floor_half_size_m"]
    fm = bpy.data.meshes.new("floor")
    fm.from_pydata([(-h, -h, floor_z), (h, -h, floor_z), (h, h, floor_z), (-h, h, floor_z)], [],
                   [(0, 1, 2, 3)])
    floor = bpy.data.objects.new("floor", fm)
    bpy.context.scene.collection.objects.link(floor)
    for ob in (body, floor):
        ob.modifiers.new("Collision", "COLLISION")
        ob.collision.thickness_outer = DATA["body"]["skin_m"]
        ob.collision.cloth_friction = DATA["body"]["cloth_friction"]
    grey = bpy.data.materials.new("body_proxy")
    grey.diffuse_color = (0.55, 0.55, 0.58, 1.0)
    grey.use_nodes = True
    bsdf = grey.node_tree.nodes.get("Principled BSDF")
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = (0.55, 0.55, 0.58, 1.0)
    body.data.materials.append(grey)
    floor.data.materials.append(grey)
    return body


def frame_camera(bpy, obj, width_px, height_px):
    from mathutils import Vector

    corners = [obj.matrix_world @ Vector(c) for c in obj.bound_box]
    lo = Vector((min(c.x for c in corners), min(c.y for c in corners), min(c.z for c in corners)))
    hi = Vector((max(c.x for c in corners), max(c.y for c in corners), max(c.z for c in corners)))
    centre = (lo + hi) / 2.0
    radius = max((hi - lo).length / 2.0, 0.05)
    cam_data = bpy.data.cameras.new("camera")
    cam_data.lens = 50.0
    # Sensor fit AUTO: the sensor width spans the longer side of the image.
    aspect = min(width_px, height_px) / max(width_px, height_px)
    half = math.atan(cam_data.sensor_width / 2.0 / cam_data.lens * aspect)
    distance = 1.1 * radius / math.sin(half)
    direction = Vector((0.3, -1.0, 0.2)).normalized()
    cam = bpy.data.objects.new("camera", cam_data)
    cam.location = centre + direction * distance
    cam.rotation_euler = (-direction).to_track_quat("-Z", "Y").to_euler()
    cam_data.clip_start = distance / 100.0
    cam_data.clip_end = distance * 100.0
    bpy.context.scene.collection.objects.link(cam)
    bpy.context.scene.camera = cam
    sun_data = bpy.data.lights.new("sun", "SUN")
    sun_data.energy = 3.0
    sun = bpy.data.objects.new("sun", sun_data)
    sun.rotation_euler = (math.radians(50.0), 0.0, math.radians(20.0))
    bpy.context.scene.collection.objects.link(sun)


def main(bpy):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.frame_start = 1
    scene.frame_end = DATA["frames"]
    garment = build_garment(bpy)
    build_body(bpy)
    for frame in range(1, DATA["frames"] + 1):
        scene.frame_set(frame)
        if frame % 10 == 0:
            print("drape_blender: frame %d of %d" % (frame, DATA["frames"]))
    # Freeze the settled cloth as its own object; the simulated one stays for re-runs.
    depsgraph = bpy.context.evaluated_depsgraph_get()
    settled = bpy.data.meshes.new_from_object(garment.evaluated_get(depsgraph))
    settled.name = "garment_draped"
    draped = bpy.data.objects.new("garment_draped", settled)
    scene.collection.objects.link(draped)
    garment.hide_render = True
    garment.hide_viewport = True
    render = DATA["render"]
    frame_camera(bpy, draped, render["width_px"], render["height_px"])
    world = bpy.data.worlds.new("world")
    world.use_nodes = True
    background = world.node_tree.nodes.get("Background")
    if background is not None:
        background.inputs["Color"].default_value = (0.8, 0.8, 0.8, 1.0)
        background.inputs["Strength"].default_value = 0.6
    scene.world = world
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = render["samples"]
    scene.render.resolution_x = render["width_px"]
    scene.render.resolution_y = render["height_px"]
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "PNG"
    blend = os.path.join(HERE, "drape_blender.blend")
    bpy.ops.wm.save_as_mainfile(filepath=blend, check_existing=False)
    # Render to a temporary name, then rename: a reader never sees half a PNG.
    tmp = os.path.join(HERE, "drape_blender.png.tmp-render")
    scene.render.use_file_extension = False
    scene.render.filepath = tmp
    bpy.ops.render.render(write_still=True)
    os.replace(tmp, os.path.join(HERE, "drape_blender.png"))
    print("drape_blender: wrote %s and drape_blender.png" % blend)


if __name__ == "__main__":
    try:
        import bpy
    except ImportError:
        if "--check" in sys.argv:
            check()
            sys.exit(0)
        sys.exit("drape_blender.py needs Blender: blender -b --python %s" % os.path.abspath(__file__))
    main(bpy)

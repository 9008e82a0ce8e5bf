# Run by scripts/check-blender.sh inside Blender: imports a Salto BVH export, checks that Blender poses every joint
# where an independent forward kinematics of the file (channels composed in the listed order) puts it, and exports
# the animation again with Blender's own writer (z up) for tests/fixtures.
import bpy, builtins, math
_open = builtins.open
builtins.open = lambda f, mode="r", *a, **k: _open(f, mode.replace("U", ""), *a, **k)
from mathutils import Matrix, Vector, Euler
import sys
ARGS = sys.argv[sys.argv.index("--") + 1:]
PATH, OUT = ARGS[0], ARGS[1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_anim.bvh(filepath=PATH, axis_forward="-Z", axis_up="Y", global_scale=0.01, rotate_mode="NATIVE", update_scene_fps=True, update_scene_duration=True)
arm = [o for o in bpy.data.objects if o.type == "ARMATURE"][0]
# Independent forward kinematics of the file: R = product of the channel rotations in listed order.
lines = _open(PATH).read().split("\n")
joints, stack, values = [], [], []
i = 0
while i < len(lines):
    w = lines[i].split()
    if w and w[0] in ("ROOT", "JOINT"):
        joints.append({"name": w[1], "parent": stack[-1] if stack else None})
        stack.append(len(joints) - 1)
    elif w and w[0] == "End":
        i += 4; continue
    elif w and w[0] == "OFFSET":
        joints[stack[-1]]["offset"] = Vector([float(x) for x in w[1:4]])
    elif w and w[0] == "CHANNELS":
        joints[stack[-1]]["channels"] = w[2:]
    elif w and w[0] == "}":
        stack.pop()
    elif w and w[0] == "MOTION":
        values = [[float(x) for x in l.split()] for l in lines[i + 3:] if l.strip()]
        break
    i += 1
def fk(row):
    out, at = [], 0
    for j in joints:
        vals = row[at:at + len(j["channels"])]; at += len(j["channels"])
        R = Matrix.Identity(3); t = j["offset"].copy()
        for c, v in zip(j["channels"], vals):
            if c.endswith("rotation"):
                R = R @ Matrix.Rotation(math.radians(v), 3, c[0])
            else:
                t["XYZ".index(c[0])] += v
        if j["parent"] is None:
            out.append((R, t))
        else:
            PR, Pt = out[j["parent"]]
            out.append((PR @ R, Pt + PR @ t))
    return out
worst = 0.0
for f in (0, 15, 30, 45, len(values) - 1):
    bpy.context.scene.frame_set(f + 1)
    ours = fk(values[f])
    for k, j in enumerate(joints):
        p = ours[k][1] * 0.01
        expected = Vector((p.x, -p.z, p.y))  # BVH y-up to Blender z-up
        got = (arm.matrix_world @ arm.pose.bones[j["name"]].matrix).translation
        worst = max(worst, (got - expected).length)
print("FRAMES", len(values), "WORST_JOINT_POSITION_ERROR_M", worst)
scene = bpy.context.scene
bpy.ops.export_anim.bvh(filepath=OUT, frame_start=1, frame_end=len(values), global_scale=100.0, rotate_mode="NATIVE", root_transform_only=False)
print("EXPORTED")

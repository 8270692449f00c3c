"""Writes data/fbx/walk01_pivots_ascii.fbx: an ASCII FBX 7.4 written for orient from walk01.bvh.

    /usr/bin/python3 data/fbx/make_ascii_fbx.py      (Debian's python3 with python3-numpy, -scipy)

Blender 3.4 writes binary FBX only, and no pivots; this file has what Maya, MotionBuilder and 3ds
Max exports have and Blender's do not, each put in so that the world motion stays the BVH's:
- every joint has a PreRotation, every third a PostRotation, and the joints cycle through all six
  FBX rotation orders (Lcl Rotation keys are Euler angles in the joint's own order);
- two joints have a RotationOffset and a RotationPivot (their Lcl Translation is then animated);
- the scene is Z-up (UpAxis 2, FrontAxis -Y, 3ds Max's axes), in centimetres (UnitScaleFactor 1:
  the BVH's unit);
- two takes: "Walk", frames 0-59 with every third frame left out after frame 30 (key times not
  evenly spaced, as a hand-keyed or simplified file has them), and "WalkEnd", frames 60-100;
- a one-triangle-per-joint mesh skinned to every joint, whose clusters hold the bind pose (the
  BVH's rest pose), while the models' own transforms hold the pose of frame 10 (as exporters
  write the current pose): a reader must take the rest from the bind pose.
The numbers are printed to 9 significant digits, a float's full precision (FBX key values are
floats).
"""
import os

import numpy as np
from scipy.spatial.transform import Rotation

HERE = os.path.dirname(os.path.abspath(__file__))
BVH = os.path.join(os.path.dirname(HERE), "bvh", "walk01.bvh")
OUT = os.path.join(HERE, "walk01_pivots_ascii.fbx")
TICKS = 46186158000  # FBX time units per second


def read_bvh(path):
    """Joints (name, parent, offset, channels) and the motion rows of a BVH file."""
    tokens = open(path).read().split()
    joints, stack, i = [], [], 0
    while tokens[i] != "MOTION":
        t = tokens[i]
        if t in ("ROOT", "JOINT"):
            joints.append({"name": tokens[i + 1], "parent": stack[-1] if stack else -1, "channels": []})
            i += 2
        elif t == "End":  # End Site: skip its block
            i = tokens.index("}", i) + 1
        elif t == "{":
            stack.append(len(joints) - 1)
            i += 1
        elif t == "}":
            stack.pop()
            i += 1
        elif t == "OFFSET":
            joints[-1]["offset"] = np.array([float(x) for x in tokens[i + 1:i + 4]])
            i += 4
        elif t == "CHANNELS":
            n = int(tokens[i + 1])
            joints[-1]["channels"] = tokens[i + 2:i + 2 + n]
            i += 2 + n
        else:
            i += 1
    frames = int(tokens[i + 2])
    frame_time = float(tokens[i + 5])
    values = np.array([float(x) for x in tokens[i + 6:]]).reshape(frames, -1)
    return joints, frame_time, values


def local_motion(joints, values):
    """Per joint and frame: the local rotation (scipy Rotation) and translation."""
    col = 0
    for j in joints:
        n = len(j["channels"])
        block = values[:, col:col + n]
        col += n
        pos = np.tile(j["offset"], (len(values), 1))
        axes, angles = "", []
        for k, c in enumerate(j["channels"]):
            if c.endswith("position"):
                pos[:, "XYZ".index(c[0])] = block[:, k]  # a position channel replaces the OFFSET
            else:
                axes += c[0]
                angles.append(block[:, k])
        j["rot"] = Rotation.from_euler(axes, np.stack(angles, axis=1), degrees=True)  # intrinsic, channel order
        j["pos"] = pos


# FBX rotation orders: enum value → the extrinsic sequence (eEulerXYZ: X first, then Y, then Z).
ORDERS = ["xyz", "xzy", "yzx", "yxz", "zxy", "zyx"]


def fbx_euler(rotation, order):
    """Euler angles (x, y, z) in degrees for FBX order `order` (an index of ORDERS)."""
    seq = ORDERS[order]
    a = rotation.as_euler(seq, degrees=True)
    out = np.zeros(a.shape)
    for k, axis in enumerate(seq):
        out[..., "xyz".index(axis)] = a[..., k]
    return out


def num(x):
    return "%.9g" % x


def vec(v):
    return ",".join(num(x) for x in v)


def matrix(rot, pos):
    """A 4×4 FBX matrix (column vectors, stored with the translation last)."""
    m = np.eye(4)
    m[:3, :3] = rot.as_matrix()
    m[:3, 3] = pos
    return ",".join(num(x) for x in m.T.reshape(-1))


def main():
    joints, frame_time, values = read_bvh(BVH)
    local_motion(joints, values)
    nframes = len(values)
    up = Rotation.from_euler("x", 90, degrees=True)  # Y-up → Z-up: the file's axes
    takes = [("Walk", [f for f in range(60) if f <= 30 or f % 3 != 0]), ("WalkEnd", list(range(60, nframes)))]
    pose_frame = 10  # the models' own transforms: the pose of this frame

    for index, j in enumerate(joints):
        j["order"] = index % 6
        j["pre"] = Rotation.from_euler("xyz", [(37 * index) % 61 - 30, (23 * index) % 47 - 23, (11 * index) % 29 - 14],
                                       degrees=True)
        j["post"] = (Rotation.from_euler("xyz", [(13 * index) % 31 - 15, 5, (7 * index) % 19 - 9], degrees=True)
                     if index % 3 == 1 else Rotation.identity())
        pivots = index in (2, 9)
        j["roff"] = np.array([1.5, -2.0, 0.75]) if pivots else np.zeros(3)
        j["rp"] = np.array([-0.5, 3.0, 1.25]) if pivots else np.zeros(3)
        rot, pos = j["rot"], j["pos"]
        if j["parent"] < 0:
            rot = up * rot
            pos = up.apply(pos)
        # FBX: local = T · Roff · Rp · Rpre · R · Rpost⁻¹ · Rp⁻¹ (no scaling pivots), so that
        # R = Rpre⁻¹ · Q · Rpost and T = t − Roff − Rp + Q · Rp for the BVH's rotation Q and
        # translation t.
        j["lcl_r"] = fbx_euler(j["pre"].inv() * rot * j["post"], j["order"])
        j["lcl_t"] = pos - j["roff"] - j["rp"] + rot.apply(j["rp"])
        j["world_rest"] = None

    # The bind pose: the BVH's rest pose (zero channels) in the file's axes.
    for j in joints:
        local_t = j["offset"] if j["parent"] >= 0 else j["offset"]
        if j["parent"] < 0:
            j["bind_rot"], j["bind_pos"] = up, up.apply(local_t)
        else:
            p = joints[j["parent"]]
            j["bind_rot"], j["bind_pos"] = p["bind_rot"], p["bind_pos"] + p["bind_rot"].apply(local_t)

    ids = {"model": 100000, "attr": 200000, "stack": 300000, "layer": 310000, "node": 400000, "curve": 500000}
    next_id = dict(ids)

    def new(kind):
        next_id[kind] += 1
        return next_id[kind]

    objects, connections = [], []
    for index, j in enumerate(joints):
        j["id"] = new("model")
        attr = new("attr")
        t = j["lcl_t"][pose_frame]
        r = j["lcl_r"][pose_frame]
        props = [
            'P: "RotationActive", "bool", "", "",1',
            'P: "RotationOrder", "enum", "", "",%d' % j["order"],
            'P: "InheritType", "enum", "", "",1',
            'P: "PreRotation", "Vector3D", "Vector", "",%s' % vec(j["pre"].as_euler("xyz", degrees=True)),
            'P: "Lcl Translation", "Lcl Translation", "", "A",%s' % vec(t),
            'P: "Lcl Rotation", "Lcl Rotation", "", "A",%s' % vec(r),
            'P: "Lcl Scaling", "Lcl Scaling", "", "A",1,1,1',
        ]
        if j["post"].magnitude() > 0:
            props.append('P: "PostRotation", "Vector3D", "Vector", "",%s' % vec(j["post"].as_euler("xyz", degrees=True)))
        if j["roff"].any():
            props.append('P: "RotationOffset", "Vector3D", "Vector", "",%s' % vec(j["roff"]))
            props.append('P: "RotationPivot", "Vector3D", "Vector", "",%s' % vec(j["rp"]))
        objects.append('\tNodeAttribute: %d, "NodeAttribute::%s", "LimbNode" {\n\t\tTypeFlags: "Skeleton"\n\t}'
                       % (attr, j["name"]))
        objects.append('\tModel: %d, "Model::%s", "LimbNode" {\n\t\tVersion: 232\n\t\tProperties70:  {\n%s\n\t\t}\n'
                       '\t\tShading: Y\n\t\tCulling: "CullingOff"\n\t}'
                       % (j["id"], j["name"], "\n".join("\t\t\t" + p for p in props)))
        connections.append('\tC: "OO",%d,%d' % (attr, j["id"]))
        parent = joints[j["parent"]]["id"] if j["parent"] >= 0 else 0
        connections.append('\tC: "OO",%d,%d' % (j["id"], parent))

    # The skinned mesh: one triangle per joint, its three vertices bound to that joint.
    geometry, mesh, skin = new("model"), new("model"), new("model")
    n = len(joints)
    verts = ",".join(vec(j["bind_pos"] + d) for j in joints for d in ([0, 0, 0], [1, 0, 0], [0, 1, 0]))
    polys = ",".join("%d,%d,%d" % (3 * k, 3 * k + 1, -(3 * k + 2) - 1) for k in range(n))
    objects.append('\tGeometry: %d, "Geometry::Triangles", "Mesh" {\n\t\tVertices: *%d {\n\t\t\ta: %s\n\t\t}\n'
                   '\t\tPolygonVertexIndex: *%d {\n\t\t\ta: %s\n\t\t}\n\t\tGeometryVersion: 124\n\t}'
                   % (geometry, 9 * n, verts, 3 * n, polys))
    objects.append('\tModel: %d, "Model::Triangles", "Mesh" {\n\t\tVersion: 232\n\t\tProperties70:  {\n\t\t}\n\t}'
                   % mesh)
    objects.append('\tDeformer: %d, "Deformer::Skin", "Skin" {\n\t\tVersion: 101\n\t\tLink_DeformAcuracy: 50\n\t}' % skin)
    connections += ['\tC: "OO",%d,%d' % (geometry, mesh), '\tC: "OO",%d,0' % mesh, '\tC: "OO",%d,%d' % (skin, geometry)]
    # As exporters write them: TransformLink the bone's world transform at binding, Transform the
    # mesh's (here the identity) relative to the bone, TransformLink⁻¹ · mesh.
    for k, j in enumerate(joints):
        inverse_rot = j["bind_rot"].inv()
        cluster = new("model")
        objects.append('\tDeformer: %d, "SubDeformer::Cluster %s", "Cluster" {\n\t\tVersion: 100\n'
                       '\t\tIndexes: *3 {\n\t\t\ta: %d,%d,%d\n\t\t}\n\t\tWeights: *3 {\n\t\t\ta: 1,1,1\n\t\t}\n'
                       '\t\tTransform: *16 {\n\t\t\ta: %s\n\t\t}\n\t\tTransformLink: *16 {\n\t\t\ta: %s\n\t\t}\n\t}'
                       % (cluster, j["name"], 3 * k, 3 * k + 1, 3 * k + 2,
                          matrix(inverse_rot, -inverse_rot.apply(j["bind_pos"])), matrix(j["bind_rot"], j["bind_pos"])))
        connections += ['\tC: "OO",%d,%d' % (cluster, skin), '\tC: "OO",%d,%d' % (j["id"], cluster)]

    for name, frames in takes:
        stack, layer = new("stack"), new("layer")
        start, stop = frames[0], frames[-1]
        ticks = [round((f - start) * frame_time * TICKS) for f in frames]
        objects.append('\tAnimationStack: %d, "AnimStack::%s", "" {\n\t\tProperties70:  {\n'
                       '\t\t\tP: "LocalStart", "KTime", "Time", "",0\n\t\t\tP: "LocalStop", "KTime", "Time", "",%d\n'
                       '\t\t}\n\t}' % (stack, name, ticks[-1]))
        objects.append('\tAnimationLayer: %d, "AnimLayer::BaseLayer", "" {\n\t}' % layer)
        connections.append('\tC: "OO",%d,%d' % (layer, stack))
        for j in joints:
            channels = [("R", "Lcl Rotation", j["lcl_r"])]
            if j["parent"] < 0 or j["rp"].any():
                channels.append(("T", "Lcl Translation", j["lcl_t"]))
            for short, prop, data in channels:
                node = new("node")
                objects.append('\tAnimationCurveNode: %d, "AnimCurveNode::%s", "" {\n\t\tProperties70:  {\n'
                               '\t\t\tP: "d|X", "Number", "", "A",0\n\t\t\tP: "d|Y", "Number", "", "A",0\n'
                               '\t\t\tP: "d|Z", "Number", "", "A",0\n\t\t}\n\t}' % (node, short))
                connections += ['\tC: "OO",%d,%d' % (node, layer), '\tC: "OP",%d,%d, "%s"' % (node, j["id"], prop)]
                for axis in range(3):
                    curve = new("curve")
                    vals = [data[f][axis] for f in frames]
                    objects.append(
                        '\tAnimationCurve: %d, "AnimCurve::", "" {\n\t\tDefault: 0\n\t\tKeyVer: 4009\n'
                        '\t\tKeyTime: *%d {\n\t\t\ta: %s\n\t\t}\n\t\tKeyValueFloat: *%d {\n\t\t\ta: %s\n\t\t}\n'
                        '\t\tKeyAttrFlags: *1 {\n\t\t\ta: 24836\n\t\t}\n\t\tKeyAttrDataFloat: *4 {\n\t\t\ta: 0,0,0,0\n'
                        '\t\t}\n\t\tKeyAttrRefCount: *1 {\n\t\t\ta: %d\n\t\t}\n\t}'
                        % (curve, len(ticks), ",".join(str(t) for t in ticks), len(vals),
                           ",".join(num(v) for v in vals), len(vals)))
                    connections.append('\tC: "OP",%d,%d, "d|%s"' % (curve, node, "XYZ"[axis]))

    header = """; FBX 7.4.0 project file
; Written for orient by data/fbx/make_ascii_fbx.py from data/bvh/walk01.bvh
; ----------------------------------------------------

FBXHeaderExtension:  {
	FBXHeaderVersion: 1003
	FBXVersion: 7400
	Creator: "orient data/fbx/make_ascii_fbx.py"
}
GlobalSettings:  {
	Version: 1000
	Properties70:  {
		P: "UpAxis", "int", "Integer", "",2
		P: "UpAxisSign", "int", "Integer", "",1
		P: "FrontAxis", "int", "Integer", "",1
		P: "FrontAxisSign", "int", "Integer", "",-1
		P: "CoordAxis", "int", "Integer", "",0
		P: "CoordAxisSign", "int", "Integer", "",1
		P: "OriginalUpAxis", "int", "Integer", "",2
		P: "OriginalUpAxisSign", "int", "Integer", "",1
		P: "UnitScaleFactor", "double", "Number", "",1
		P: "OriginalUnitScaleFactor", "double", "Number", "",1
		P: "TimeMode", "enum", "", "",0
		P: "CustomFrameRate", "double", "Number", "",24
	}
}
"""
    with open(OUT, "w", newline="\n") as f:
        f.write(header)
        f.write("\nObjects:  {\n" + "\n".join(objects) + "\n}\n")
        f.write("\nConnections:  {\n" + "\n".join(connections) + "\n}\n")
    print("wrote", OUT)


main()

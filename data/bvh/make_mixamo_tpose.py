"""Writes mixamo_tpose.bvh: a Mixamo-style rig (mixamorig: names, Y-up, centimetres, a T-pose
facing +Z with its left at +X) in proportions chosen for orient, one frame at rest. Run from
this folder: python3 make_mixamo_tpose.py"""

JOINTS = []  # (name, parent, offset, end site or None)


def joint(name, parent, offset, end=None):
    JOINTS.append((name, parent, offset, end))


joint("Hips", None, (0, 95, 0))
joint("Spine", "Hips", (0, 9, 0))
joint("Spine1", "Spine", (0, 11, 0))
joint("Spine2", "Spine1", (0, 12, 0))
joint("Neck", "Spine2", (0, 14, 0))
joint("Head", "Neck", (0, 9, 0), (0, 18, 0))
for side, sx in (("Left", 1), ("Right", -1)):
    joint(side + "Shoulder", "Spine2", (6 * sx, 9, 0))
    joint(side + "Arm", side + "Shoulder", (12 * sx, 0, 0))
    joint(side + "ForeArm", side + "Arm", (27 * sx, 0, 0))
    joint(side + "Hand", side + "ForeArm", (25 * sx, 0, 0), (18 * sx, 0, 0))
for side, sx in (("Left", 1), ("Right", -1)):
    joint(side + "UpLeg", "Hips", (9 * sx, -6, 0))
    joint(side + "Leg", side + "UpLeg", (0, -42, 0))
    joint(side + "Foot", side + "Leg", (0, -40, 0))
    joint(side + "ToeBase", side + "Foot", (0, -7, 13), (0, 0, 8))


def main():
    children, info = {}, {}
    for name, parent, offset, end in JOINTS:
        children.setdefault(parent, []).append(name)
        info[name] = (parent, offset, end)
    lines = ["HIERARCHY"]

    def emit(name, depth):
        parent, o, end = info[name]
        t = "\t" * depth
        lines.append(f"{t}{'ROOT' if parent is None else 'JOINT'} mixamorig:{name}")
        lines.append(t + "{")
        lines.append(f"{t}\tOFFSET {o[0]:g} {o[1]:g} {o[2]:g}")
        lines.append(f"{t}\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation" if parent is None
                     else f"{t}\tCHANNELS 3 Zrotation Xrotation Yrotation")
        for c in children.get(name, []):
            emit(c, depth + 1)
        if end:
            lines.extend([f"{t}\tEnd Site", f"{t}\t{{", f"{t}\t\tOFFSET {end[0]:g} {end[1]:g} {end[2]:g}", f"{t}\t}}"])
        lines.append(t + "}")

    emit("Hips", 0)
    values = ["0", "95", "0"] + ["0"] * (3 + 3 * (len(JOINTS) - 1))
    lines += ["MOTION", "Frames: 1", "Frame Time: 0.0333333", " ".join(values)]
    with open("mixamo_tpose.bvh", "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

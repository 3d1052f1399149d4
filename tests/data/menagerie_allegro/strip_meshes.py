"""How right_hand.xml here was made from MuJoCo Menagerie's wonik_allegro/right_hand.xml:

    python strip_meshes.py MENAGERIE/wonik_allegro/right_hand.xml right_hand.xml

The mesh assets and the mesh geoms (visual only) are removed; every body gets an
explicit <inertial> with the mass, centre of mass and principal inertia MuJoCo
compiles for the original model (density 800 over the meshes), so the kinematic tree,
joints, inertials and the collision primitives are as in Menagerie. The visual
default classes keep their pos (the fingertip meshes' offset on the distal links).
"""

import sys
import xml.etree.ElementTree as ET

import mujoco


def fmt(v):
    return " ".join(repr(float(x)) for x in v)


def main(src, dst):
    m = mujoco.MjModel.from_xml_path(src)
    tree = ET.parse(src, parser=ET.XMLParser(target=ET.TreeBuilder(insert_comments=True)))
    root = tree.getroot()
    asset = root.find("asset")
    for mesh in asset.findall("mesh"):
        asset.remove(mesh)
    for g in root.iter("geom"):
        for a in ("mesh", "type"):
            if g.get(a) == "mesh" or a == "mesh":
                g.attrib.pop(a, None)
    visual = {"visual", "palm_visual", "base_visual", "proximal_visual", "medial_visual",
              "distal_visual", "fingertip_visual", "thumbtip_visual"}
    for parent in root.iter():
        if parent.tag == "default":
            continue
        for g in list(parent.findall("geom")):
            if g.get("class") in visual:
                parent.remove(g)
    for b in root.iter("body"):
        bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, b.get("name"))
        inert = ET.Element("inertial", {
            "pos": fmt(m.body_ipos[bid]),
            "quat": fmt(m.body_iquat[bid]),
            "mass": repr(float(m.body_mass[bid])),
            "diaginertia": fmt(m.body_inertia[bid]),
        })
        b.insert(0, inert)
    ET.indent(tree, "  ")
    tree.write(dst, encoding="unicode", xml_declaration=False)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

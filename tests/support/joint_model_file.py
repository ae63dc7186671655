"""A joint model file for the test scripts, written from its documented byte format
(lib/forest/model_bytes.h), not by depthcap: one tree that is one leaf holding one
vote per joint. It estimates every joint at the person's mean point moved dx mm to
the right, which is no skeleton, but a model every reader must take."""
import struct


def tiny_joint_model(dx):
    body = b"DCFOREST" + struct.pack("<III", 2, 15, 1) + struct.pack("<III", 0, 1, 15) + bytes([15])
    body += b"".join(struct.pack("<hhhBB", dx, 0, 0, joint, 255) for joint in range(15))
    h = 0xCBF29CE484222325  # FNV-1a 64 of every byte before the check
    for byte in body:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return body + struct.pack("<Q", h)

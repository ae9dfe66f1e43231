"""Reads the VTU files deal.II writes (zlib-compressed, base64 binary) with
the Python standard library only: used by the tests and by
scripts/plot_snapshots.py."""
import array
import base64
import math
import os
import re
import struct
import xml.etree.ElementTree as ET
import zlib


def decode(text):
    """A binary Float32 DataArray: base64 header of UInt32 (number of blocks,
    block size, last block size, compressed sizes), then the base64 of the
    concatenated zlib blocks."""
    text = "".join(text.split())
    nblocks = struct.unpack("<I", base64.b64decode(text[:8])[:4])[0]
    hlen = 4 * (3 + nblocks)
    hchars = 4 * math.ceil(hlen / 3)
    header = struct.unpack(f"<{3 + nblocks}I", base64.b64decode(text[:hchars])[:hlen])
    data = base64.b64decode(text[hchars:])
    raw, pos = b"", 0
    for size in header[3:]:
        raw += zlib.decompress(data[pos:pos + size])
        pos += size
    values = array.array("f")
    values.frombytes(raw)
    return values


def read_vtu(path):
    """{name: (flat values, number of components)} of the points and the
    point data of one piece."""
    piece = ET.parse(path).getroot().find(".//Piece")
    arrays = {"points": (decode(piece.find("Points/DataArray").text), 3)}
    for da in piece.find("PointData"):
        arrays[da.get("Name")] = (decode(da.text), int(da.get("NumberOfComponents", "1")))
    return arrays


def read_step(pvtu):
    """All pieces of one PVTU record, concatenated."""
    base = os.path.dirname(pvtu)
    parts = [read_vtu(os.path.join(base, n))
             for n in re.findall(r'Source="([^"]+)"', open(pvtu).read())]
    out = {}
    for k, (_, n) in parts[0].items():
        vals = array.array("f")
        for p in parts:
            vals.extend(p[k][0])
        out[k] = (vals, n)
    return out


def component(step, name, c):
    vals, n = step[name]
    return vals[c::n]

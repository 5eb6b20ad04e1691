#!/usr/bin/env python3
"""Writes the hand-made seeds of tests/fuzz_corpus/<harness>/ (small valid inputs that the
fuzzers mutate from). Regression inputs of past findings sit beside them under their own
names (regress-*) and are not written here. Run from the repository root."""
import gzip
import os
import struct
import zlib

ROOT = os.path.join("tests", "fuzz_corpus")


def put(harness, name, data):
    d = os.path.join(ROOT, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


# fuzz_volume: first byte 0 NIfTI, 1 NRRD, 2 .den
def nifti1(dims, datatype, bitpix, voxels, slope=1.0, inter=0.0):
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    dim = [len(dims)] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into("<8h", h, 40, *dim)
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1.0, 1.0, 1.5, 2.0, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352.0)  # vox_offset
    struct.pack_into("<ff", h, 112, slope, inter)
    h[344:348] = b"n+1\0"
    return bytes(h) + b"\0" * 4 + voxels


def nifti2(dims, datatype, bitpix, voxels):
    h = bytearray(540)
    struct.pack_into("<i", h, 0, 540)
    h[4:12] = b"n+2\0\r\n\x1a\n"
    struct.pack_into("<hh", h, 12, datatype, bitpix)
    dim = [len(dims)] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into("<8q", h, 16, *dim)
    struct.pack_into("<8d", h, 104, 1.0, 1.0, 1.0, 1.0, 1, 1, 1, 1)
    struct.pack_into("<q", h, 168, 544)  # vox_offset
    struct.pack_into("<dd", h, 176, 1.0, 0.0)  # scl_slope, scl_inter
    return bytes(h) + b"\0" * 4 + voxels


put("fuzz_volume", "nifti1_u8", b"\0" + nifti1((2, 2, 2), 2, 8, bytes(range(8))))
put("fuzz_volume", "nifti1_s16_scaled",
    b"\0" + nifti1((2, 3, 1), 4, 16, struct.pack("<6h", -5, 0, 7, 300, 4000, -1), 0.5, 3.0))
put("fuzz_volume", "nifti1_f32",
    b"\0" + nifti1((2, 2), 16, 32, struct.pack("<4f", 0.0, 0.25, 1.5, -2.0)))
put("fuzz_volume", "nifti2_u16", b"\0" + nifti2((2, 2, 2), 512, 16, struct.pack("<8H", *range(0, 8000, 1000))))
put("fuzz_volume", "nifti1_gzip", b"\0" + gzip.compress(nifti1((2, 2, 2), 2, 8, bytes(8)), mtime=0))
put("fuzz_volume", "nrrd_raw_u8",
    b"\1NRRD0004\n# a comment\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
    b"spacings: 1 1 2\n\n" + bytes(range(8)))
put("fuzz_volume", "nrrd_raw_s16_big",
    b"\1NRRD0004\ntype: short\ndimension: 2\nsizes: 2 2\nendian: big\nencoding: raw\n"
    b"byte skip: 2\n\n\0\0" + struct.pack(">4h", -1, 2, 3, 4000))
put("fuzz_volume", "nrrd_gzip_f64",
    b"\1NRRD0004\ntype: double\ndimension: 3\nsizes: 1 2 2\nendian: little\nencoding: gzip\n\n"
    + gzip.compress(struct.pack("<4d", 0.5, 1.0, 2.0, 3.0), mtime=0))


def den(nx, ny, nz, voxels):
    shorts = [1] + [0] * 27 + [0]
    shorts[25:28] = [nx, ny, nz]
    h = struct.pack("<28h", *shorts[:28]) + struct.pack("<h", 0) + struct.pack("<i", nx * ny * nz)
    return h + voxels


put("fuzz_volume", "den_u8", b"\2" + den(2, 2, 2, bytes(range(8))))

# fuzz_transfer_function
put("fuzz_transfer_function", "points",
    b'{"points": [[0, 0, 0, 0, 0], [0.5, 1, 0.5, 0.25, 0.1], [1, 1, 1, 1, 0.8]]}')
put("fuzz_transfer_function", "gradient",
    b'{"points": [[0.2, 1, 1, 1, 0.5]], "gradient_opacity": {"low": 0.02, "high": 0.08},'
    b' "min_opacity": 0.05}')
put("fuzz_transfer_function", "bad_point", b'{"points": [[0, 0, 0, 0]]}')


# fuzz_packet: width selector byte, then 8-byte words
def crc_words(words, width):
    nb = width // 2
    c = 0
    for w in words:
        c = zlib.crc32(w.to_bytes(8, "little")[:nb], c)
    return c


def packet(src, dst, frame, tile, payload, width):
    w = [(0x5E << 24) | (src << 16) | (dst << 8) | 1, frame, (tile << 16) | len(payload)]
    w += payload
    w.append(crc_words(w, width))
    return w


for sel, width in ((0, 8), (1, 12), (2, 16)):
    mask = (1 << (4 * width)) - 1
    pl = [(0x0123456789ABCDEF * (i + 1)) & mask for i in range(4)]
    words = packet(7, 3, 42, 5, pl, width)
    put("fuzz_packet", "packet_w%d" % width, bytes([sel]) + b"".join(x.to_bytes(8, "little") for x in words))
put("fuzz_packet", "empty_payload_w8",
    b"\0" + b"".join(x.to_bytes(8, "little") for x in packet(1, 2, 3, 4, [], 8)))

# fuzz_board_rx: FuzzedDataProvider takes integers from the end; any bytes make a frame.
import random
rng = random.Random(1)
for n in (16, 64, 256, 1024):
    put("fuzz_board_rx", "random_%d" % n, bytes(rng.randrange(256) for _ in range(n)))

# fuzz_sim_options: argv, NUL-separated
for name, args in {
    "default": [],
    "help": ["--help"],
    "views": ["--yaw", "45", "--pitch", "-10.5", "--orbit-deg", "12", "--frames", "3", "--frame-hz", "60"],
    "boards": ["--nodes", "4", "--rtl-boards", "0,2", "--fidelity", "auto", "--tile", "8"],
    "trace": ["--trace", "t.fst", "--trace-frames", "1:2", "--trace-boards", "1", "--nodes", "2"],
    "image": ["--image", "64x48", "--scene", "layers", "--partition", "slabs", "--topology", "chain"],
    "nan": ["--orbit-deg", "nan"],
    "inf": ["--yaw", "inf"],
}.items():
    put("fuzz_sim_options", name, b"\0".join(a.encode() for a in args))

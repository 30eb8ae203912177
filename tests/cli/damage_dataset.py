"""Damages 8 bytes in the middle of the largest dataset's first chunk of an HDF5 file and
prints that dataset's name.

Bytes changed at an arbitrary offset may fall in space HDF5 leaves unused between
aggregated blocks (h5stat -S: "unaccounted space", ~10 % of a checkpoint): the file is then
not damaged at all, and a reader that accepts it is right. A test of damage must change
bytes the file holds. Usage: /usr/bin/python3 damage_dataset.py FILE.h5 [FILE.h5 ...]
"""
import sys

import h5py


def largest_chunk(path):
    found = []

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.chunks and obj.id.get_num_chunks() > 0:
            info = obj.id.get_chunk_info(0)
            found.append((info.size, name, info.byte_offset))

    with h5py.File(path, "r") as f:
        f.visititems(visit)
    if not found:
        sys.exit(f"{path}: no chunked dataset to damage")
    return max(found)


for path in sys.argv[1:]:
    size, name, offset = largest_chunk(path)
    with open(path, "r+b") as f:
        f.seek(offset + size // 2)
        f.write(b"\x55\xaa\x55\xaa\x55\xaa\x55\xaa")
    print(name)

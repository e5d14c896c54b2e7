# Checks that each given file is a real, non-trivial PNG picture, independently of the program that
# drew it: the PNG signature and IHDR chunk (by the PNG specification), a size above `--min-bytes`,
# at least 300 x 200 pixels, and content (many distinct colours: curves, text, particles; a blank or
# single-colour canvas fails).
#
#   python3 check_pngs.py [--min-bytes N] FILE...
import argparse
import struct
import sys
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"


def chunks(data):
    at = len(SIGNATURE)
    while at + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        crc = struct.unpack(">I", data[at + 8 + length:at + 12 + length])[0]
        if zlib.crc32(kind + body) != crc:
            raise ValueError("bad CRC in chunk %r" % kind)
        yield kind, body
        at += 12 + length


def distinct_colours(data, width, height, colour_type, bit_depth):
    """Distinct pixel values (8-bit RGB/RGBA/grey/palette, unfiltered per the PNG spec)."""
    raw = zlib.decompress(b"".join(body for kind, body in chunks(data) if kind == b"IDAT"))
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour_type]
    if bit_depth != 8:
        raise ValueError("bit depth %d (expected 8)" % bit_depth)
    stride = width * channels
    previous = bytearray(stride)
    seen = set()
    for row in range(height):
        start = row * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            up_left = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + up) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 0xFF
            elif kind == 4:
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                predictor = left if pa <= pb and pa <= pc else up if pb <= pc else up_left
                line[i] = (line[i] + predictor) & 0xFF
            elif kind != 0:
                raise ValueError("filter type %d" % kind)
        if row % 4 == 0:  # a sample of rows is enough
            for x in range(0, stride, channels):
                seen.add(bytes(line[x:x + channels]))
        previous = line
    return len(seen)


def check(path, min_bytes):
    with open(path, "rb") as f:
        data = f.read()
    if not data.startswith(SIGNATURE):
        return "not a PNG (no signature)"
    if len(data) < min_bytes:
        return "only %d bytes (expected at least %d)" % (len(data), min_bytes)
    kind, header = next(chunks(data))
    if kind != b"IHDR":
        return "first chunk is %r, not IHDR" % kind
    width, height, bit_depth, colour_type = struct.unpack(">IIBB", header[:10])
    if width < 300 or height < 200:
        return "%d x %d pixels (expected at least 300 x 200)" % (width, height)
    colours = distinct_colours(data, width, height, colour_type, bit_depth)
    if colours < 50:
        return "only %d distinct colours: a blank or trivial picture" % colours
    print("%s: %d x %d, %d bytes, %d colours" % (path, width, height, len(data), colours))
    return None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--min-bytes", type=int, default=10000)
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    failed = 0
    for path in args.files:
        try:
            problem = check(path, args.min_bytes)
        except (OSError, ValueError, KeyError, zlib.error, struct.error) as error:
            problem = str(error)
        if problem:
            print("FAIL %s: %s" % (path, problem))
            failed += 1
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

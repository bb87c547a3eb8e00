"""Fault injection into a copied dataset for cli_faults.sh.

Usage: cli_faults_edit.py FILE OP ARGS...  Data rows are counted from 1 after '#' lines. A file is
unlinked before it is rewritten, so a dataset copied with hard links (cp -al) keeps its original.
  set-field ROW COL TEXT     field COL (1-based) of data row ROW becomes TEXT
  truncate-row ROW           data row ROW keeps only its first half (characters)
  cut-last-row FRACTION      the last data row keeps the first FRACTION of its characters and the
                             file ends there, without a final newline (a recording cut off)
  duplicate-row ROW          data row ROW appears twice
  swap-rows ROW              data rows ROW and ROW+1 trade places
  shift-stamp ROW NS         data row ROW's stamp (column 1, integer ns) moves by NS
  delete-span T0_NS T1_NS    rows with T0 <= stamp < T1 (relative to the first stamp) go
  rename-column OLD NEW      header column OLD is renamed
  drop-column NAME           header column NAME and its field in every row go
  scale-columns FACTOR N     the first N value columns (after the stamp) are multiplied
  add-span T0_NS T1_NS COL VALUE  VALUE is added to field COL (1-based) of the rows with
                             T0 <= stamp < T1 (relative to the first stamp): an IMU glitch
  truncate-bytes FRACTION    the file keeps the first FRACTION of its bytes
  write-png WIDTH HEIGHT     the file becomes a valid 8-bit grey PNG of that size (a gradient)
  write-black-png WIDTH HEIGHT   ... an all-black one (a covered lens, a camera blackout)
"""
import os
import struct
import sys
import zlib


def read(path):
    with open(path, "rb") as f:
        return f.read()


def write(path, data):
    os.unlink(path)
    with open(path, "wb") as f:
        f.write(data)


def png(width, height, black=False):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    raw = b"".join(b"\0" + bytes(0 if black else (x + y) % 256 for x in range(width))
                   for y in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def split(text):
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    header = [i for i, l in enumerate(lines) if l.startswith("#")]
    rows = [i for i, l in enumerate(lines) if l and not l.startswith("#")]
    return lines, header, rows


def main(path, op, *args):
    if op == "write-png":
        write(path, png(int(args[0]), int(args[1])))
        return
    if op == "write-black-png":
        write(path, png(int(args[0]), int(args[1]), black=True))
        return
    if op == "truncate-bytes":
        data = read(path)
        write(path, data[: int(len(data) * float(args[0]))])
        return
    lines, header, rows = split(read(path).decode())
    if op == "cut-last-row":
        i = rows[-1]
        cut = lines[i][: int(len(lines[i]) * float(args[0]))]
        write(path, ("\n".join(lines[:i] + [cut])).encode())
        return
    if op == "set-field":
        i = rows[int(args[0]) - 1]
        fields = lines[i].split(",")
        fields[int(args[1]) - 1] = args[2]
        lines[i] = ",".join(fields)
    elif op == "truncate-row":
        i = rows[int(args[0]) - 1]
        lines[i] = lines[i][: len(lines[i]) // 2]
    elif op == "duplicate-row":
        i = rows[int(args[0]) - 1]
        lines.insert(i + 1, lines[i])
    elif op == "swap-rows":
        i, j = rows[int(args[0]) - 1], rows[int(args[0])]
        lines[i], lines[j] = lines[j], lines[i]
    elif op == "shift-stamp":
        i = rows[int(args[0]) - 1]
        fields = lines[i].split(",")
        fields[0] = str(int(fields[0]) + int(args[1]))
        lines[i] = ",".join(fields)
    elif op == "delete-span":
        t_first = int(lines[rows[0]].split(",")[0])
        t0, t1 = t_first + int(args[0]), t_first + int(args[1])
        keep = [i for i in range(len(lines))
                if i not in rows or not t0 <= int(lines[i].split(",")[0]) < t1]
        lines = [lines[i] for i in keep]
    elif op == "add-span":
        t_first = int(lines[rows[0]].split(",")[0])
        t0, t1 = t_first + int(args[0]), t_first + int(args[1])
        col, value = int(args[2]) - 1, float(args[3])
        for i in rows:
            fields = lines[i].split(",")
            if t0 <= int(fields[0]) < t1:
                fields[col] = repr(float(fields[col]) + value)
                lines[i] = ",".join(fields)
    elif op == "rename-column":
        h = lines[header[0]].split(",")
        h = [args[1] if c.split(" [")[0] == args[0] else c for c in h]
        lines[header[0]] = ",".join(h)
    elif op == "drop-column":
        h = lines[header[0]].split(",")
        c = [k for k, name in enumerate(h) if name.split(" [")[0] == args[0]][0]
        for i in header[:1] + rows:
            fields = lines[i].split(",")
            del fields[c]
            lines[i] = ",".join(fields)
    elif op == "scale-columns":
        factor, n = float(args[0]), int(args[1])
        for i in rows:
            fields = lines[i].split(",")
            for k in range(1, n + 1):
                fields[k] = repr(float(fields[k]) * factor)
            lines[i] = ",".join(fields)
    else:
        sys.exit("cli_faults_edit.py: unknown operation " + op)
    write(path, ("\n".join(lines) + "\n").encode())


if __name__ == "__main__":
    main(*sys.argv[1:])

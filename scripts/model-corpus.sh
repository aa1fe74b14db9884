#!/usr/bin/env bash
# Runs `phongdiff check MODEL` on every model file under FOLDER (.obj .off .ply .stl .gltf
# .glb, any case) and tabulates, one row per file: the exit code, the coverage and
# visibility mismatch (pixels), the share of the image the model covers, whether it
# touches the image border, and the first line of stderr for a refused file.
#   scripts/model-corpus.sh FOLDER OUT      (PHONGDIFF=path/to/phongdiff, default build/)
# Writes OUT/table.tsv and prints the totals; OUT/runs/<n> holds each check's folder.
# A valid model passes when it exits 0 with coverage and visibility mismatch 0, covers at
# least 1% of the image and touches no border; a broken one when it exits 2 with one line.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${PHONGDIFF:-$root/build/app/phongdiff}
folder=$1
out=$2
limit=${CHECK_TIMEOUT:-300}
mkdir -p "$out/runs"
: >"$out/list"
find "$folder" -type f | grep -iE '\.(obj|off|ply|stl|gltf|glb)$' | sort >"$out/list"
n=0
while IFS= read -r model; do
  n=$((n + 1))
  run=$out/runs/$n
  rm -rf "$run"
  set +e
  timeout "$limit" "$bin" check "$model" --out "$run" >"$out/runs/$n.stdout" 2>"$out/runs/$n.stderr"
  echo $? >"$out/runs/$n.rc"
  set -e
done <"$out/list"
python3 - "$out" <<'PY'
import json, os, struct, sys, zlib

out = sys.argv[1]

def png_rgb(path):
    """8-bit RGB or RGBA PNG as rows of pixel tuples (the check's own pictures)."""
    data = open(path, "rb").read()
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            bpp = {2: 3, 6: 4}[ctype]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(w)])
        prev = line
    return rows

def border_contact(path):
    rows = png_rgb(path)
    border = rows[0] + rows[-1] + [r[0] for r in rows] + [r[-1] for r in rows]
    background = max(set(border), key=border.count)
    return any(p != background for p in border)

models = open(os.path.join(out, "list")).read().splitlines()
table, totals = [], {"files": 0, "exit0": 0, "exit1": 0, "exit2": 0, "other": 0, "pass": 0}
for i, model in enumerate(models, 1):
    run = os.path.join(out, "runs", str(i))
    rc = int(open(run + ".rc").read().strip() or -1)
    err = open(run + ".stderr", errors="replace").read().strip().splitlines()
    row = {"model": model, "rc": rc, "coverage": "", "visibility": "", "share": "", "border": "",
           "stderr_lines": len(err), "message": err[0] if err else ""}
    metrics = os.path.join(run, "metrics.json")
    if os.path.exists(metrics):
        m = json.load(open(metrics))["metrics"]
        row["coverage"] = m["coverage_mismatch"]
        row["visibility"] = m["classes"]["visibility"]["pixels"] if m["classes"].get("ids") else ""
        row["share"] = round(m["covered_a"] / m["pixels"], 4)
        row["border"] = int(border_contact(os.path.join(run, "software.png")))
        row["pass"] = int(rc == 0 and row["coverage"] == 0 and row["visibility"] == 0 and
                          row["share"] >= 0.01 and row["border"] == 0)
        totals["pass"] += row["pass"]
    totals["files"] += 1
    key = {0: "exit0", 1: "exit1", 2: "exit2"}.get(rc, "other")
    totals[key] += 1
    table.append(row)
cols = ["model", "rc", "coverage", "visibility", "share", "border", "stderr_lines", "message"]
with open(os.path.join(out, "table.tsv"), "w") as f:
    f.write("\t".join(cols) + "\n")
    for r in table:
        f.write("\t".join(str(r.get(c, "")) for c in cols) + "\n")
print(" ".join(f"{k}={v}" for k, v in totals.items()))
print("exit 1 or a mismatch:")
for r in table:
    if r["rc"] not in (0, 2) or (r["rc"] == 0 and not r.get("pass")):
        print(f"  rc={r['rc']} coverage={r['coverage']} visibility={r['visibility']} "
              f"share={r['share']} border={r['border']} {r['model']}")
PY

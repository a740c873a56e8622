#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A damaged checkpoint is never resumed silently: a byte flipped anywhere in the file, a file cut
# short, and (where h5py is installed) a byte flipped inside each dataset's data, a dataset
# whose length was changed and a time set to NaN are refused with exit code 2, a message naming
# the file and the run folder left as it was; a flip that lands in bytes HDF5 does not use
# resumes to the same outputs, bit for bit, as the undamaged checkpoint.
set -u
shatter=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/deck.yaml" <<'DECK'
problem: damage
dimension: 1
end_time: 2 us
bodies:
  bar: {material: copper-mie-gruneisen, resolution: 0.5 mm, box: {min: [0], max: [20 mm]},
        velocity: [10 m/s]}
gauges:
  tip: {type: velocity, body: bar, at: [20 mm]}
output: {every: 1 us}
checkpoint: {every_steps: 10}
DECK
"$shatter" run "$tmp/deck.yaml" --out "$tmp/good" --no-plots 2> "$tmp/log" || { cat "$tmp/log"; exit 1; }
cp -r "$tmp/good" "$tmp/reference"
"$shatter" run "$tmp/deck.yaml" --resume "$tmp/reference" --end-time 3us --no-plots 2> "$tmp/log" || { cat "$tmp/log"; exit 1; }

# Damaged copies of the checkpoint, one per case, each named for what was done to it.
mkdir "$tmp/cases"
python3 - "$tmp/good/checkpoint/state.h5" "$tmp/cases" <<'PY'
import os, sys
src, out = sys.argv[1:]
data = open(src, "rb").read()
n = len(data)
def save(name, content):
    open(os.path.join(out, name), "wb").write(content)
for k in range(48):  # flips spread over the whole file, superblock and headers included
    at = (k * 7919 + 11) % n if k >= 8 else k * 6 + 1
    b = bytearray(data)
    b[at] ^= 0x5A
    save(f"flip-{at}", bytes(b))
for cut in (0, 1, 47, 600, n // 3, n // 2, n - 4096, n - 1):
    save(f"truncated-{cut}", data[:max(cut, 0)])
save("grown", data + b"\0" * 1024)
PY
if /usr/bin/python3 -c "import h5py" 2> /dev/null; then
  /usr/bin/python3 - "$tmp/good/checkpoint/state.h5" "$tmp/cases" <<'PY'
import os, shutil, sys
import h5py, numpy as np
src, out = sys.argv[1:]
with h5py.File(src, "r") as f:
    names = []
    f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
    offsets = {n: (f[n].id.get_offset(), f[n].id.get_storage_size()) for n in names}
data = open(src, "rb").read()
for name, (offset, size) in offsets.items():
    if offset is None or size == 0:
        continue
    b = bytearray(data)
    b[offset + size // 2] ^= 0x01  # one bit of the dataset's data
    open(os.path.join(out, "data-" + name.replace("/", "_")), "wb").write(bytes(b))
def edited(case, edit):
    path = os.path.join(out, case)
    shutil.copy(src, path)
    with h5py.File(path, "r+") as f:
        edit(f)
def nan_time(f):
    f["clock/time"][0, 0] = np.nan
def longer(f):
    x = f["sph/x"][()]
    sum = f["sph/x"].attrs["fnv1a64"]
    del f["sph/x"]
    f["sph/x"] = np.resize(x, (5000, x.shape[1]))
    f["sph/x"].attrs["fnv1a64"] = sum
edited("nan-time", nan_time)
edited("length-5000", longer)
PY
fi

cases=0 refused=0 same=0
for c in "$tmp"/cases/*; do
  case=$(basename "$c")
  rm -rf "$tmp/run" && cp -r "$tmp/good" "$tmp/run" && cp "$c" "$tmp/run/checkpoint/state.h5"
  "$shatter" run "$tmp/deck.yaml" --resume "$tmp/run" --end-time 3us --no-plots > "$tmp/out" 2> "$tmp/err"
  code=$?
  cases=$((cases + 1))
  if [ $code -eq 2 ]; then
    grep -q "$tmp/run/checkpoint/state.h5" "$tmp/err" || { echo "FAIL: $case: the refusal does not name the file"; cat "$tmp/err"; exit 1; }
    if grep -q "HDF5-DIAG\|terminate\|std::" "$tmp/err"; then echo "FAIL: $case: a library's message"; cat "$tmp/err"; exit 1; fi
    cmp -s "$tmp/good/energy.csv" "$tmp/run/energy.csv" && cmp -s "$tmp/good/summary.json" "$tmp/run/summary.json" \
      || { echo "FAIL: $case: a refused resume changed the run folder"; exit 1; }
    refused=$((refused + 1))
  elif [ $code -eq 0 ]; then
    case $case in flip-*) ;; *) echo "FAIL: $case was resumed"; cat "$tmp/err"; exit 1 ;; esac
    for f in final_state.h5 energy.csv fields.pvd gauges/tip.csv; do
      cmp -s "$tmp/reference/$f" "$tmp/run/$f" || { echo "FAIL: $case resumed with a different $f"; cat "$tmp/err"; exit 1; }
    done
    same=$((same + 1))
  else
    echo "FAIL: $case: exit code $code"; cat "$tmp/err"; exit 1
  fi
done
[ $refused -ge 40 ] || { echo "FAIL: only $refused of $cases damaged checkpoints were refused"; exit 1; }
echo "ok: $cases damaged checkpoints: $refused refused, $same flips in unused bytes resumed bitwise"

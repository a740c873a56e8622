#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Validation V3 at reduced cost (shared/VALIDATION.md; Moxnes et al. (2014)): the plane-strain
# casing examples/comp-b-casing-2d.yaml as it is (fracture constant D4 = 0) and with Moxnes
# et al. (2014)'s fit D4 = -0.077, on 2 threads. Asserted in both runs: mass is kept (fragments,
# debris and eroded mass add up to the bodies' mass at the start, to round-off) and the casing
# broke (at least three resolved casing fragments). Printed: the counts, the Mott fit
# N0 exp(-(m / mu)^(1/2)) with its interval, the eroded share of the casing, the mean speed of
# the casing's fragments against the Gurney velocity of the section, and whether the fit gives
# more and smaller fragments, as Moxnes et al. (2014) found in 3D. In this plane-strain section
# (normal incidence, spall in the wall) it does not: the README's V3 section has the numbers.
set -u
shatter=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
deck="$root/examples/comp-b-casing-2d.yaml"
sed 's|      erosion: {damage: 1, principal_strain: 1}|&\n      failure: {type: johnson-cook, d1: 0.069, d2: 10.80, d3: -4.8, d4: -0.077, room_temperature: 300 K, melt_temperature: 1800 K}|' \
  "$deck" > "$tmp/fit.yaml"
grep -q "d4: -0.077" "$tmp/fit.yaml" || { echo "FAIL: could not set D4 in a copy of $deck"; exit 1; }
for run in base fit; do
  src=$deck
  [ $run = fit ] && src=$tmp/fit.yaml
  "$shatter" run "$src" --out "$tmp/$run" --threads 2 --no-plots 2> "$tmp/$run.log" ||
    { cat "$tmp/$run.log"; exit 1; }
done
python3 - "$tmp" <<'PY'
import csv, glob, json, math, os, sys
tmp = sys.argv[1]
rho_c, rho_e, ri, ro = 7850.0, 1717.0, 10e-3, 12.5e-3
casing = rho_c * math.pi * (ro * ro - ri * ri)  # kg/m, the circle (the mesh: its polygon)
# Gurney's cylinder: V = sqrt(2E) (M/C + 1/2)^(-1/2), sqrt(2E) = 2.70 km/s for Comp B (the value
# of shared/VALIDATION.md, V3, from the open literature's tables of Gurney constants)
gurney = 2700.0 / math.sqrt(casing / (rho_e * math.pi * ri * ri) + 0.5)
out, fail = {}, []
for run in ("base", "fit"):
    s = json.load(open(os.path.join(tmp, run, "summary.json")))
    f = s["fragments"]
    start = list(csv.DictReader(open(os.path.join(tmp, run, "fragments.csv"))))[0]
    total0 = float(start["total_kg_per_m"])
    kept = f["resolved_kg_per_m"] + f["debris_kg_per_m"] + f["eroded_kg_per_m"]
    if not abs(kept / total0 - 1) < 1e-9:
        fail.append("%s: fragments + debris + eroded = %.12g kg/m, %.12g at the start" % (run, kept, total0))
    last = sorted(glob.glob(os.path.join(tmp, run, "fragments", "frame_*.csv")))[-1]
    rows = [r for r in csv.DictReader(open(last)) if r["body"] == "casing"]
    masses = [float(r["mass_kg_per_m"]) for r in rows]
    speed = sum(float(r["mass_kg_per_m"]) * math.hypot(float(r["vx_m_per_s"]), float(r["vy_m_per_s"]))
                for r in rows) / max(sum(masses), 1e-300)
    b = f["bodies"]["casing"]
    mott = b["fits"]["mott_2d"]
    out[run] = dict(resolved=len(rows), pieces=len(rows) + b["censored"], mean=sum(masses) / max(len(rows), 1),
                    mass=sum(masses), speed=speed, mott=mott, eroded=f["eroded_kg_per_m"])
    fit = ("mu %.3g g/m [%.3g, %.3g], N0 %.0f" % (1e3 * mott["mu_kg_per_m"], 1e3 * mott["mu_kg_per_m_interval"][0],
                                                 1e3 * mott["mu_kg_per_m_interval"][1], mott["n0"])
           if mott.get("valid", True) and "mu_kg_per_m" in mott else "no fit (%s)" % mott.get("reason", "?"))
    print("%s: %d resolved casing fragments (%.1f g/m, mean %.2f g/m) and %d debris pieces; Mott: %s; "
          "eroded %.0f %% of the casing; fragments' mean speed %.0f m/s (Gurney %.0f m/s)"
          % (run, len(rows), 1e3 * sum(masses), 1e3 * out[run]["mean"], b["censored"], fit,
             100 * f["eroded_kg_per_m"] / casing, speed, gurney))
    if len(rows) < 3:
        fail.append("%s: the casing broke into %d resolved fragments" % (run, len(rows)))
more = out["fit"]["pieces"] > out["base"]["pieces"]
smaller = out["fit"]["mean"] < out["base"]["mean"]
print("D4 = -0.077 against D4 = 0: %d against %d casing pieces (%s), mean resolved mass %.2f against "
      "%.2f g/m (%s): Moxnes et al. (2014)'s trend %s in plane strain"
      % (out["fit"]["pieces"], out["base"]["pieces"], "more" if more else "not more",
         1e3 * out["fit"]["mean"], 1e3 * out["base"]["mean"], "smaller" if smaller else "not smaller",
         "met" if more and smaller else "MISSED"))
if fail:
    print("FAIL: " + "; ".join(fail)); sys.exit(1)
print("ok: both casings broke and kept their mass (the trend as printed)")
PY

"""The dissertation report (assets/scripts/report_dissertation.py) at --tier smoke: it builds;
every image the HTML references exists and is not blank; report.json parses and every number the
HTML shows is the report.json value its cell names; each computed section has its h2, plot and
frame, the others are listed as "not yet" with no section; a rerun reuses the finished sweep
cases; the smoke runs of sections 1-4 show their physics (zero-lag cancellation, the 7-DOF check,
Hulme's heave coefficients and the Cauchy-Poisson hump, the tracers at the Stokes drift);
headless Chromium loads the page with every image decoded (natural sizes > 0) and its
full-page screenshot is not blank.
    check_report.py BUOYSCOPE SOURCE_DIR WORK_DIR"""
import html
import json
import os
import re
import shutil
import subprocess
import sys

import matplotlib.image as mpimg
import numpy as np

exe, root, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
out = os.path.join(work, "report")
fails = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        fails.append(what)


def build():
    r = subprocess.run([exe, "script", os.path.join(root, "assets/scripts/report_dissertation.py"),
                        "--out", out, "--tier", "smoke", "-j", "2"], capture_output=True, text=True)
    check(r.returncode == 0, f"report builds (exit {r.returncode}): {r.stdout[-2000:]}"
          f"{r.stderr[-2000:]}")
    return r.returncode == 0


def not_blank(path):
    img = mpimg.imread(path)
    if img.ndim == 3:
        img = img[..., :3].mean(axis=2)
    return img.shape[0] >= 100 and img.shape[1] >= 100 and float(np.std(img)) > 0.02


def lookup(report, path):
    v = report
    for p in path.split("."):
        v = v[int(p)] if isinstance(v, list) else v[p]
    return v


if not build():
    sys.exit(1)
report = json.load(open(os.path.join(out, "report.json")))
page = open(os.path.join(out, "index.html")).read()
check(report["tier"] == "smoke", "report.json: tier")
check("http://" not in page and "https://" not in page and "<script" not in page,
      "no external resource, no script")

srcs = re.findall(r'<img src="([^"]+)"', page)
check(len(srcs) >= 2 * len(report["sections"]), f"{len(srcs)} images")
for src in srcs:
    p = os.path.join(out, html.unescape(src))
    check(not os.path.isabs(src) and os.path.exists(p) and not_blank(p), f"image {src}")

cells = re.findall(r'data-json="([^"]+)">([^<]*)<', page)
check(len(cells) > 20, f"{len(cells)} numbers in the HTML")
bad = []
for path, text in cells:
    try:
        v = lookup(report, html.unescape(path))
    except (KeyError, IndexError, ValueError):
        bad.append(f"{path}: not in report.json")
        continue
    want = "n/a" if v is None else (v if isinstance(v, str) else "%.4g" % v)
    if html.unescape(text) != want:
        bad.append(f"{path}: HTML {text!r}, report.json {v!r}")
check(not bad, "every HTML number is its report.json value " + "; ".join(bad[:5]))

for sid, s in report["sections"].items():
    check(f'<h2 id="{sid}">' in page, f"{sid}: h2")
    check(len(s["figures"]) >= 1 and len(s["frames"]) >= 1, f"{sid}: a plot and a frame")
    check(all(r["buoyscope"] is None or np.isfinite(r["buoyscope"]) for r in s["compare"]),
          f"{sid}: finite comparison values")
for sid in report["not_yet"]:
    check(f'<h2 id="{sid}">' not in page and sid not in report["sections"], f"{sid}: absent")
check(page.count("not yet</li>") == len(report["not_yet"]), "not-yet sections listed")
# What the smoke runs must show (the physics of the cheap sections): tracers at the Stokes drift.
s4 = report["sections"]["s4"]["rows"][0]
check(abs(s4["ratio"] - 1) < 0.05, f"s4: tracer drift / Stokes drift {s4['ratio']:.4f}")
# s1: no excitation at zero pitch lag (eq. 2.5); s2: the 7-DOF motion equals the independent
# Lagrange formulation; s3: the coarse heave run near Hulme, the hump near Cauchy-Poisson.
s1 = report["sections"]["s1"]["compare"][0]
check(s1["buoyscope"] is not None and s1["buoyscope"] < 0.2,
      f"s1: zero-lag power / best {s1['buoyscope']}")
s2 = report["sections"]["s2"]["compare"]
check(all(r["buoyscope"] < 1e-4 for r in s2),
      "s2: 7-DOF vs Lagrange " + ", ".join("%.2e" % r["buoyscope"] for r in s2))
s3 = {r["quantity"]: r for r in report["sections"]["s3"]["compare"]}
for q in ("heave added mass A33 at ka = 1", "heave damping B33 at ka = 1"):
    check(q in s3 and abs(s3[q]["relative_difference"]) < 0.15,
          f"s3: {q} within 15 % of Hulme (coarse): {s3.get(q, {}).get('relative_difference')}")
hump = [r for q, r in s3.items() if q.startswith("Gaussian hump")]
check(len(hump) == 1 and hump[0]["buoyscope"] < 0.05,
      f"s3: hump within 5 % of Cauchy-Poisson: {hump and hump[0]['buoyscope']}")

# A rerun reuses the finished cases: their completion markers are not rewritten.
markers = [os.path.join(d, "done.json") for d, _, files in os.walk(os.path.join(out, "sweeps"))
           if "done.json" in files]
before = {m: os.stat(m).st_mtime_ns for m in markers}
check(len(markers) >= 3, f"{len(markers)} finished sweep cases")
if build():
    check({m: os.stat(m).st_mtime_ns for m in markers} == before, "rerun reuses the cases")

# Headless Chromium: a copy of the page with a probe that writes each image's natural size into
# the DOM (the report itself has no script).
chromium = shutil.which("chromium")
if chromium:
    probe = os.path.join(out, "probe.html")
    with open(probe, "w") as f:
        f.write(page.replace("</body>", "<script>window.addEventListener('load',()=>{"
                             "document.body.setAttribute('data-sizes',Array.from(document.images)"
                             ".map(i=>i.naturalWidth+'x'+i.naturalHeight).join(' '));});"
                             "</script></body>"))
    flags = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
             f"--user-data-dir={work}/chromium-profile"]
    dom = subprocess.run(flags + ["--dump-dom", "file://" + probe], capture_output=True,
                         text=True, timeout=120).stdout
    m = re.search(r'data-sizes="([^"]*)"', dom)
    sizes = m.group(1).split() if m else []
    check(len(sizes) == len(srcs) and all(not s.startswith("0x") for s in sizes),
          f"Chromium decodes every image: {sizes}")
    shot = os.path.join(work, "screenshot.png")
    subprocess.run(flags + ["--window-size=1200,3000", f"--screenshot={shot}",
                            "file://" + os.path.join(out, "index.html")], capture_output=True,
                   timeout=120)
    check(os.path.exists(shot) and not_blank(shot), "Chromium screenshot is not blank")
else:
    check(False, "chromium is not installed (Debian: chromium)")
print("check_report:", "FAILED" if fails else "ok")
sys.exit(1 if fails else 0)

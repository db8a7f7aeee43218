"""The dissertation report (assets/scripts/report_dissertation.py) at --tier smoke: it builds;
every image the HTML references exists and is not blank; every video exists, is H.264 (yuv420p,
the frame size) with the frame count report.json names (ffprobe), its middle frame and its
poster are not blank; report.json parses and every number the HTML shows is the report.json
value its cell names; each computed section has its h2, plot and frame (sections 5-7 a video),
the others are listed as "not yet" with no section; a rerun reuses the finished sweep cases,
frames and videos; the smoke runs of sections 1-4 show their physics (zero-lag cancellation, the
7-DOF check, Hulme's heave coefficients and the Cauchy-Poisson hump, the tracers at the Stokes
drift); headless Chromium loads the page with every image decoded (natural sizes > 0) and every
video's metadata read (its video size), and its full-page screenshot is not blank.
    check_report.py BUOYSCOPE SOURCE_DIR WORK_DIR"""
import math
import html
import json
import os
import re
import shutil
import subprocess
import sys

import matplotlib.image as mpimg
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, root, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
out = os.path.join(work, "report")
checks = Checks("check_report", verbose=True)
check = checks.check


def build():
    r = subprocess.run([exe, "report", "dissertation", "--out", out, "--tier", "smoke", "-j", "2"],
                       capture_output=True, text=True)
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
    checks.finish()
report = json.load(open(os.path.join(out, "report.json")))
page = open(os.path.join(out, "index.html")).read()
check(report["tier"] == "smoke", "report.json: tier")
check('class="banner tier-smoke"' in page and "numbers to mean" in page,
      "the smoke tier says its numbers mean nothing")
check("http://" not in page and "https://" not in page and "<script" not in page,
      "no external resource, no script")

srcs = re.findall(r'<img src="([^"]+)"', page)
check(len(srcs) >= 2 * len(report["sections"]), f"{len(srcs)} images")
for src in srcs:
    p = os.path.join(out, html.unescape(src))
    check(not os.path.isabs(src) and os.path.exists(p) and not_blank(p), f"image {src}")

# Videos: H.264 in MP4 (what a browser <video> plays), the frame count of report.json, and a
# middle frame that is a picture.
vsrcs = re.findall(r'<video [^>]*src="([^"]+)"', page)
listed = [v for s in report["sections"].values() for v in s.get("videos", [])]
check(len(vsrcs) == len(listed) and len(vsrcs) >= 3, f"{len(vsrcs)} videos ({len(listed)} in "
      "report.json)")
for v in listed:
    p = os.path.join(out, v["src"])
    check(not os.path.isabs(v["src"]) and os.path.exists(p) and html.escape(v["src"]) in vsrcs,
          f"video {v['src']} exists and is in the HTML")
    poster = os.path.join(out, v["poster"])
    check(f'poster="{html.escape(v["poster"])}"' in page and os.path.exists(poster)
          and not_blank(poster), f"video poster {v['poster']}")
    if not os.path.exists(p):
        continue
    r = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
                        "-show_entries", "stream=codec_name,pix_fmt,width,height,nb_read_frames",
                        "-of", "json", p], capture_output=True, text=True)
    st = (json.loads(r.stdout or "{}").get("streams") or [{}])[0]
    check(r.returncode == 0 and st.get("codec_name") == "h264" and st.get("pix_fmt") == "yuv420p"
          and (st.get("width"), st.get("height")) == (640, 360)
          and int(st.get("nb_read_frames", -1)) == v["frames"],
          f"video {v['src']} decodes: {st} {r.stderr[-300:]} (report.json: {v['frames']} frames)")
    png = os.path.join(work, os.path.basename(p) + ".mid.png")
    r = subprocess.run(["ffmpeg", "-v", "error", "-y", "-i", p, "-vf",
                        f"select=eq(n\\,{v['frames'] // 2})", "-frames:v", "1", png],
                       capture_output=True, text=True)
    check(r.returncode == 0 and os.path.exists(png) and not_blank(png),
          f"video {v['src']}: middle frame not blank {r.stderr[-300:]}")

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
for sid in ("s5", "s6", "s7"):
    check(len(report["sections"].get(sid, {}).get("videos", [])) >= 1, f"{sid}: a video")
# Section 5: a time-series figure (Figs. 5.8-5.14) per frequency of its table.
s5 = report["sections"].get("s5", {})
check(len(s5.get("rows", [])) >= 1 and len(s5["figures"]) == 1 + len(s5["rows"]),
      "s5: Table 5.2 plot and one time-series figure per frequency")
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

# Section 7: the 0.9 Hz runs classified (Figs. 5.15-5.18) in a table, Case II beside Case III.
s7 = report["sections"]["s7"]
tabs = {t["title"].split(":")[0]: t for t in s7.get("tables", [])}
beh = tabs.get("Case I runs at 0.9 Hz", {}).get("rows", [])
check(len(beh) == 2 and all(r["behaviour"] and 0 <= r["rotating_fraction"] <= 1 for r in beh),
      f"s7: both 0.9 Hz runs classified: {[r['behaviour'] for r in beh]}")
q7 = [t for name, t in tabs.items() if name.startswith("The section 7 question")]
check(len(q7) == 1 and len(q7[0]["rows"]) == 2 and
      all(0 <= r["max_capture_width_ratio"] < 1 and " of " in r["one_way"] for r in q7[0]["rows"]),
      f"s7: the section 7 question's table (model, run length) {q7}")
c2 = tabs.get("Case II beside Case III", {}).get("rows", [])
# Short of capsizing (pi/2): the shipped cummins model pitches Case III 1.01 rad at 0.8 Hz, on
# its 0.79 Hz pitch resonance, where only the viscous drag limits it.
check(len(c2) == 1 and all(0 < r["pitch_case2_rad"] < math.pi / 2 and
                           0 < r["pitch_case3_rad"] < math.pi / 2 for r in c2),
      f"s7: Case II beside Case III {c2}")
check(len(s7["figures"]) == 3 and page.count("<h3>") >= 2,
      "s7: power, time-series and Case II figures; two tables")

# A rerun reuses the finished cases: their completion markers are not rewritten.
markers = [os.path.join(d, "done.json") for d, _, files in os.walk(os.path.join(out, "sweeps"))
           if "done.json" in files]
markers += [os.path.join(out, v["src"]) for v in listed]
before = {m: os.stat(m).st_mtime_ns for m in markers}
check(len(markers) >= 3 + len(listed), f"{len(markers) - len(listed)} finished sweep cases")
if build():
    check({m: os.stat(m).st_mtime_ns for m in markers} == before,
          "rerun reuses the cases and the videos")

# By parts: --sections builds the sections named and lists the others; a wrong id is refused.
part = os.path.join(work, "part")
r = subprocess.run([exe, "script", os.path.join(root, "assets/scripts/report_dissertation.py"),
                    "--out", part, "--tier", "smoke", "--sections", "s4,s8"], capture_output=True,
                   text=True)
check(r.returncode == 0, f"--sections s4,s8 builds (exit {r.returncode}): {r.stderr[-1000:]}")
if r.returncode == 0:
    prep = json.load(open(os.path.join(part, "report.json")))
    ppage = open(os.path.join(part, "index.html")).read()
    check(sorted(prep["sections"]) == ["s4", "s8"] and len(prep["left_out"]) == 6,
          f"--sections: built {sorted(prep['sections'])}, left out {prep['left_out']}")
    check(ppage.count("not in this run</li>") == 6 and ppage.count("<h2 id=") == 2,
          "--sections: the other six listed as not in this run, two sections on the page")
r = subprocess.run([exe, "script", os.path.join(root, "assets/scripts/report_dissertation.py"),
                    "--out", os.path.join(work, "bad"), "--sections", "s4,s9"],
                   capture_output=True, text=True)
check(r.returncode != 0 and "s9 not a section" in r.stderr and "allowed" in r.stderr
      and not os.path.exists(os.path.join(work, "bad", "report.json")),
      f"--sections s9 refused (exit {r.returncode}): {r.stderr[-300:]}")

# --part K/M runs share K of every sweep (cases with index % M == K) and builds from the done
# ones, saying so; a wrong K/M is refused.
part = os.path.join(work, "part2")
r = subprocess.run([exe, "script", os.path.join(root, "assets/scripts/report_dissertation.py"),
                    "--out", part, "--tier", "smoke", "--sections", "s7", "--part", "0/2"],
                   capture_output=True, text=True)
check(r.returncode == 0, f"--part 0/2 builds (exit {r.returncode}): {r.stderr[-1000:]}")
if r.returncode == 0:
    prep = json.load(open(os.path.join(part, "report.json")))
    ppage = open(os.path.join(part, "index.html")).read()
    used = prep["sections"]["s7"]["sweeps"]
    check(used["s7-case1-power"] == dict(done=1, cases=2) and prep["part"] == "0/2"
          and "Built from" in ppage and len(prep["sections"]["s7"]["tables"][0]["rows"]) == 1,
          f"--part 0/2: one of the two s7 cases, said on the page: {used}")
for bad_part in ("2/2", "1/0", "x"):
    r = subprocess.run([exe, "script", os.path.join(root, "assets/scripts/report_dissertation.py"),
                        "--out", os.path.join(work, "badpart"), "--part", bad_part],
                       capture_output=True, text=True)
    check(r.returncode != 0 and "--part" in r.stderr and "allowed" in r.stderr
          and not os.path.exists(os.path.join(work, "badpart", "report.json")),
          f"--part {bad_part} refused (exit {r.returncode}): {r.stderr[-200:]}")

# Headless Chromium: a copy of the page with a probe that writes each image's natural size into
# the DOM (the report itself has no script).
chromium = shutil.which("chromium")
if chromium:
    probe = os.path.join(out, "probe.html")
    with open(probe, "w") as f:
        f.write(page.replace("</body>", "<script>window.addEventListener('load',()=>{"
                             "document.body.setAttribute('data-sizes',Array.from(document.images)"
                             ".map(i=>i.naturalWidth+'x'+i.naturalHeight).join(' '));"
                             "const vs=Array.from(document.querySelectorAll('video'));"
                             "Promise.all(vs.map(v=>v.readyState>=1?0:new Promise(r=>{"
                             "v.addEventListener('loadedmetadata',r);"
                             "v.addEventListener('error',r);}))).then(()=>document.body"
                             ".setAttribute('data-videos',vs.map(v=>v.error?'error'+v.error.code"
                             ":v.videoWidth+'x'+v.videoHeight).join(' ')));});"
                             "</script></body>"))
    # Chromium is a system program: it must not inherit the sanitizer runtime that the python3
    # wrapper of scripts/sanitize preloads (under it Chromium does not finish in 120 s).
    system_env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
    flags = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
             f"--user-data-dir={work}/chromium-profile"]
    dom = subprocess.run(flags + ["--virtual-time-budget=10000", "--dump-dom",
                                  "file://" + probe], capture_output=True, text=True,
                         timeout=120, env=system_env).stdout
    m = re.search(r'data-sizes="([^"]*)"', dom)
    sizes = m.group(1).split() if m else []
    check(len(sizes) == len(srcs) and all(not s.startswith("0x") for s in sizes),
          f"Chromium decodes every image: {sizes}")
    m = re.search(r'data-videos="([^"]*)"', dom)
    vsizes = m.group(1).split() if m else []
    check(len(vsizes) == len(vsrcs) and all(s == "640x360" for s in vsizes),
          f"Chromium reads every video: {vsizes}")
    shot = os.path.join(work, "screenshot.png")
    subprocess.run(flags + ["--window-size=1200,3000", f"--screenshot={shot}",
                            "file://" + os.path.join(out, "index.html")], capture_output=True,
                   timeout=120, env=system_env)
    check(os.path.exists(shot) and not_blank(shot), "Chromium screenshot is not blank")
else:
    check(False, "chromium is not installed (Debian: chromium)")
checks.finish()

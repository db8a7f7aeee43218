"""The report's command line and its order of work: the options (--out, --tier, -j, --sections,
--part), every section's builder in SECTIONS order, DIR/report.json and then DIR/index.html made
from it (report_dissertation.py runs main())."""
import argparse
import json
import os
import re
import sys
import time

import buoyscope as bs

from report.html_page import write_html
from report.runs import Report
from report.s1_power_map import section1
from report.s2_seven_dof import section2
from report.s3_radiation import section3
from report.s4_tracers import section4
from report.s5_s6_case3 import section5, section6
from report.s7_power import section7
from report.s8_decay import section8
from report.stated import STATED
from report.tiers import SECTIONS, TIERS

BUILDERS = {"s1": section1, "s2": section2, "s3": section3, "s4": section4, "s5": section5,
            "s6": section6, "s7": section7, "s8": section8}


def parse_args(description):
    """The options, checked: returns (the parsed options, the chosen section ids, --part as (K, M)
    or None)."""
    ap = argparse.ArgumentParser(prog="report_dissertation.py", description=description)
    ap.add_argument("--out", required=True, help="the report's folder")
    ap.add_argument("--tier", choices=sorted(TIERS), default="quick")
    ap.add_argument("-j", "--jobs", type=int, default=2, help="sweep workers (default 2)")
    ap.add_argument("--sections", default="all",
                    help="comma-separated section ids to build (s1 ... s8; default all); the "
                         "others are listed as not in this run")
    ap.add_argument("--part", default=None, metavar="K/M",
                    help="run share K of M (0 <= K < M) of every sweep's cases, those with index "
                         "%% M == K, and build the sections from every case done so far (this "
                         "part's and earlier parts'): a long tier over several sittings")
    a = ap.parse_args(sys.argv[1:])
    if not bs.embedded:
        sys.exit("report_dissertation.py runs under `buoyscope script` (it starts `buoyscope "
                 "sweep` and `buoyscope decay`)")
    if a.jobs < 1:
        raise bs.InputError(f"-j {a.jobs}: allowed: 1 or more")
    ids = [sid for sid, _, _ in SECTIONS]
    chosen = ids if a.sections == "all" else [x.strip() for x in a.sections.split(",")]
    bad = [x for x in chosen if x not in ids]
    if bad or not chosen:
        raise bs.InputError(f"--sections {a.sections}: {', '.join(bad) or 'empty'} not a section; "
                            f"allowed: all or a comma-separated list of {', '.join(ids)}")
    if not bs.can_render:
        raise bs.InputError("this buoyscope build does not render (no OSMesa): the report needs "
                            "its frames")
    part = None
    if a.part is not None:
        m = re.fullmatch(r"\s*(\d+)\s*/\s*(\d+)\s*", a.part)
        if not m or int(m.group(2)) < 1 or int(m.group(1)) >= int(m.group(2)):
            raise bs.InputError(f"--part {a.part}: allowed: K/M with whole numbers 0 <= K < M "
                                "(e.g. 0/3, 1/3, 2/3)")
        part = (int(m.group(1)), int(m.group(2)))
    return a, chosen, part


def main(description):
    """Builds the chosen sections of the tier into --out: report.json, then index.html."""
    a, chosen, part = parse_args(description)
    ids = [sid for sid, _, _ in SECTIONS]
    rep = Report(os.path.abspath(a.out), a.tier, a.jobs, part)
    report = dict(tier=a.tier, part=a.part, version=bs.__version__,
                  program=getattr(bs, "__provenance__", "buoyscope " + bs.__version__),
                  date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), tier_settings=rep.cfg,
                  stated=STATED, sections={},
                  not_yet=[sid for sid, _, _ in SECTIONS if sid not in BUILDERS],
                  left_out=[sid for sid in ids if sid in BUILDERS and sid not in chosen])
    for sid, title, ref in SECTIONS:
        if sid not in BUILDERS or sid not in chosen:
            continue
        t0 = time.time()
        rep.used = {}
        s = BUILDERS[sid](rep)
        s.update(title=title, ref=ref, seconds=round(time.time() - t0, 1), sweeps=rep.used)
        report["sections"][sid] = s
        print(f"report: {sid} {title}: {s['seconds']} s", flush=True)
    tmp = os.path.join(rep.out, "report.json.tmp")
    with open(tmp, "w") as f:
        json.dump(report, f, indent=1, default=float)
    os.replace(tmp, os.path.join(rep.out, "report.json"))
    # The HTML is made from the file just written, so that every number it shows is in it.
    write_html(rep.out, json.load(open(os.path.join(rep.out, "report.json"))))
    print(f"report: {os.path.join(rep.out, 'index.html')}")

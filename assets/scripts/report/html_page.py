"""The report's page: DIR/index.html made from report.json (every number it shows is a cell
naming its report.json path), plain HTML with relative links, no script, no network."""
import html
import os

from report.runs import FRAME_SIZE
from report.tiers import SECTIONS, TIER_NOTES


def fmt(v):
    """How a number of report.json is printed in the HTML (the test reads it back)."""
    if v is None:
        return "n/a"
    if isinstance(v, str):
        return v
    return "%.4g" % v


def cell(report, path):
    """A table cell showing the value at path (dotted, into report.json) with the path named."""
    v = report
    for p in path.split("."):
        v = v[int(p)] if isinstance(v, list) else v[p]
    return f'<td data-json="{html.escape(path)}">{html.escape(fmt(v))}</td>'


def section_html(report, sid, title, ref):
    s = report["sections"][sid]
    p = f"sections.{sid}"
    out = [f'<h2 id="{sid}">{html.escape(title)} ({html.escape(ref)})</h2>',
           f"<p>Model: {html.escape(s['model'])}. Run time of this section: "
           f'<span data-json="{p}.seconds">{fmt(s["seconds"])}</span> s.</p>']
    for name, u in s.get("sweeps", {}).items():
        if u["done"] < u["cases"]:
            out.append(f'<p class="notyet">Built from <span data-json="{p}.sweeps.{name}.done">'
                       f'{u["done"]}</span> of <span data-json="{p}.sweeps.{name}.cases">'
                       f'{u["cases"]}</span> cases of sweep {html.escape(name)} (a --part run: '
                       "the other parts are not done yet).</p>")
    out += [
           "<table><tr><th>quantity</th><th>the dissertation states</th><th>where</th>"
           "<th>buoyscope</th><th>difference</th><th>relative</th><th>unit</th></tr>"]
    for i, r in enumerate(s["compare"]):
        q = f"{p}.compare.{i}"
        out.append(f"<tr><td>{html.escape(r['quantity'])}<br><small>{html.escape(r['statement'])}"
                   f"</small></td>{cell(report, q + '.dissertation')}{cell(report, q + '.ref')}"
                   f"{cell(report, q + '.buoyscope')}{cell(report, q + '.difference')}"
                   f"{cell(report, q + '.relative_difference')}<td>{html.escape(r['unit'])}"
                   "</td></tr>")
    out.append("</table>")
    for fig in s["figures"] + s["frames"]:
        out.append(f'<figure><img src="{html.escape(fig["src"])}" alt="{html.escape(fig["src"])}">'
                   f"<figcaption>{html.escape(fig['caption'])}</figcaption></figure>")
    for vid in s.get("videos", []):
        out.append(f'<figure><video controls preload="metadata" width="{FRAME_SIZE[0]}" '
                   f'height="{FRAME_SIZE[1]}" src="{html.escape(vid["src"])}" '
                   f'poster="{html.escape(vid["poster"])}"></video>'
                   f"<figcaption>{html.escape(vid['caption'])}</figcaption></figure>")
    for note in s.get("notes", []):
        out.append(f"<p>{html.escape(note)}</p>")
    for n, tab in enumerate(s.get("tables", [])):
        out.append(f"<h3>{html.escape(tab['title'])}</h3><table><tr>"
                   + "".join(f"<th>{html.escape(lab)}{' (' + u + ')' if u else ''}</th>"
                             for _, lab, u in tab["columns"]) + "</tr>")
        for i in range(len(tab["rows"])):
            out.append("<tr>" + "".join(cell(report, f"{p}.tables.{n}.rows.{i}.{k}")
                                        for k, _, _ in tab["columns"]) + "</tr>")
        out.append("</table>")
    out.append("<details><summary>every run of this section</summary><table><tr>"
               + "".join(f"<th>{html.escape(lab)}{' (' + u + ')' if u else ''}</th>"
                         for _, lab, u in s["columns"]) + "</tr>")
    for i in range(len(s["rows"])):
        out.append("<tr>" + "".join(cell(report, f"{p}.rows.{i}.{k}") for k, _, _ in s["columns"])
                   + "</tr>")
    out.append("</table></details>")
    return "\n".join(out)


STYLE = ("body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}"
         "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 6px;"
         "font-size:90%;text-align:left}img{max-width:100%;border:1px solid #ddd}"
         "figcaption{font-size:90%;color:#444}.notyet{color:#888}"
         ".banner{border:2px solid #c60;background:#fff4e5;padding:0.6em 1em}")


def tier_banner(tier):
    note = TIER_NOTES.get(tier)
    return [f'<p class="banner tier-{html.escape(tier)}"><b>Note.</b> {html.escape(note)}</p>'] \
        if note else []


def write_html(out, report):
    toc, body = [], []
    for sid, title, ref in SECTIONS:
        if sid in report["sections"]:
            toc.append(f'<li><a href="#{sid}">{html.escape(title)}</a> ({html.escape(ref)})</li>')
            body.append(section_html(report, sid, title, ref))
        elif sid in report.get("left_out", []):
            toc.append(f'<li class="notyet">{html.escape(title)} ({html.escape(ref)}): '
                       "not in this run</li>")
        else:
            toc.append(f'<li class="notyet">{html.escape(title)} ({html.escape(ref)}): '
                       "not yet</li>")
    page = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
            "<title>The dissertation, regenerated</title>", f"<style>{STYLE}</style></head><body>",
            "<h1>The dissertation, regenerated</h1>",
            f"<p>J. G. Bretl (2009), rerun with "
            f"{html.escape(report.get('program', 'buoyscope ' + report['version']))}, tier "
            f'<b>{html.escape(report["tier"])}</b>, {html.escape(report["date"])}; every number '
            'below is in <a href="report.json">report.json</a>, the sweep files and their runs '
            'are in <a href="sweeps/">sweeps/</a>.</p>',
            ] + tier_banner(report["tier"]) + [
            "<h2>Contents</h2><ol>" + "\n".join(toc) + "</ol>"] + body + ["</body></html>"]
    tmp = os.path.join(out, "index.html.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(page) + "\n")
    os.replace(tmp, os.path.join(out, "index.html"))

"""The report page: OUT/index.html, self-contained (no network), with every
figure, its caption, the command that made it, and the key numbers."""

import html
import os

import atomic_files
from run_kinds import folders_of
from tables import number, read_csv


def _orders_table(out):
    rows = []
    for folder in folders_of(out, "convergence"):
        rows += read_csv(os.path.join(folder, "orders.csv"))
    if not rows:
        return ""
    body = "".join(
        f"<tr><td>{html.escape(r['problem'])}</td><td>{html.escape(r['method'])}</td>"
        f"<td>{r['expected_order']}</td><td>{number(r['global_order']):.3f}</td>"
        f"<td>{number(r['local_order']):.3f}</td><td>{number(r['fit_residual']):.2g}</td>"
        f"<td>{html.escape(r.get('note', ''))}</td></tr>"
        for r in rows)
    return ("<h2>Fitted orders</h2><p>An empty note is a claim that the fitted order stands; "
            "otherwise the note says why it may not.</p>"
            "<table><tr><th>problem</th><th>method</th><th>expected p</th>"
            "<th>global order</th><th>local order</th><th>fit residual (decades)</th>"
            "<th>note</th></tr>"
            f"{body}</table>")


DAHLQUIST = "x' = -k x"  # the test equation of tables written before it was a column


def _thresholds_table(out):
    rows = []
    for folder in folders_of(out, "stability"):
        rows += read_csv(os.path.join(folder, "thresholds.csv"))
    if not rows:
        return ""
    body = "".join(
        f"<tr><td>{html.escape(r['method'])}</td>"
        f"<td>{html.escape(r.get('test_equation', DAHLQUIST))}</td>"
        f"<td>{number(r['theory_kdt']):.5g}</td>"
        f"<td>{number(r['measured_kdt']):.5g}</td></tr>" for r in rows)
    return ("<h2>Stability thresholds</h2><table><tr><th>method</th><th>on</th>"
            "<th>theory k dt</th><th>measured k dt</th></tr>" + body + "</table>")


STYLE = """
body { font-family: sans-serif; max-width: 60em; margin: 2em auto; padding: 0 1em; }
figure { margin: 2em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { margin-top: .5em; } code { background: #f4f4f4; padding: 0 .2em; }
table { border-collapse: collapse; margin: 1em 0; } td, th { border: 1px solid #ccc; padding: .2em .6em; }
"""


def write_page(out, manifest):
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>stepwise report</title>",
             f"<style>{STYLE}</style></head><body><h1>stepwise report</h1>",
             "<p>Every figure below was made by <code>stepwise report</code> from the tables "
             "in this folder; each names the command and the files behind it.</p>",
             _orders_table(out), _thresholds_table(out)]
    for figure in manifest:
        png = next(f for f in figure["files"] if f.endswith(".png"))
        others = " ".join(f"<a href='{html.escape(f)}'>{f.rsplit('.', 1)[1].upper()}</a>"
                          for f in figure["files"])
        command = figure.get("experiment", {}).get("command", "")
        parts.append(
            f"<figure id='{html.escape(figure['name'])}'><h2>{html.escape(figure['title'])}</h2>"
            f"<img src='{html.escape(png)}' alt='{html.escape(figure['title'])}'>"
            f"<figcaption>{html.escape(figure['caption'])}<br>Made by "
            f"<code>{html.escape(command)}</code>; {others}</figcaption></figure>")
    parts.append("</body></html>\n")
    atomic_files.replace_atomically(os.path.join(out, "index.html"),
                                    lambda file: file.write("\n".join(parts)), mode="w")

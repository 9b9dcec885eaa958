#!/usr/bin/python3
"""Open stepwise's pages in headless Chromium and check what a reader would see.

    browser_check.py player --stepwise BIN --source DIR
        `stepwise simulate cloth.toml --until 0.2` into a scratch folder; its
        player.html refers to nothing outside itself, loads without a script
        error, draws frame 0 (canvas not blank), and its slider moves to the
        last frame and changes the drawing (the page's ?selftest=1 verdict);
        then forward Euler through the stiff chain, whose page must say that
        the run diverged and when (summary.json's t_end_reached).
    browser_check.py page --stepwise BIN
        `stepwise report --quick` into a scratch folder; its index.html shows
        at least one figure and every <img> has loaded (naturalWidth > 0).

Exits 0 when every check holds, 1 when one fails, 77 (ctest's SKIP_RETURN_CODE)
when Chromium, or for the page Python's matplotlib, is not installed.  Every
child has a time limit, so the test never hangs."""

import argparse
import html
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile

SKIP = 77
CHROMIUM_SECONDS = 120
STEPWISE_SECONDS = 600


def run(command, seconds, **kwargs):
    """Runs a program in its own process group; on time-out the whole group is
    killed (Chromium starts helpers) and the check fails."""
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               start_new_session=True, **kwargs)
    try:
        out, err = process.communicate(timeout=seconds)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        sys.exit(f"FAIL: {command[0]} did not finish within {seconds} s")
    return process.returncode, out, err


def stepwise(args, arguments):
    """Runs the built stepwise; its standard output, shown and returned."""
    status, out, err = run([args.stepwise] + arguments, STEPWISE_SECONDS)
    print(out, end="")
    if status != 0:
        sys.exit(f"FAIL: stepwise {' '.join(arguments)} exited with {status}\n{err}")
    return out


def chromium_dom(url, scratch):
    """The page's DOM after it loaded and its scripts ran (virtual time lets
    timers and image loads finish without waiting in real time)."""
    profile = tempfile.mkdtemp(prefix="chromium-", dir=scratch)
    command = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--no-first-run", f"--user-data-dir={profile}", "--window-size=1200,900",
               "--virtual-time-budget=10000", "--dump-dom", url]
    status, out, err = run(command, CHROMIUM_SECONDS)
    if status != 0:
        sys.exit(f"FAIL: chromium exited with {status}\n{err[-2000:]}")
    return out


def verdict_in(dom, element_id):
    """The JSON that a page script wrote into <pre id=element_id>."""
    match = re.search(rf'<pre id="{element_id}"[^>]*>(.*?)</pre>', dom, re.S)
    if not match or not match.group(1).strip():
        sys.exit(f"FAIL: the page wrote no verdict into <pre id='{element_id}'> "
                 "(its script did not run to the end)")
    return json.loads(html.unescape(match.group(1)))


class Checks:
    def __init__(self):
        self.failed = 0

    def check(self, holds, what):
        print(("ok:   " if holds else "FAIL: ") + what)
        self.failed += not holds

    def text_of(self, path, what):
        """The text of a file that must exist; without it the checks end."""
        self.check(os.path.isfile(path), what)
        if not os.path.isfile(path):
            self.finish()
        with open(path) as f:
            return f.read()

    def finish(self):
        print(f"{self.failed} failed" if self.failed else "every check holds")
        sys.exit(1 if self.failed else 0)


def check_player(args, scratch):
    out = os.path.join(scratch, "cloth")
    scene = os.path.join(args.source, "experiments", "scenes", "cloth.toml")
    stepwise(args, ["simulate", scene, "--until", "0.2", "--out", out])
    page = os.path.join(out, "player.html")
    checks = Checks()
    text = checks.text_of(page, "simulate wrote player.html beside trajectory.csv")
    checks.check("/*STEPWISE_PLAYER_DATA*/" not in text, "the run is embedded in place of the placeholder")
    external = re.findall(r"(?:https?:|\bsrc\s*=|<link\b|@import|url\()", text, re.I)
    checks.check(not external, f"the page refers to nothing outside itself (found {external[:5]})")
    print(f"player.html: {len(text) / 1e6:.2f} MB")

    verdict = verdict_in(chromium_dom("file://" + page + "?selftest=1", scratch), "selftest")
    print("verdict:", json.dumps(verdict))
    checks.check(verdict.get("loaded") is True, "the page holds the run's data")
    checks.check(verdict.get("errors") == [], f"no script error ({verdict.get('errors')})")
    checks.check(verdict.get("particles") == 32 * 32, "every particle of the 32 x 32 cloth is there")
    checks.check(verdict.get("frames", 0) == 11,
                 f"every frame is there: 0.2 s / (20 x 1 ms) + 1 = 11 ({verdict.get('frames')})")
    checks.check(verdict.get("frame0_drawn_pixels", 0) > 0,
                 f"frame 0 draws on the canvas ({verdict.get('frame0_drawn_pixels')} pixels not background)")
    checks.check(verdict.get("frame_after_slider") == verdict.get("frames", 0) - 1,
                 "moving the slider to its end shows the last frame")
    checks.check(verdict.get("changed_pixels", 0) > 0,
                 f"the last frame draws differently from frame 0 ({verdict.get('changed_pixels')} pixels changed)")
    checks.check(verdict.get("ok") is True, "the page's own verdict is ok")
    check_diverged_player(args, scratch, checks)
    checks.finish()


def check_diverged_player(args, scratch, checks):
    """A run that diverged says so on its page, with the time from its summary."""
    out = os.path.join(scratch, "stiff-chain-euler")
    scene = os.path.join(args.source, "experiments", "scenes", "stiff_chain.toml")
    stepwise(args, ["simulate", scene, "--method", "euler", "--dt", "1e-3", "--until", "0.1",
                    "--quiet", "--out", out])
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    checks.check(summary.get("status") == "diverged", "forward Euler diverges on the stiff chain")
    text = checks.text_of(os.path.join(out, "player.html"), "the diverged run has its player.html")
    checks.check('"status":"diverged"' in text.replace(" ", ""),
                 "its page holds the run's status (simulate embeds status, message, t_end_reached)")
    verdict = verdict_in(chromium_dom("file://" + os.path.join(out, "player.html") + "?selftest=1",
                                      scratch), "selftest")
    banner = verdict.get("status_banner", "")
    expected = f"diverged at t = {summary.get('t_end_reached', float('nan')):.6g} s"
    checks.check(expected in banner, f"the page says '{expected}' ({banner!r})")
    checks.check(verdict.get("errors") == [], f"no script error ({verdict.get('errors')})")


# Injected into a copy of index.html beside it: after every image has loaded
# or failed, list them
IMAGE_CHECK = """
<pre id="image-check" hidden></pre>
<script>
window.addEventListener("load", () => {
  const images = [...document.images].map((img) => ({
    src: img.getAttribute("src"), complete: img.complete, naturalWidth: img.naturalWidth }));
  document.getElementById("image-check").textContent = JSON.stringify(images);
});
</script>
"""


def check_page(args, scratch):
    out = os.path.join(scratch, "report")
    stdout = stepwise(args, ["report", "--quick", "--quiet", "--out", out])
    index = os.path.join(out, "index.html")
    if not os.path.isfile(index) and "no Python with matplotlib" in stdout:
        print("SKIP: no Python with matplotlib, so no figures and no page")
        sys.exit(SKIP)
    checks = Checks()
    text = checks.text_of(index, "stepwise report wrote index.html")
    external = re.findall(r"(?:https?:|<link\b|@import|<script[^>]*\bsrc)", text, re.I)
    checks.check(not external, f"the page refers to nothing on the network ({external[:5]})")
    copy = os.path.join(out, "index.check.html")
    with open(copy, "w") as f:
        f.write(text.replace("</body>", IMAGE_CHECK + "</body>") if "</body>" in text
                else text + IMAGE_CHECK)
    images = verdict_in(chromium_dom("file://" + copy, scratch), "image-check")
    checks.check(len(images) > 0, f"the page shows figures ({len(images)} images)")
    for image in images:
        checks.check(image["complete"] and image["naturalWidth"] > 0,
                     f"{image['src']} loaded ({image['naturalWidth']} px wide)")
    checks.finish()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("what", choices=["player", "page"])
    parser.add_argument("--stepwise", required=True, help="the built stepwise program")
    parser.add_argument("--source", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    args = parser.parse_args()
    global CHROMIUM
    CHROMIUM = shutil.which("chromium")
    if CHROMIUM is None:
        print("SKIP: chromium is not installed (apt-get install chromium)")
        sys.exit(SKIP)
    scratch = tempfile.mkdtemp(prefix=f"stepwise-browser-{args.what}-")
    try:
        (check_player if args.what == "player" else check_page)(args, scratch)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()

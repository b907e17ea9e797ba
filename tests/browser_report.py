#!/usr/bin/env python3
"""The HTML report in a real browser (Debian's chromium, headless, offline).

Runs a small experiment with hbmo-tabu, aco and pso over a grid of n and m, writes its
report, and loads DIR/index.html in chromium with a checking script appended to a copy
of the page. Every table of every experiment section must be present and laid out with
a non-zero size, and every figure of the folder (every .svg) must be on the page,
decoded (natural width > 0) and visible. A screenshot of the real page is kept as the
test's artefact: WORK_DIR/report-screenshot.png. Exit 0 when all holds.

    browser_report.py SWARMBENCH_BINARY WORK_DIR
"""
import glob
import json
import os
import re
import shutil
import subprocess
import sys

SPEC = """name = "browser"
runs = 3
master_seed = 2
[world]
robots = [3, 4, 5]
obstacles = [2, 4]
horizon = 40
[[algorithms]]
name = "hbmo-tabu"
[[algorithms]]
name = "aco"
[[algorithms]]
name = "pso"
"""
TABLES = ["claims", "summary", "comparisons", "ranks", "failures", "provenance"]

CHECK = """
<script>
window.addEventListener('load', () => {
  const visible = (e) => { const r = e.getBoundingClientRect(); return r.width > 0 && r.height > 0; };
  const out = {
    tables: [...document.querySelectorAll('table')].map(t => ({
      id: t.previousElementSibling ? t.previousElementSibling.id : '', rows: t.rows.length, visible: visible(t)})),
    images: [...document.querySelectorAll('img')].map(i => ({
      src: i.getAttribute('src'), loaded: i.complete && i.naturalWidth > 0, visible: visible(i)})),
  };
  const pre = document.createElement('pre');
  pre.id = 'swarmbench-check';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>
"""


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    sys.exit("browser_report: no chromium on PATH; install Debian's chromium (scripts/install-deps)")


def browse(browser, work, *args):
    # Offline: no network, a throwaway profile, no sandbox (CI runs as root).
    command = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
               "--disable-extensions", "--disable-background-networking", "--proxy-server=127.0.0.1:9",
               "--user-data-dir=" + os.path.join(work, "profile"), "--virtual-time-budget=10000", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=120)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    binary, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    spec = os.path.join(work, "browser.toml")
    with open(spec, "w") as f:
        f.write(SPEC)
    db = os.path.join(work, "browser.db")
    report = os.path.join(work, "report")
    for args in (["run", spec, "--db", db, "--quiet"], ["report", db, "-o", report]):
        done = subprocess.run([binary, *args], capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"browser_report: swarmbench {' '.join(args)} failed: {done.stderr.strip()}")

    with open(os.path.join(report, "index.html")) as f:
        page = f.read()
    checked = os.path.join(report, "checked.html")
    with open(checked, "w") as f:
        f.write(page.replace("</body>", CHECK + "</body>"))
    browser = chromium()
    dumped = browse(browser, work, "--allow-file-access-from-files", "--dump-dom", "file://" + checked)
    match = re.search(r'<pre id="swarmbench-check">(.*?)</pre>', dumped.stdout, re.S)
    if not match:
        sys.exit(f"browser_report: chromium ran no check (exit {dumped.returncode}): {dumped.stderr[-2000:]}")
    result = json.loads(match.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">")
                        .replace("&amp;", "&"))

    failures = []
    ids = [t["id"] for t in result["tables"]]
    for name in TABLES:
        if "browser-" + name not in ids:
            failures.append(f"no {name} table (tables: {ids})")
    for t in result["tables"]:
        if not t["visible"] or t["rows"] < 2 and t["id"] != "browser-failures":  # a header and a row
            failures.append(f"table not visible or empty: {t['id']} ({t['rows']} rows)")
    svgs = sorted(os.path.relpath(p, report) for p in glob.glob(os.path.join(report, "*", "*.svg")))
    shown = sorted(i["src"] for i in result["images"])
    if svgs != shown:
        failures.append(f"figures on the page differ from the folder's: missing {sorted(set(svgs) - set(shown))}, "
                        f"extra {sorted(set(shown) - set(svgs))}")
    for i in result["images"]:
        if not i["loaded"] or not i["visible"]:
            failures.append(f"figure not shown: {i['src']} (decoded {i['loaded']}, visible {i['visible']})")
    os.remove(checked)

    screenshot = os.path.join(work, "report-screenshot.png")
    shot = browse(browser, work, "--window-size=1400,3000", "--screenshot=" + screenshot,
                  "file://" + os.path.join(report, "index.html"))
    if not os.path.isfile(screenshot) or os.path.getsize(screenshot) < 10000:
        failures.append(f"no screenshot (exit {shot.returncode}): {shot.stderr[-1000:]}")

    shutil.rmtree(os.path.join(work, "profile"), ignore_errors=True)
    print(f"browser_report: {len(result['tables'])} tables, {len(result['images'])} figures checked; "
          f"screenshot {screenshot}")
    if failures:
        print("\n".join("FAIL " + f for f in failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

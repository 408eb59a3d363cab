"""The pictures and pages of a live service in real renderers.

Every SVG picture (job plots of a 4-blade, a mistuned and a 16-blade rotor; a fit plot; the
V-g/V-f diagrams of a flutter sweep and the damping against IBPA of a stability analysis) is
rendered by rsvg-convert: the PNG must not be blank, and, rendered onto a canvas with a margin
around the picture's own, nothing may fall outside the picture (no title or legend overflows).
The index, each job report, the fit report, the flutter and the stability pages are loaded by
headless Chromium: the page must log no console message (the pages run no script, so any
message is an error or a violation of the Content-Security-Policy), its DOM must hold what the
page shows, and
its screenshot must not be blank.
Usage: INDICIAL_URL=http://127.0.0.1:PORT python3 tests/browser/browser_test.py
"""
import copy
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

sys.path.insert(0, os.path.dirname(__file__))
from png_image import pixel, read_png  # noqa: E402

URL = os.environ["INDICIAL_URL"]
EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "clients", "examples")
WORK = tempfile.mkdtemp(prefix="indicial-browser-")
RENDER_MARGIN = 40  # px of empty canvas around a picture, where nothing may be drawn
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message, flush=True)
    if not condition:
        failures.append(message)


def request(path, body=None, accept="application/json"):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(URL + path, data=data, method="POST" if data else "GET",
                                 headers={"Content-Type": "application/json", "Accept": accept})
    with urllib.request.urlopen(req, timeout=600) as response:
        return response.status, dict(response.headers), response.read()


def example(name):
    with open(os.path.join(EXAMPLES, name + ".json")) as file:
        return json.load(file)


def wait_for(job_id):
    """Polls the job until it has finished; generous for a loaded machine (10 minutes)."""
    for _ in range(6000):
        job = json.loads(request("/v1/jobs/" + job_id)[2])
        if job["status"] not in ("queued", "running"):
            return job
        time.sleep(0.1)
    return job


def non_white_fraction(rows, channels, xs, ys):
    inked = 0
    for y in ys:
        for x in xs:
            r, g, b, a = pixel(rows, channels, x, y)
            inked += a > 0 and (r, g, b) != (255, 255, 255)
    return inked / max(1, len(xs) * len(ys))


def check_svg(name, svg):
    """Renders the picture with a margin around its canvas: ink inside, none in the margin."""
    match = re.match(r'<svg [^>]*width="(\d+)" height="(\d+)" viewBox="0 0 \d+ \d+"', svg)
    check(match is not None, f"{name}: an svg document with its size")
    if not match:
        return
    width, height = int(match.group(1)), int(match.group(2))
    m = RENDER_MARGIN
    framed = svg.replace(match.group(0), match.group(0).replace(
        f'width="{width}" height="{height}" viewBox="0 0 {width} {height}"',
        f'width="{width + 2 * m}" height="{height + 2 * m}" '
        f'viewBox="{-m} {-m} {width + 2 * m} {height + 2 * m}"'), 1)
    framed = framed.replace('<rect width="100%" height="100%" fill="white"/>',
                            f'<rect width="{width}" height="{height}" fill="white"/>', 1)
    source, png = os.path.join(WORK, name + ".svg"), os.path.join(WORK, name + ".png")
    with open(source, "w") as file:
        file.write(framed)
    zoom = min(1.0, 500.0 / width)  # a few hundred px across: enough to see where ink falls
    result = subprocess.run(["rsvg-convert", "--zoom", str(zoom), "-o", png, source],
                            capture_output=True, text=True, timeout=300)
    check(result.returncode == 0, f"{name}: rsvg-convert renders it {result.stderr.strip()}")
    if result.returncode != 0:
        return
    w, h, channels, rows = read_png(png)
    inner_x0, inner_y0 = int(m * zoom) + 1, int(m * zoom) + 1
    inner_x1, inner_y1 = int((m + width) * zoom) - 1, int((m + height) * zoom) - 1
    inside = non_white_fraction(rows, channels, range(inner_x0, inner_x1),
                                range(inner_y0, inner_y1))
    check(inside > 0.01, f"{name}: the picture is not blank ({100 * inside:.1f}% inked)")
    # Ink (not the white background's anti-aliased edge) beyond a pixel of the canvas edge.
    outside = [(x, y) for y in range(h) for x in range(w)
               if not (inner_x0 - 2 <= x <= inner_x1 + 2 and inner_y0 - 2 <= y <= inner_y1 + 2)
               and pixel(rows, channels, x, y)[3] > 0
               and pixel(rows, channels, x, y)[:3] != (255, 255, 255)]
    check(not outside, f"{name}: nothing drawn outside the canvas ({len(outside)} px"
          + (f", first at {outside[0]})" if outside else ")"))


def check_page(name, path, expected):
    """Loads the page in headless Chromium: no console message, the DOM, a screenshot with ink."""
    shot = os.path.join(WORK, name + ".png")
    result = subprocess.run(
        ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
         "--no-first-run", "--disable-extensions", "--enable-logging=stderr", "--v=0",
         "--hide-scrollbars",
         "--user-data-dir=" + os.path.join(WORK, "chromium-" + name),
         "--window-size=900,1200", "--screenshot=" + shot, "--dump-dom",
         path if path.startswith("file://") else URL + path],
        capture_output=True, text=True, timeout=600)
    check(result.returncode == 0, f"{name}: chromium loads {path}")
    console = [line for line in result.stderr.splitlines() if ":CONSOLE" in line]
    check(not console, f"{name}: no console messages" + ("".join("\n  " + c for c in console)))
    for text in expected:
        check(text in result.stdout, f"{name}: the page shows {text!r}")
    check("<script" not in result.stdout.lower(), f"{name}: no script element")
    if not os.path.exists(shot):
        check(False, f"{name}: a screenshot")
        return
    w, h, channels, rows = read_png(shot)
    inked = non_white_fraction(rows, channels, range(0, w, 2), range(0, h, 2))
    check(inked > 0.005, f"{name}: the screenshot is not blank ({100 * inked:.1f}% inked)")


def main():
    # A tuned and a mistuned 4-blade rotor, and a 16-blade one drawn as an envelope.
    large = copy.deepcopy(example("blade0_stagger30"))
    large["blades"] = 16
    large["initial"] = {"h": [0.002] + [0.0] * 15, "alpha_deg": [0.0] * 8 + [0.5] + [0.0] * 7}
    large["time"] = {"end": 0.05, "steps": 1000}
    jobs = {}
    for name, body in [("tuned", example("blade0_stagger30")),
                       ("mistuned", example("mistuned_rotor")), ("blades16", large)]:
        status, _, answer = request("/v1/jobs", body)
        jobs[name] = json.loads(answer)["id"]
    status, _, answer = request("/v1/fits", example("fit_reference"))
    fit_id = json.loads(answer)["id"]
    for name, job_id in jobs.items():
        check(wait_for(job_id)["status"] == "succeeded", f"job {name} succeeded")

    for name, job_id in jobs.items():
        check_svg("job_" + name, request(f"/v1/jobs/{job_id}/plot.svg")[2].decode())
    check_svg("fit", request(f"/v1/fits/{fit_id}/plot.svg")[2].decode())
    # The pictures of a flutter sweep and of a stability analysis, and their pages: POST
    # answers, so loaded from files, under its Content-Security-Policy as a meta element (which
    # cannot carry frame-ancestors).
    svg = "image/svg+xml"
    check_svg("flutter", request("/v1/flutter", example("flutter_reference"), svg)[2].decode())
    check_svg("stability",
              request("/v1/stability", example("stability_reference"), svg)[2].decode())
    mistuned_stability = example("stability_reference")
    mistuned_stability["mistuning"] = example("mistuned_rotor")["mistuning"]
    posted_pages = {}
    for name, route, body in [("flutter", "/v1/flutter", example("flutter_reference")),
                              ("stability", "/v1/stability", mistuned_stability)]:
        _, headers, page = request(route, body, "text/html")
        policy = "; ".join(d for d in headers["Content-Security-Policy"].split("; ")
                           if not d.startswith("frame-ancestors"))
        posted_pages[name] = os.path.join(WORK, name + ".html")
        with open(posted_pages[name], "w") as file:
            file.write(page.decode().replace(
                "<head>\n",
                f'<head>\n<meta http-equiv="Content-Security-Policy" content="{policy}">\n', 1))

    check_page("index", "/", ["Recent jobs", "Recent fits", jobs["tuned"], fit_id])
    check_page("job_tuned", f"/v1/jobs/{jobs['tuned']}/report.html",
               ["Stability", "Per blade", "Request", "B = 4, stagger 30°"])
    check_page("job_blades16", f"/v1/jobs/{jobs['blades16']}/report.html",
               ["amplitude per blade", "B = 16"])
    check_page("fit", f"/v1/fits/{fit_id}/report.html", ["Fit quality", "IBPA 270.0°"])
    check_page("flutter", "file://" + posted_pages["flutter"],
               ["Flutter at U = ", "Divergence at U = ", "flutter-point", "Request"])
    check_page("stability", "file://" + posted_pages["stability"],
               ["Unstable: a mode grows", "Mistuned rotor", "least-damped-mode", "Request"])

    if failures:
        print(f"{len(failures)} failure(s); renderings kept in {WORK}")
        return 1
    shutil.rmtree(WORK, ignore_errors=True)
    print("all passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())

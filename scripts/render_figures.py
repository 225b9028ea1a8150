"""Draw the figures of the documents again, into docs/figures/ (and docs/explorer.png
with ``--explorer``).

The paper's Figures 3-16 (corrected) come from the model; every other figure is drawn
by the document example that writes it (see scripts/doc_examples.py), run against a
``python -m service`` started here. ``tests/project/test_docs.py`` draws them all again and
fails when one differs from the committed file.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import pathlib
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from scripts import doc_examples  # noqa: E402

#: The explorer's screenshot: its viewport, and the page's parts it shows.
EXPLORER_VIEWPORT = {"width": 1280, "height": 800}
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu",
                 "--disable-background-networking"]


def paper_figures(target: pathlib.Path) -> list[str]:
    """The paper's Figures 3-16, recomputed, written into ``target``."""
    from service.model.paper import study
    from service.plots.figures import FIGURES, paper_figure

    cases = study()
    names = []
    for number in FIGURES:
        name = f"figure-{number:02d}.svg"
        (target / name).write_bytes(paper_figure(number, cases, "svg"))
        names.append(name)
    return names


def example_figures(base_url: str, target: pathlib.Path) -> list[str]:
    """Run the examples of every document that draws a figure (all of them, in order, in
    a scratch directory) and copy the figures drawn into ``target`` (a repository's
    root); their paths, relative to it."""
    drawn = []
    for document in doc_examples.DOCUMENTS:
        found = doc_examples.examples(document)
        if all(example.figure is None for example in found):
            continue
        with tempfile.TemporaryDirectory() as scratch:
            cwd = pathlib.Path(scratch)
            (cwd / "docs" / "figures").mkdir(parents=True)
            for example in found:
                doc_examples.run(example, base_url, cwd)
                if example.figure is not None:
                    (target / example.figure).parent.mkdir(parents=True, exist_ok=True)
                    shutil.copyfile(cwd / example.figure, target / example.figure)
                    drawn.append(example.figure)
    return drawn


@contextlib.contextmanager
def service(**settings: str):
    """The base URL of a ``python -m service`` on a free loopback port, stopped on exit."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {**os.environ, "ATTITUDE_HOST": "127.0.0.1", "ATTITUDE_PORT": str(port),
           "ATTITUDE_LOG_LEVEL": "warning", "ATTITUDE_DRAIN_SECONDS": "0",
           "PYTHONPATH": str(ROOT),
           **{f"ATTITUDE_{k.upper()}": v for k, v in settings.items()}}
    process = subprocess.Popen([sys.executable, "-m", "service"], env=env, cwd=ROOT,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while True:
            if process.poll() is not None:
                raise RuntimeError(f"the service exited with {process.returncode}")
            try:
                with urllib.request.urlopen(url + "/healthz", timeout=1):
                    break
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.1)
        yield url
    finally:
        process.terminate()
        process.wait(timeout=30)


def explorer_outline(page) -> list[str]:
    """What the explorer shows in its first screen, as text: its headings and the labels
    of its fields and buttons in the viewport. A screenshot taken of another page has
    another outline."""
    return page.evaluate("""() => {
        const seen = (e) => { const r = e.getBoundingClientRect();
            return r.width > 0 && r.height > 0 && r.top < window.innerHeight && r.bottom > 0; };
        return [...document.querySelectorAll('h1, h2, h3, legend, label, button, th')]
            .filter(seen).map((e) => e.tagName.toLowerCase() + ': ' +
                              e.textContent.replace(/\\s+/g, ' ').trim());
    }""")


def explorer(base_url: str, screenshot: pathlib.Path | None = None) -> list[str]:
    """The explorer's outline once its numbers are in, and its screenshot if asked."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport=EXPLORER_VIEWPORT)
            page.goto(base_url + "/")
            page.wait_for_load_state("networkidle")
            outline = explorer_outline(page)
            if screenshot is not None:
                page.screenshot(path=str(screenshot))
        finally:
            browser.close()
    return outline


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--explorer", action="store_true",
                        help="take docs/explorer.png again too (needs chromium)")
    args = parser.parse_args()
    target = ROOT / "docs" / "figures"
    target.mkdir(parents=True, exist_ok=True)
    names = paper_figures(target)
    with service() as url:
        drawn = example_figures(url, ROOT)
        if args.explorer:
            outline = explorer(url, ROOT / "docs" / "explorer.png")
            (ROOT / "docs" / "explorer.outline").write_text("\n".join(outline) + "\n")
    print(f"wrote {len(names)} paper figures and {', '.join(drawn)}"
          + (", docs/explorer.png" if args.explorer else ""))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

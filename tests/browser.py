"""Headless Chromium for the book's tests: open a page with the network cut off, count its math.

:func:`open_page` returns the DOM after the page's scripts ran and the URLs it
asked for off the machine; :func:`page_math`, :func:`typesetting_problems` and
:func:`figure_problems` compare a page before and after MathJax ran.  Used by
tests/test_book.py, tests/test_book_pages.py and tests/test_animation.py (the
``chromium`` fixture is in conftest.py).
"""

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

from bs4 import BeautifulSoup

CHROMIUM = os.environ.get("CHROMIUM") or shutil.which("chromium")
INSTALL_HINT = "headless Chromium is needed: apt-get install chromium (Debian; .ci/run does it)"

#: Any fetch off this machine fails: no name resolves, and every request goes to a closed
#: port; with a local server under test, 127.0.0.1 is excepted from both (:func:`open_page`).
OFFLINE = ["--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=<-loopback>"]
LOOPBACK_ONLY = ["--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1", "--proxy-server=127.0.0.1:9"]


def open_page(chromium, url: str, scratch: Path, *, loopback: bool = False,
              window: tuple[int, int] | None = None, flags: tuple[str, ...] = ()) -> tuple[str, list[str]]:
    """``(DOM after the page's scripts ran, URLs the page asked for off this machine)``.

    Headless Chromium with the network cut off; its NetLog records every request,
    and the ones the page made (not the browser's own) are those whose network
    isolation key is the page's site.  ``window``: the window's ``(width, height)`` in px;
    ``flags``: more Chromium switches.
    """
    scratch.mkdir(parents=True, exist_ok=True)
    netlog = scratch / "netlog.json"
    cmd = [
        chromium,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        f"--user-data-dir={scratch / 'profile'}",
        f"--log-net-log={netlog}",
        "--virtual-time-budget=10000",
        *([f"--window-size={window[0]},{window[1]}"] if window else []),
        *flags,
        *(LOOPBACK_ONLY if loopback else OFFLINE),
        "--dump-dom",
        url,
    ]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "</html>" in done.stdout, done.stderr[-2000:]
    # The key names the page's site: scheme and host, without the port.
    site = "file://" if url.startswith("file:") else re.match(r"https?://[^/:]+", url).group(0)
    origin = "file://" if url.startswith("file:") else re.match(r"https?://[^/]+", url).group(0)
    log = json.loads(netlog.read_text(encoding="utf-8"))
    start_job = log["constants"]["logEventTypes"]["URL_REQUEST_START_JOB"]
    asked = [
        e["params"]["url"]
        for e in log["events"]
        if e["type"] == start_job and e.get("params", {}).get("network_isolation_key", "").startswith(site)
    ]
    return done.stdout, [u for u in asked if not u.startswith((origin + "/", "data:", "blob:"))]


MATHJAX_SKIPPED = ["script", "noscript", "style", "textarea", "pre", "code", "annotation"]
MATH_START = re.compile(r"\\\$|\$\$|\$|\\\(|\\\[|\\begin\{([^{}]*)\}")
MATH_END = {"$$": "$$", "$": "$", "\\(": "\\)", "\\[": "\\]"}


def tex_in_string(text: str) -> int:
    """How many formulas a TeX finder finds in one string: ``$$…$$``, ``$…$``, ``\\(…\\)``,
    ``\\[…\\]`` and ``\\begin{env}…\\end{env}``, each closed at brace depth 0 (escaped
    characters skipped, ``\\$`` a literal dollar), as MathJax 3's FindTeX counts."""
    count, at = 0, 0
    while m := MATH_START.search(text, at):
        start = m.group(0)
        at = m.end()
        if start == "\\$":
            continue
        end = MATH_END.get(start) or f"\\end{{{m.group(1)}}}"
        depth = 0
        for t in re.finditer(re.escape(end) + r"|\\.|[{}]", text[at:], re.S):
            tok = t.group(0)
            if tok == end and depth == 0:
                count, at = count + 1, at + t.end()
                break
            depth += {"{": 1, "}": -1}.get(tok, 0)
    return count



def text_of(element) -> str:
    """The text a reader sees: words joined by single blanks, no blank before punctuation."""
    return re.sub(r"\s+([,.;:)])", r"\1", element.get_text(" ", strip=True))

def page_math(html: str, within: str | None = None) -> int:
    """The formulas of a built page before MathJax ran: the TeX inside its ``.math`` elements
    (what Sphinx and MyST-NB hand to MathJax), in the whole page or in one part of it."""
    soup = BeautifulSoup(html, "html.parser")
    root = soup.select_one(within) if within else soup
    return sum(tex_in_string(el.get_text()) for el in root.select(".math"))


def typesetting_problems(dom: str, formulas: int) -> list[str]:
    """What is wrong with the math of a page after its scripts ran (empty when all is typeset)."""
    soup = BeautifulSoup(dom, "html.parser")
    problems = []
    typeset = soup.find_all("mjx-container")
    if len(typeset) != formulas:
        problems.append(f"{len(typeset)} typeset formula(s), expected {formulas}")
    errors = soup.select("mjx-merror, [data-mjx-error]")
    if errors:
        problems.append(f"MathJax errors: {[e.get('data-mjx-error', e.text) for e in errors]}")
    for tag in soup.find_all([*MATHJAX_SKIPPED, "mjx-container"]):
        tag.decompose()
    text = (soup.body or soup).get_text(" ")  # not the <title>: a browser tab shows no math
    for raw in ("$", "\\(", "\\[", "\\displaystyle", "\\theta", "\\left"):
        if raw in text:
            at = text.index(raw)
            problems.append(f"raw TeX {raw!r} left in the text: {text[max(0, at - 40) : at + 40]!r}")
    return problems


def figure_problems(html: str, folder: Path, figures: int) -> list[str]:
    """What is wrong with the figures of a page's article: too few, or a file not in the book."""
    soup = BeautifulSoup(html, "html.parser")
    # the frame of an animation player is filled in by its script (tests/test_animation.py plays it)
    srcs = [img.get("src", "") for img in soup.select("article .cell_output img")
            if not img.get("id", "").startswith("_anim_img")]
    problems = [f"figure missing from the book: {s!r}" for s in srcs if not (folder / s).is_file()]
    if len(srcs) != figures:
        problems.append(f"{len(srcs)} figure(s), expected {figures}")
    return problems


#: Measures a page once its scripts ran (MathJax typeset): what sticks out of the article.
WIDTH_PROBE = r"""<script>
(function () {
  function scroller(el) {
    var s = getComputedStyle(el);
    return (s.overflowX === "auto" || s.overflowX === "scroll") && s.scrollbarWidth !== "none";
  }
  function name(el) {
    var cls = typeof el.className === "string" && el.className.trim()
      ? "." + el.className.trim().split(/\s+/).join(".") : "";
    return el.tagName.toLowerCase() + cls;
  }
  // how far the visible content of el (its text and child elements; not MathJax's invisible
  // assistive MathML) reaches past its left or right edge, in px
  function spill(el, r) {
    var out = 0;
    el.childNodes.forEach(function (c) {
      var q;
      if (c.nodeType === 3) {
        if (!c.textContent.trim()) return;
        var range = document.createRange();
        range.selectNodeContents(c);
        q = range.getBoundingClientRect();
      } else if (c.nodeType === 1 && c.tagName !== "MJX-ASSISTIVE-MML") {
        q = c.getBoundingClientRect();
      } else return;
      if (q.width > 0) out = Math.max(out, q.right - r.right, r.left - q.left);
    });
    return out;
  }
  function measure() {
    var problems = [];
    var doc = document.documentElement;
    if (doc.scrollWidth > doc.clientWidth + 1) {
      var wide = [];
      document.body.querySelectorAll("*").forEach(function (el) {
        var box = el.parentElement;
        while (box && box !== document.body && !scroller(box)) box = box.parentElement;
        if (box && box !== document.body) return;
        if (el.getBoundingClientRect().right > doc.clientWidth + 1 && wide.length < 3) wide.push(name(el));
      });
      problems.push("the page scrolls sideways: " + doc.scrollWidth + " px wide in a " + doc.clientWidth
                    + " px window (" + wide.join(", ") + ")");
    }
    var article = document.querySelector("article") || document.body;
    article.querySelectorAll("*").forEach(function (el) {
      var s = getComputedStyle(el);
      if (s.display === "none" || s.visibility === "hidden") return;
      if (el.closest("details:not([open]) > :not(summary)")) return;
      var r = el.getBoundingClientRect();
      if (r.width === 0 && r.height === 0) return;
      // its content is cut off: wider than the element, which hides the rest without a scroll bar
      // its content is cut off: something visible inside reaches past its edge, which hides it
      // (MathJax's assistive MathML is meant to be invisible: it is clipped on purpose)
      if ((s.overflowX === "hidden" || s.overflowX === "clip") && el.scrollWidth > el.clientWidth + 1
          && !el.closest("mjx-assistive-mml")) {
        var cut = spill(el, r);
        if (cut > 1) problems.push(name(el) + " clips its content by " + Math.round(cut) + " px");
      }
      // a box that scrolls shows its bar (classic scroll bars take room below the content)
      if (scroller(el) && el.scrollWidth > el.clientWidth + 1 && el.offsetHeight - el.clientHeight < 2) {
        problems.push(name(el) + " scrolls without a visible scroll bar");
      }
      // a text output wraps, unless it is a text table (it scrolls)
      if (el.tagName === "PRE" && el.closest(".cell_output") && !el.closest(".tag_quatsym-text-table")
          && el.scrollWidth > el.clientWidth + 1) {
        problems.push("an output's text does not wrap: " + el.scrollWidth + " px in " + el.clientWidth + " px: "
                      + el.textContent.slice(0, 60));
      }
      // inside a box that scrolls sideways (with a bar), it may be wider: it scrolls
      var box = el.parentElement;
      while (box && box !== article && !scroller(box)) box = box.parentElement;
      if (box && box !== article) return;
      // its text runs out of it (a long word or address that does not break)
      if (s.display !== "inline" && s.overflowX === "visible" && el.clientWidth > 0
          && el.scrollWidth > el.clientWidth + 1 && !el.closest("mjx-container, svg") && spill(el, r) > 1) {
        problems.push(name(el) + " overflows by " + Math.round(spill(el, r)) + " px: "
                      + (el.textContent || "").trim().slice(0, 60));
      }
      // a formula is measured as a whole (its glyphs' boxes are not the reader's concern)
      if (el.parentElement.closest("mjx-container, svg")) return;
      var b = article.getBoundingClientRect();
      if (r.right > b.right + 1 || r.left < b.left - 1) {
        problems.push(name(el) + " sticks out of the article: " + Math.round(r.left) + "–" + Math.round(r.right)
                      + " px, the article " + Math.round(b.left) + "–" + Math.round(b.right) + " px");
      }
    });
    document.body.setAttribute("data-width-problems", JSON.stringify(problems));
  }
  function start() {
    var ready = window.MathJax && MathJax.startup && MathJax.startup.promise;
    (ready ? MathJax.startup.promise : Promise.resolve()).then(function () { setTimeout(measure, 500); });
  }
  if (document.readyState === "complete") start(); else window.addEventListener("load", start);
})();
</script></body>"""


#: Pages in frames of the width to test (Chromium's windows are at least about 500 px wide):
#: each frame's page measures itself (:data:`WIDTH_PROBE`), this copies the results out.
FRAMES = """<!DOCTYPE html><html><body style="margin:0">
{frames}
<script>
var poll = setInterval(function () {{
  var found = {{}}, frames = document.querySelectorAll("iframe");
  frames.forEach(function (f) {{
    var inner = f.contentDocument;
    var got = inner && inner.body && inner.body.getAttribute("data-width-problems");
    if (got) found[f.getAttribute("data-page")] = JSON.parse(got);
  }});
  if (Object.keys(found).length === frames.length) {{
    document.body.setAttribute("data-width-problems", JSON.stringify(found));
    clearInterval(poll);
  }}
}}, 100);
</script></body></html>"""
FRAME = ('<iframe data-page="{page}" src="{src}" '
         'style="display:block;border:0;width:{width}px;height:{height}px"></iframe>')


def width_problems(chromium, book: Path, pages: list[str], scratch: Path, width: int,
                   height: int = 900) -> dict[str, list[str]]:
    """For each page of ``book`` (paths relative to it), in a frame ``width`` px wide: what sticks out
    of its article, what is clipped, what text does not wrap, and whether the page scrolls sideways
    (:data:`WIDTH_PROBE`, run on a copy of each page beside it; the frames in one window, :data:`FRAMES`)."""
    probes, frames = [], []
    for name in pages:
        page = book / name
        probe = page.with_name(f"{page.stem}_width{width}.html")
        probe.write_text(page.read_text(encoding="utf-8").replace("</body>", WIDTH_PROBE), encoding="utf-8")
        probes.append(probe)
        frames.append(FRAME.format(page=name, src=probe.relative_to(book).as_posix(), width=width, height=height))
    outer = book / f"_width{width}_frames.html"
    outer.write_text(FRAMES.format(frames="\n".join(frames)), encoding="utf-8")
    try:
        # the frames' pages are read by the page around them: files, allowed to read each other
        dom, _ = open_page(chromium, outer.as_uri(), scratch, window=(max(width, 800) + 40, height + 40),
                           flags=("--allow-file-access-from-files",))
    finally:
        for probe in probes:
            probe.unlink()
        outer.unlink()
    found = BeautifulSoup(dom, "html.parser").body.get("data-width-problems")
    assert found is not None, "the width probe did not run on every page"
    return json.loads(found)

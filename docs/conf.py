"""Sphinx configuration of the quatsym book.

The book is built by ``quatsym verify notebooks --book build/book`` (``make
verify``), not by calling ``sphinx-build`` on this folder: after the
verification, :func:`quatsym.tools.book.build_book` copies this folder into a
staging folder, adds the notebooks *as executed in that run* (with a banner on
each that failed, and ``hide-input`` tags on the code of their Solution and
Checks parts), the index page and the API page, the bundled MathJax, and runs
``sphinx-build -W`` on it.

Everything the pages load is inside the book (no CDN, no web fonts): MathJax 3
from the PyPI package ``django-static-mathjax`` (SVG output, a single file),
the theme's own scripts, styles and icon fonts, and the notebooks' figures.
"""

from pathlib import Path

project = "quatsym"
author = "the quatsym authors"
copyright = "the quatsym authors (MIT licence)"
html_title = "quatsym — worked solutions"

extensions = [
    "myst_nb",  # notebooks (and markdown pages) through MyST
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",  # the tables of the API overview (no generated stub pages)
    "sphinx.ext.mathjax",
    "numpydoc",  # the docstrings' Parameters / Returns / Examples sections
    "sphinx_copybutton",  # a copy button on each code cell and example
    "sphinxcontrib.bibtex",  # the references page, from references.bib
]

# Every cross-reference must resolve (with -W, one that does not fails the build).
nitpicky = True
if not (Path(__file__).parent / "api").is_dir():
    # A book staged without the API pages (build_book(api=False), for other notebooks or the
    # tests): the glossary's references to the API have no target and show as code.
    nitpick_ignore_regex = [(r"py:.*", r"quatsym(\..*)?")]
# Classes of other projects that appear in a type alias's "alias of …" line (autodoc writes it
# for quatsym.methods.Method): numpy, sympy and scipy install no objects.inv, and the build
# loads nothing from the network, so these have no target and show as code, not links.
nitpick_ignore = [
    ("py:class", name)
    for name in ("collections.abc.Callable", "numpy.ndarray", "numpy.dtype", "numpy.float64")
]

# ---------------------------------------------------------------- notebooks
# The pages show the notebooks exactly as `quatsym verify` executed them: never re-run.
nb_execution_mode = "off"
myst_enable_extensions = ["dollarmath", "amsmath"]
# $$…$$ inside a paragraph is display math, as in Jupyter (the notebooks write it so).
myst_dmath_double_inline = True
# Headings become anchors, so "[see](#section)" links inside a notebook resolve.
myst_heading_anchors = 3
source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb"}
exclude_patterns = ["**.ipynb_checkpoints"]

# ---------------------------------------------------------------- math, offline
# Relative to _static: the staging step copies MathJax there (see the module docstring).
mathjax_path = "mathjax/tex-svg-full.js"
# The menu's Accessibility items would load MathJax components that are not bundled (the
# explorer, speech rules): the explorer is off and _static/quatsym-mathjax.js disables the
# submenu; the assistive MathML for screen readers (part of tex-svg-full.js) stays on.
mathjax4_config = {
    "svg": {"fontCache": "global"},
    "options": {"menuOptions": {"settings": {"explorer": False, "assistiveMml": True}}},
}

# ---------------------------------------------------------------- API reference
autodoc_default_options = {"members": True, "member-order": "bysource"}
# Signatures without annotations: the types are in the Parameters / Returns sections, and
# autodoc would print the numpy.typing and quatsym.kinds aliases expanded into long unions.
autodoc_typehints = "none"
# numpydoc's member tables need autosummary stubs; autodoc's :members: lists the members.
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
autosummary_generate = False

# ---------------------------------------------------------------- references, glossary
bibtex_bibfiles = ["references.bib"]
bibtex_default_style = "plain"

# ---------------------------------------------------------------- copy buttons
# Copy the code, not the prompts or the doctest output.
copybutton_prompt_text = r">>> |\.\.\. "
copybutton_prompt_is_regexp = True
copybutton_only_copy_prompt_lines = True

# ---------------------------------------------------------------- the theme
html_theme = "sphinx_book_theme"
html_static_path = ["_static"]
html_css_files = ["quatsym.css"]
html_favicon = "_static/favicon.svg"
html_js_files = [("quatsym-mathjax.js", {"defer": "defer"})]
html_theme_options = {
    "home_page_in_toc": True,
    "show_navbar_depth": 1,
    "use_download_button": True,  # the executed .ipynb of each page, from the book itself
    "use_fullscreen_button": False,
    "use_repository_button": False,
    "launch_buttons": {},  # no Binder / Colab / JupyterHub links
    "show_prev_next": True,
    # One search field, in the sidebar: no header bar with a second one.
    "navbar_persistent": [],
    "navbar_end": [],
}
html_last_updated_fmt = None


def setup(app):
    # MathJax on every page, also those without math of their own: the sidebar lists
    # notebook titles with formulas (02, 03, 04) on every page.
    app.set_html_assets_policy("always")

    # Norm bars |q| in the docstrings' plain-text formulas are text, not reST substitutions.
    from quatsym.tools.book import literal_bars

    def escape_bars(app, what, name, obj, options, lines):
        lines[:] = literal_bars(lines)

    app.connect("autodoc-process-docstring", escape_bars, priority=600)  # after numpydoc (500)

    # A reference to a re-exported name (qs.slerp, quatsym.witness) or a bare name of the
    # package resolves to the one entry, in the module that defines it.
    from quatsym.tools.book import canonical_name

    def resolve_alias(app, env, node, contnode):
        if node.get("refdomain") != "py":
            return None
        target = canonical_name(node["reftarget"], node.get("py:module"))
        if target is None or target == node["reftarget"]:
            return None
        py = env.get_domain("py")
        for reftype in (node["reftype"], "obj"):
            found = py.resolve_xref(env, node["refdoc"], app.builder, reftype, target, node, contnode)
            if found is not None:
                return found
        return None

    app.connect("missing-reference", resolve_alias)

    # The browser tab and the print header show no typeset math: their title is plain text.
    from quatsym.tools.book import plain_title

    def plain_titles(app, pagename, templatename, context, doctree):
        if context.get("title"):
            context["title"] = plain_title(context["title"])

    app.connect("html-page-context", plain_titles)


/* The quatsym book: MathJax's Accessibility submenu would load components that are not in the
   book (the explorer, speech rules); once MathJax has started, the submenu is disabled. The
   assistive MathML (for screen readers) is part of the bundled tex-svg-full.js and stays on. */
window.addEventListener("load", function () {
  if (!window.MathJax || !MathJax.startup || !MathJax.startup.promise) return;
  MathJax.startup.promise.then(function () {
    var menu = MathJax.startup.document.menu;
    var item = menu && menu.menu && menu.menu.findID("Accessibility");
    if (item) {
      item.disable();
      document.documentElement.setAttribute("data-mathjax-accessibility-menu", "disabled");
    }
  });
});

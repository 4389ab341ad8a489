"""Sphinx hook: keep every page self-contained and free of duplicate inline scripts.

sphinx-book-theme writes the address of thebe (a live-code service this book does not use) on
unpkg.com into every page, and Sphinx 7.4 registers that inline script twice (a console error,
"THEBE_JS_URL has already been declared"). This drops it, and any repeated script.
"""


def _clean_scripts(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, kept = set(), []
    for s in scripts:
        attrs = getattr(s, "attributes", {}) or {}
        body = attrs.get("body", "")
        if "THEBE_JS_URL" in body:
            continue
        key = (str(s), body)
        if key in seen:
            continue
        seen.add(key)
        kept.append(s)
    scripts[:] = kept


def setup(app):
    app.connect("html-page-context", _clean_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

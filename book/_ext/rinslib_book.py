"""Local Sphinx extension of the rinslib book.

The book has no launch buttons, so the live-code machinery of ``sphinx_thebe`` (loaded by
Jupyter Book in every page head, and twice in each page, which logs "Identifier
'THEBE_JS_URL' has already been declared") is removed from the pages; nothing else changes.
"""


def _drop_thebe(app, pagename, templatename, context, doctree):
    def keep(asset):
        name = str(getattr(asset, "filename", asset) or "")
        body = str(getattr(asset, "attributes", {}).get("body", ""))
        return "thebe" not in name and "THEBE_JS_URL" not in body

    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [a for a in context[key] if keep(a)]


def setup(app):
    app.connect("html-page-context", _drop_thebe, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

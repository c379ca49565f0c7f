"""Local Sphinx extension of the rinslib book.

* **The repository follows the build.** ``BOOK_REPOSITORY_URL`` (set by the publishing
  workflow to the repository it runs in, so that a fork's book links to the fork), when
  set, replaces ``repository.url`` of ``_config.yml``; the repository, issue, edit and
  launch buttons and the substitution ``{{ repository }}`` of the book's text (a link
  named ``OWNER/REPOSITORY``) all follow it.
* **Chapter links point at the notebooks.** The chapters reach the book through the
  symlink ``book/notebooks -> ../notebooks``; the edit, source and launch (Binder, Colab)
  links of a chapter name the file itself, ``notebooks/NN_name.ipynb``, which GitHub,
  Binder and Colab can open (a path through the symlink they cannot).
* **No live-code machinery.** The launch buttons open Binder or Colab in a new page; the
  in-page live code of ``sphinx_thebe`` (loaded by Jupyter Book in every page head, and
  twice in each page, which logs "Identifier 'THEBE_JS_URL' has already been declared")
  is removed from the pages.
"""
import os
import re

REPOSITORY_ENV = "BOOK_REPOSITORY_URL"


def _follow_repository(app, config):
    opts = config.html_theme_options
    url = os.environ.get(REPOSITORY_ENV, "").strip().rstrip("/") or opts.get("repository_url", "")
    if url.endswith(".git"):
        url = url[:-4]
    opts["repository_url"] = url
    name = "/".join(url.split("/")[-2:])
    config.myst_substitutions = {**config.myst_substitutions,
                                 "repository": f"[{name}]({url})", "repository_url": url}


def _chapter_paths(app, pagename, templatename, context, doctree):
    def fix(node):
        if isinstance(node, dict):
            for key, value in node.items():
                if key == "url" and isinstance(value, str):
                    node[key] = re.sub(r"\bbook/notebooks/", "notebooks/", value)
                else:
                    fix(value)
        elif isinstance(node, list):
            for item in node:
                fix(item)

    fix(context.get("header_buttons", []))


def _drop_thebe(app, pagename, templatename, context, doctree):
    def keep(asset):
        name = str(getattr(asset, "filename", asset) or "")
        body = str(getattr(asset, "attributes", {}).get("body", ""))
        return "thebe" not in name and "THEBE_JS_URL" not in body

    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [a for a in context[key] if keep(a)]


def setup(app):
    app.connect("config-inited", _follow_repository)
    app.connect("html-page-context", _chapter_paths, priority=900)
    app.connect("html-page-context", _drop_thebe, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

title: "rinslib: the 64-position rotation scheme, reproduced"
author: rinslib developers
copyright: "2026"
only_build_toc_files: true
exclude_patterns: ["_build", "**.ipynb_checkpoints", "notebooks/_build"]

execute:
  execute_notebooks: cache
  timeout: 3600
  allow_errors: false
  exclude_patterns: []

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist, substitution]

sphinx:
  extra_extensions: ["sphinx-mathjax-offline"]
  local_extensions:
    rinslib_book: _ext
  recursive_update: true
  config:
    html_context:
      default_mode: light
    numfig_format:
      figure: "Figure %s"
      table: "Table %s"
      code-block: "Listing %s"
      section: "Section %s"
    html_show_copyright: false
    nb_execution_show_tb: true
    nb_execution_raise_on_error: true
    suppress_warnings: ["mystnb.unknown_mime_type"]

# The repository the book links to (repository, issue and edit buttons, the launch buttons,
# "How to rerun"). The publishing workflow (.github/workflows/book.yml) sets
# BOOK_REPOSITORY_URL to the repository it runs in, which replaces this URL at build time
# (book/_ext/rinslib_book.py): a fork's book links to the fork without an edit here.
repository:
  url: https://github.com/rinslib/rinslib
  branch: main
  path_to_book: book

# Each chapter opens in Binder (environment: binder/) or Colab (the chapter's first code
# cell installs rinslib there; tools/colab_cell.py writes it).
launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: https://mybinder.org
  colab_url: https://colab.research.google.com

html:
  favicon: _static/favicon.png
  use_repository_button: true
  use_issues_button: true
  use_edit_page_button: true
  home_page_in_navbar: true
  extra_footer: |
    <p>Code under the MIT licence; text and figures under
    <a href="https://creativecommons.org/licenses/by/4.0/">CC BY 4.0</a>.
    Companion to Chen et al., <em>Sensors</em> 2026, 26(6), 1796,
    <a href="https://doi.org/10.3390/s26061796">doi:10.3390/s26061796</a>.</p>

latex:
  latex_documents:
    targetname: book.tex

# Build the book exactly as `make book` does and publish it on GitHub Pages.
# - pushes to main: build and deploy;
# - pull requests: build only (the built site is kept as an artifact for review);
# - every Monday: a scheduled build that catches upstream breakage (and redeploys main).
# The execution cache of Jupyter Book (book/_build/.jupyter_cache) is kept between runs, so
# only chapters whose code changed are executed again.
name: book

on:
  push:
    branches: [main]
  pull_request:
  schedule:
    - cron: "17 5 * * 1"
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: book-${{ github.ref }}
  cancel-in-progress: true

jobs:
  build:
    runs-on: ubuntu-latest
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip
          cache-dependency-path: environment.txt
      - name: Restore the notebook execution cache
        uses: actions/cache@v4
        with:
          path: book/_build/.jupyter_cache
          key: jupyter-cache-${{ hashFiles('environment.txt', 'rinslib/**/*.py', 'data/**') }}-${{ hashFiles('notebooks/*.ipynb') }}
          restore-keys: |
            jupyter-cache-${{ hashFiles('environment.txt', 'rinslib/**/*.py', 'data/**') }}-
      - name: Build the book (pinned environment, warnings are errors)
        run: make book
        env:  # the book's repository and launch links name the repository built (a fork's own)
          BOOK_REPOSITORY_URL: ${{ github.server_url }}/${{ github.repository }}
      - name: Keep the site as an artifact
        uses: actions/upload-pages-artifact@v3
        with:
          path: book/_build/html

  deploy:
    if: github.event_name != 'pull_request' && github.ref == 'refs/heads/main'
    needs: build
    runs-on: ubuntu-latest
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - name: Deploy to GitHub Pages
        id: deployment
        uses: actions/deploy-pages@v4

# The tests, in the pinned environment exactly as the Makefile runs them.
# - pull requests and pushes: the fast tier (make test-fast) on Linux x86-64 and on macOS
#   arm64 (a second CPU and BLAS), and every test with the notebooks (make test) on Linux;
# - every Monday: every stored result recomputed from scratch (make results ALL=1), then
#   make test on the recomputed store; the recomputed files are kept as an artifact and
#   their difference from the committed ones is printed.
name: test

on:
  push:
  pull_request:
  schedule:
    - cron: "41 3 * * 1"
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: test-${{ github.event_name }}-${{ github.ref }}
  cancel-in-progress: true

jobs:
  fast:
    if: github.event_name != 'schedule'
    strategy:
      fail-fast: false
      matrix:
        os: [ubuntu-latest, macos-latest]
    runs-on: ${{ matrix.os }}
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip
          cache-dependency-path: environment.txt
      - name: The fast tier
        run: make test-fast

  full:
    if: github.event_name != 'schedule'
    runs-on: ubuntu-latest
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip
          cache-dependency-path: environment.txt
      - name: Every test, the notebooks under nbval
        run: make test

  weekly:
    if: github.event_name == 'schedule' || github.event_name == 'workflow_dispatch'
    runs-on: ubuntu-latest
    timeout-minutes: 240
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip
          cache-dependency-path: environment.txt
      - name: Recompute every stored result
        run: make results ALL=1
      - name: What changed against the committed results
        run: git status --short && git diff --stat
      - name: Keep the recomputed results
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: recomputed-results
          path: |
            data/results/*.json
            book/_generated/
      - name: Every test on the recomputed store
        run: make test

"""Presentation for the book and the reports: tables, claim checks and figures.

Everything here is built on the models of :mod:`rinslib` and holds no physics of its own;
pandas and matplotlib are imported here, never by the models. Modules: see each module's
docstring; the notebooks of the book call these functions and hold no logic of their own.
"""

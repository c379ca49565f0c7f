"""The book's words of art and their links to the glossary page (``book/glossary.md``).

Each chapter links the first use of each of these words to its glossary entry: the
generated text through :func:`link_terms`, the chapters' prose by MyST ``{term}`` roles,
and ``tools/check_book.py`` checks both in the built pages.
"""
from __future__ import annotations

import re

__all__ = ["GLOSSARY_TERMS", "link_terms"]

GLOSSARY_TERMS = (
    (r"[Aa]dmissible reconstructions?", "admissible reconstruction"),
    (r"[Aa]dmissible sequences?", "admissible sequence"),
    (r"by construction", "by construction"),
    (r"paper's setting", "paper's setting"),
    (r"[Cc]ase (?:\(a\)|a(?![\w(]))", "case a"),
    (r"[Cc]ase (?:\(b\)|b(?![\w(]))", "case b"),
    (r"[Rr]eading A(?!\w)", "reading A"),
    (r"[Rr]eading B(?!\w)", "reading B"),
    (r"[Rr]eading C(?!\w)", "reading C"),
    (r"[Ee]nvelopes?", "envelope"),
    (r"[Ff]amil(?:y|ies)", "family"),
    (r"[Ss]tart stops?", "start stop"),
    (r"[Cc]ycle-mean (?:attitude )?residuals?", "cycle-mean residual"),
    (r"Schuler periods?", "Schuler period"),
    (r"Foucault split", "Foucault split"),
    (r"null hypothesis", "null hypothesis"),
    (r"odd-symmetric relations?", "odd-symmetric relation"),
    (r"sign patterns?", "sign pattern"),
    (r"noise floor", "noise floor"),
    (r"exact RMS", "exact RMS"),
)
"""The words linked to the glossary at their first use in a chapter: ``(regular expression
of the word as the prose writes it, glossary term)``. The expressions are plain enough to
mean the same in Python and in JavaScript (the book's check)."""

_EDGE = (r"(?<![\w`<{-])", r"(?![\w>-])")


def term_pattern(pattern: str) -> str:
    """A word of :data:`GLOSSARY_TERMS` as a whole word, not inside a role or a longer word.

    Parameters
    ----------
    pattern : str
        The word's regular expression.

    Returns
    -------
    str
        The expression with its boundaries; a space matches any white space (a line break
        of the source).
    """
    return f"{_EDGE[0]}(?:{pattern.replace(' ', chr(92) + 's+')}){_EDGE[1]}"


def link_terms(text: str, seen: set | None = None) -> str:
    """Link the first use of each glossary word in a MyST text (``{term}`` roles).

    Parameters
    ----------
    text : str
        Markdown prose without roles or code of its own.
    seen : set, optional
        Glossary terms already linked earlier on the page (updated in place): they are
        not linked again.

    Returns
    -------
    str
        The text, each first use of a :data:`GLOSSARY_TERMS` word as
        ``{term}`words <term>` ``.
    """
    seen = set() if seen is None else seen
    for pattern, term in GLOSSARY_TERMS:
        if term in seen:
            continue
        m = re.search(term_pattern(pattern), text)
        if m:
            words = " ".join(m.group(0).split())
            role = f"{{term}}`{words}`" if words == term else f"{{term}}`{words} <{term}>`"
            text = text[:m.start()] + role + text[m.end():]
            seen.add(term)
    return text
